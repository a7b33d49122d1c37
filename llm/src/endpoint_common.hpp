// Shared by the HTTP backends: URLs, error bodies, redaction and the mapping of a failed exchange to a ChatResult.
#pragma once

#include <string>
#include <string_view>

#include "t2r/llm/chat.hpp"
#include "t2r/llm/http_client.hpp"

namespace t2r::llm::detail {

// The base URL without trailing slashes.
std::string normalise_base(std::string base);
std::string join_url(const std::string& base, std::string_view path);

// Every occurrence of `secret` replaced; a no-op for an empty secret.
std::string redact(std::string text, const std::string& secret);

// The server's own explanation from an error body: {"error":{"message":...}}, {"error":"..."}, {"message":...},
// {"detail":...}, else the start of the body on one line. "" for an empty body.
std::string server_message(const std::string& body);

// A short, single-line excerpt of a body for messages.
std::string excerpt(std::string_view body, std::size_t max_chars = 200);

// Shortest round-trip text of a number, independent of the C locale.
std::string number_text(double v);

struct FailureContext {
  std::string kind;  // "openai", "ollama"
  std::string url;   // the URL that was requested
  std::string base_url;
  std::string model;
  std::string api_key_env;
  bool api_key_set = false;
  std::chrono::milliseconds timeout{0};
  std::chrono::milliseconds connect_timeout{0};
};

// The ChatResult for an exchange that did not end in a 2xx response.
ChatResult failure_from(const RetriedResponse& r, const FailureContext& ctx);

}  // namespace t2r::llm::detail
