#include "t2r/llm/ollama_backend.hpp"

#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include "endpoint_common.hpp"
#include "t2r/llm/error_codes.hpp"

namespace t2r::llm {

namespace {

using detail::int_or_zero;
using detail::string_or_empty;
using nlohmann::json;

}  // namespace

domain::Expected<std::string> ollama_request_body(const ChatRequest& r) {
  json body;
  body["model"] = r.model;
  body["messages"] = detail::messages_json(r);
  body["stream"] = false;  // Ollama streams by default; we want one JSON reply
  json options;
  options["temperature"] = r.temperature.value_or(0.0);
  options["top_p"] = r.top_p.value_or(1.0);
  if (r.seed) options["seed"] = *r.seed;
  if (r.max_tokens) options["num_predict"] = *r.max_tokens;
  if (!r.stop.empty()) options["stop"] = r.stop;
  body["options"] = std::move(options);
  if (r.response_schema) {
    auto schema = detail::response_schema_json(*r.response_schema);
    if (!schema) return schema.diagnostics();
    body["format"] = std::move(*schema);
  }
  return detail::body_text(body);
}

ChatResult parse_ollama_reply(const std::string& body) {
  auto parsed = detail::parse_reply_object(body);
  if (parsed.failure) return *parsed.failure;
  const json& j = parsed.json;
  ChatResult out;
  auto fail = [&](ChatStatus status, const char* code, std::string message) {
    return detail::reply_failure(out, status, code, std::move(message));
  };
  if (j.contains("error"))
    return fail(ChatStatus::BadResponse, codes::bad_response, "the server reported: " + detail::server_message(body));
  out.model = string_or_empty(j, "model");
  out.usage.prompt = int_or_zero(j, "prompt_eval_count");
  out.usage.completion = int_or_zero(j, "eval_count");
  out.usage.total = out.usage.prompt + out.usage.completion;
  out.finish_reason = string_or_empty(j, "done_reason");
  auto message = j.find("message");
  if (message == j.end() || !message->is_object() || !message->contains("content") ||
      !(*message)["content"].is_string())
    return fail(ChatStatus::BadResponse, codes::bad_response, "the reply has no message content");
  out.content = (*message)["content"].get<std::string>();
  if (auto done = j.find("done"); done != j.end() && done->is_boolean() && !done->get<bool>())
    return fail(ChatStatus::BadResponse, codes::bad_response, "the reply is an unfinished stream chunk (done: false)");
  if (out.finish_reason == "length")
    return fail(ChatStatus::Truncated, codes::truncated,
                "the reply was cut at the token limit (done_reason length); raise --max-tokens or shorten the prompt");
  if (out.finish_reason == "load" || out.finish_reason == "unload")
    return fail(ChatStatus::BadResponse, codes::bad_response,
                fmt::format("the server only {}ed the model and sent no reply (done_reason {})", out.finish_reason,
                            out.finish_reason));
  return out;
}

OllamaBackend::OllamaBackend(EndpointOptions endpoint, ChatDefaults defaults)
    : m_endpoint(std::move(endpoint)), m_defaults(std::move(defaults)) {
  m_endpoint.base_url = detail::normalise_base(m_endpoint.base_url);
}

ChatRequest OllamaBackend::resolve(const ChatRequest& request) const { return llm::resolve(request, m_defaults); }

CacheScope OllamaBackend::cache_scope() const { return {"ollama", m_endpoint.base_url}; }

std::string OllamaBackend::describe() const {
  return detail::describe_endpoint("ollama", m_defaults, m_endpoint.base_url);
}

ChatResult OllamaBackend::complete(const ChatRequest& request) {
  auto started = std::chrono::steady_clock::now();
  ChatRequest r = resolve(request);
  std::string url = detail::join_url(m_endpoint.base_url, "/api/chat");
  auto finish = [&](ChatResult out) { return detail::finish_result(std::move(out), m_endpoint, started); };
  if (r.model.empty())
    return finish(make_failure(ChatStatus::ConfigError, codes::config_error,
                               "no model given: pass --model or set T2R_LLM_MODEL"));
  auto body = ollama_request_body(r);
  if (!body)
    return finish(make_failure(ChatStatus::ConfigError, codes::config_error, body.diagnostics().items()[0].message));

  HttpRequest http = detail::endpoint_request(m_endpoint, url, std::move(*body));
  RetriedResponse sent = send_with_retries(m_http, http, m_endpoint.retry, m_endpoint.limiter.get());
  const HttpResponse& h = sent.last;
  if (!detail::is_2xx(h))
    return finish(detail::failure_from(sent, detail::failure_context("ollama", url, m_endpoint, r.model)));
  ChatResult out = parse_ollama_reply(h.body);
  if (!out.ok() && out.code == codes::bad_response) out.error = fmt::format("{} from {}", out.error, url);
  out.http_status = h.status;
  out.attempts = sent.attempts;
  return finish(std::move(out));
}

ModelList OllamaBackend::list_models() const {
  ModelList out;
  auto j = detail::fetch_model_list(m_http, m_endpoint, "ollama", "/api/tags", m_defaults.model, "models", out);
  if (!j) return out;
  for (const auto& m : (*j)["models"]) {
    if (!m.is_object()) continue;
    std::string name = string_or_empty(m, "name");
    if (name.empty()) name = string_or_empty(m, "model");
    if (!name.empty()) out.models.push_back(name);
  }
  return out;
}

}  // namespace t2r::llm
