// OllamaBackend: Ollama's native chat API.
//
// Overview: POST {base_url}/api/chat with model, messages, stream:false, options {temperature, top_p, seed,
// num_predict, stop} and an optional format (a JSON schema); reads message.content, done_reason, prompt_eval_count
// and eval_count. Ollama needs no key; one is sent only when a key variable was named explicitly (a proxy in front).
//
//   t2r::llm::OllamaBackend backend({.base_url = "http://localhost:11434"}, {.model = "llama3.1:8b", .seed = 7});
//   t2r::llm::ChatResult r = backend.complete(request);
//
// The same server's OpenAI API (/v1) is reached with OpenAiBackend instead.
#pragma once

#include <string>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/llm/backend.hpp"
#include "t2r/llm/http_client.hpp"
#include "t2r/llm/openai_backend.hpp"

namespace t2r::llm {

domain::Expected<std::string> ollama_request_body(const ChatRequest& resolved);
ChatResult parse_ollama_reply(const std::string& body);

class OllamaBackend final : public LlmBackend {
 public:
  OllamaBackend(EndpointOptions endpoint, ChatDefaults defaults);

  ChatResult complete(const ChatRequest& request) override;
  std::string describe() const override;
  ChatRequest resolve(const ChatRequest& request) const override;
  CacheScope cache_scope() const override;

  ModelList list_models() const;
  const EndpointOptions& endpoint() const { return m_endpoint; }

 private:
  EndpointOptions m_endpoint;
  ChatDefaults m_defaults;
  HttpClient m_http;
};

}  // namespace t2r::llm
