// Chat requests and results: the vocabulary every LLM backend speaks.
//
// Overview: a planner builds a ChatRequest (messages plus optional sampling overrides), hands it to an LlmBackend
// (backend.hpp) and gets a ChatResult back. A result is never an exception: transport failures, HTTP errors, replies
// cut at the length limit and refusals are a status with a stable E7xx code and a message (docs/error-codes.md).
//
//   t2r::llm::ChatRequest req;
//   req.messages = {{"system", "You are a robot planner."}, {"user", "Put the apple in the fridge."}};
//   req.max_tokens = 512;
//   t2r::llm::ChatResult r = backend.complete(req);
//   if (r.ok()) use(r.content);
//   else if (t2r::llm::retryable_by_planner(r.status)) ask_again();  // cut at the length limit, or refused
//   else report(r.code, r.error);
//
// Fields left unset in a request take the backend's defaults (resolve()); temperature and top_p are always sent,
// because servers disagree on their defaults (Ollama's /v1 uses 1.0, llama.cpp 0.8).
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace t2r::llm {

struct ChatMessage {
  std::string role;  // "system", "user" or "assistant"
  std::string content;

  friend bool operator==(const ChatMessage&, const ChatMessage&) = default;
};

// A JSON schema for structured output (OpenAI response_format json_schema, Ollama format). Servers may ignore it and
// answer with free text, so replies are always parsed and verified by us whatever the server claims.
struct JsonSchema {
  std::string name;
  std::string schema_json;  // the schema itself, as JSON text
  bool strict = true;

  friend bool operator==(const JsonSchema&, const JsonSchema&) = default;
};

struct ChatRequest {
  std::string model;  // empty: the backend's model
  std::vector<ChatMessage> messages;
  std::optional<double> temperature;
  std::optional<double> top_p;
  std::optional<std::int64_t> seed;  // best effort on every server
  std::optional<int> max_tokens;     // sent as max_completion_tokens or max_tokens (openai), num_predict (ollama)
  std::vector<std::string> stop;
  std::optional<JsonSchema> response_schema;
};

// What a backend fills in for the fields a request leaves unset.
struct ChatDefaults {
  std::string model;
  double temperature = 0.0;
  double top_p = 1.0;
  std::optional<std::int64_t> seed;
  std::optional<int> max_tokens;
};

// The request with every unset field taken from the defaults; temperature and top_p are always set afterwards.
ChatRequest resolve(const ChatRequest& request, const ChatDefaults& defaults);

enum class ChatStatus {
  Ok,
  Truncated,       // finish_reason / done_reason "length": the content is partial (E709)
  Refused,         // a refusal or a content filter (E710)
  TransportError,  // connection failed, timed out, body cut off (E701, E702)
  HttpError,       // a non-2xx answer after the retries (E703..E707)
  BadResponse,     // a 2xx answer we cannot read: invalid JSON, no choices (E708)
  ReplayMiss,      // replay-only cache has no recorded reply for the request (E711)
  ConfigError,     // the backend cannot send this request: no model, invalid schema (E712)
};

std::string_view to_string(ChatStatus s);

// A reply cut at the length limit or a refusal is worth asking again (with more tokens, a rephrased prompt); the
// transport already retried the rest.
inline bool retryable_by_planner(ChatStatus s) { return s == ChatStatus::Truncated || s == ChatStatus::Refused; }

struct TokenUsage {
  std::int64_t prompt = 0;
  std::int64_t completion = 0;
  std::int64_t total = 0;

  friend bool operator==(const TokenUsage&, const TokenUsage&) = default;
};

struct ChatResult {
  ChatStatus status = ChatStatus::Ok;
  std::string code;  // "" when ok, else the stable E7xx code
  std::string content;
  std::string finish_reason;  // as the server said: stop, length, content_filter, ... (done_reason for Ollama)
  TokenUsage usage;
  std::string model;  // the model the server says answered
  std::string system_fingerprint;
  std::chrono::microseconds latency{0};  // wall time of complete(), retries and waits included
  std::string error;                     // a human-readable message; never contains the API key
  long http_status = 0;                  // the last HTTP status seen, 0 when there was none
  int attempts = 0;                      // HTTP requests sent (0 for a cache hit)
  bool from_cache = false;

  bool ok() const { return status == ChatStatus::Ok; }
};

ChatResult make_failure(ChatStatus status, std::string code, std::string message);

}  // namespace t2r::llm
