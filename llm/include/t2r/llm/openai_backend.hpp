// OpenAiBackend: any server speaking the OpenAI Chat Completions API (OpenAI, vLLM, llama.cpp server, LM Studio,
// Ollama's /v1).
//
// Overview: POST {base_url}/chat/completions with model, messages, temperature and top_p (always), seed, stop, the
// token limit and an optional response_format json_schema; the key, if any, goes only into the Authorization header.
//
//   t2r::llm::EndpointOptions endpoint{.base_url = "http://localhost:8000/v1"};
//   t2r::llm::OpenAiBackend backend(endpoint, {.model = "Qwen2.5-7B-Instruct", .temperature = 0.0, .seed = 7});
//   t2r::llm::ChatResult r = backend.complete(request);
//
// The token limit field: OpenAI reads max_completion_tokens (and rejects max_tokens for its reasoning models), while
// Ollama and llama.cpp read only max_tokens (vLLM reads both). TokenField::Auto sends max_completion_tokens to
// api.openai.com and *.openai.azure.com and max_tokens elsewhere, and switches once, for the rest of the run, when a
// server answers 400 naming the field it was sent.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/llm/backend.hpp"
#include "t2r/llm/http_client.hpp"

namespace t2r::llm {

enum class TokenField { Auto, MaxCompletionTokens, MaxTokens };

// The models a server offers (GET /models, GET /api/tags), for `t2r llm ping`.
struct ModelList {
  ChatStatus status = ChatStatus::Ok;
  std::string code;
  std::string error;
  std::vector<std::string> models;
  std::chrono::microseconds latency{0};
  long http_status = 0;

  bool ok() const { return status == ChatStatus::Ok; }
};

// The JSON body for a resolved request. Fails (E712) when the response schema is not valid JSON.
domain::Expected<std::string> openai_request_body(const ChatRequest& resolved, bool use_max_completion_tokens);
// Reads a 2xx Chat Completions body: content, finish reason, usage, model, fingerprint; E708/E709/E710 otherwise.
ChatResult parse_openai_reply(const std::string& body);

class OpenAiBackend final : public LlmBackend {
 public:
  OpenAiBackend(EndpointOptions endpoint, ChatDefaults defaults, TokenField token_field = TokenField::Auto);

  ChatResult complete(const ChatRequest& request) override;
  std::string describe() const override;
  ChatRequest resolve(const ChatRequest& request) const override;
  CacheScope cache_scope() const override;

  ModelList list_models() const;
  const EndpointOptions& endpoint() const { return m_endpoint; }

 private:
  EndpointOptions m_endpoint;
  ChatDefaults m_defaults;
  TokenField m_token_field;
  std::atomic<bool> m_use_completion_field;
  HttpClient m_http;
};

}  // namespace t2r::llm
