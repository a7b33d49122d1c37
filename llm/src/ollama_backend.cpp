#include "t2r/llm/ollama_backend.hpp"

#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include "endpoint_common.hpp"

namespace t2r::llm {

namespace {

using nlohmann::json;

std::string string_or_empty(const json& obj, const char* key) {
  auto it = obj.find(key);
  return it != obj.end() && it->is_string() ? it->get<std::string>() : std::string();
}

std::int64_t int_or_zero(const json& obj, const char* key) {
  auto it = obj.find(key);
  return it != obj.end() && it->is_number_integer() ? it->get<std::int64_t>() : 0;
}

std::vector<std::string> endpoint_headers(const EndpointOptions& e, bool json_body) {
  std::vector<std::string> h = {"Accept: application/json"};
  if (json_body) h.push_back("Content-Type: application/json");
  if (!e.api_key.empty()) h.push_back("Authorization: Bearer " + e.api_key);
  return h;
}

}  // namespace

domain::Expected<std::string> ollama_request_body(const ChatRequest& r) {
  json body;
  body["model"] = r.model;
  json messages = json::array();
  for (const auto& m : r.messages) messages.push_back({{"role", m.role}, {"content", m.content}});
  body["messages"] = std::move(messages);
  body["stream"] = false;  // Ollama streams by default; we want one JSON reply
  json options;
  options["temperature"] = r.temperature.value_or(0.0);
  options["top_p"] = r.top_p.value_or(1.0);
  if (r.seed) options["seed"] = *r.seed;
  if (r.max_tokens) options["num_predict"] = *r.max_tokens;
  if (!r.stop.empty()) options["stop"] = r.stop;
  body["options"] = std::move(options);
  if (r.response_schema) {
    json schema = json::parse(r.response_schema->schema_json, nullptr, false);
    if (schema.is_discarded() || !schema.is_object()) {
      domain::Diagnostics ds;
      ds.error("E712", fmt::format("the response schema '{}' is not a JSON object", r.response_schema->name));
      return ds;
    }
    body["format"] = std::move(schema);
  }
  return body.dump(-1, ' ', false, json::error_handler_t::replace);
}

ChatResult parse_ollama_reply(const std::string& body) {
  ChatResult out;
  auto fail = [&](ChatStatus status, const char* code, std::string message) {
    out.status = status;
    out.code = code;
    out.error = std::move(message);
    return out;
  };
  json j;
  try {
    j = json::parse(body);
  } catch (const json::parse_error& e) {
    return fail(ChatStatus::BadResponse, "E708",
                fmt::format("the reply is not valid JSON (at byte {}): {}", e.byte, detail::excerpt(body)));
  }
  if (!j.is_object()) return fail(ChatStatus::BadResponse, "E708", "the reply is not a JSON object");
  if (j.contains("error"))
    return fail(ChatStatus::BadResponse, "E708", "the server reported: " + detail::server_message(body));
  out.model = string_or_empty(j, "model");
  out.usage.prompt = int_or_zero(j, "prompt_eval_count");
  out.usage.completion = int_or_zero(j, "eval_count");
  out.usage.total = out.usage.prompt + out.usage.completion;
  out.finish_reason = string_or_empty(j, "done_reason");
  auto message = j.find("message");
  if (message == j.end() || !message->is_object() || !message->contains("content") ||
      !(*message)["content"].is_string())
    return fail(ChatStatus::BadResponse, "E708", "the reply has no message content");
  out.content = (*message)["content"].get<std::string>();
  if (auto done = j.find("done"); done != j.end() && done->is_boolean() && !done->get<bool>())
    return fail(ChatStatus::BadResponse, "E708", "the reply is an unfinished stream chunk (done: false)");
  if (out.finish_reason == "length")
    return fail(ChatStatus::Truncated, "E709",
                "the reply was cut at the token limit (done_reason length); raise --max-tokens or shorten the prompt");
  if (out.finish_reason == "load" || out.finish_reason == "unload")
    return fail(ChatStatus::BadResponse, "E708",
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
  return fmt::format("ollama model={} temperature={} top_p={} seed={} base_url={}",
                     m_defaults.model.empty() ? "(none)" : m_defaults.model,
                     detail::number_text(m_defaults.temperature), detail::number_text(m_defaults.top_p),
                     m_defaults.seed ? std::to_string(*m_defaults.seed) : "none", m_endpoint.base_url);
}

ChatResult OllamaBackend::complete(const ChatRequest& request) {
  auto started = std::chrono::steady_clock::now();
  ChatRequest r = resolve(request);
  std::string url = detail::join_url(m_endpoint.base_url, "/api/chat");
  auto finish = [&](ChatResult out) {
    out.error = detail::redact(std::move(out.error), m_endpoint.api_key);
    out.latency = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - started);
    return out;
  };
  if (r.model.empty())
    return finish(make_failure(ChatStatus::ConfigError, "E712", "no model given: pass --model or set T2R_LLM_MODEL"));
  auto body = ollama_request_body(r);
  if (!body) return finish(make_failure(ChatStatus::ConfigError, "E712", body.diagnostics().items()[0].message));

  HttpRequest http;
  http.url = url;
  http.headers = endpoint_headers(m_endpoint, true);
  http.body = std::move(*body);
  http.connect_timeout = m_endpoint.connect_timeout;
  http.timeout = m_endpoint.timeout;
  RetriedResponse sent = send_with_retries(m_http, http, m_endpoint.retry, m_endpoint.limiter.get());
  const HttpResponse& h = sent.last;
  if (!(h.outcome == HttpOutcome::Response && h.status >= 200 && h.status < 300)) {
    detail::FailureContext ctx{"ollama",
                               url,
                               m_endpoint.base_url,
                               r.model,
                               m_endpoint.api_key_env,
                               !m_endpoint.api_key.empty(),
                               m_endpoint.timeout,
                               m_endpoint.connect_timeout};
    return finish(detail::failure_from(sent, ctx));
  }
  ChatResult out = parse_ollama_reply(h.body);
  if (!out.ok() && out.code == "E708") out.error = fmt::format("{} from {}", out.error, url);
  out.http_status = h.status;
  out.attempts = sent.attempts;
  return finish(std::move(out));
}

ModelList OllamaBackend::list_models() const {
  ModelList out;
  HttpRequest http;
  http.method = "GET";
  http.url = detail::join_url(m_endpoint.base_url, "/api/tags");
  http.headers = endpoint_headers(m_endpoint, false);
  http.connect_timeout = m_endpoint.connect_timeout;
  http.timeout = m_endpoint.timeout;
  RetriedResponse sent = send_with_retries(m_http, http, m_endpoint.retry, m_endpoint.limiter.get());
  out.latency = sent.last.elapsed;
  out.http_status = sent.last.status;
  if (!(sent.last.outcome == HttpOutcome::Response && sent.last.status >= 200 && sent.last.status < 300)) {
    ChatResult f =
        detail::failure_from(sent, {"ollama", http.url, m_endpoint.base_url, m_defaults.model, m_endpoint.api_key_env,
                                    !m_endpoint.api_key.empty(), m_endpoint.timeout, m_endpoint.connect_timeout});
    out.status = f.status;
    out.code = f.code;
    out.error = detail::redact(f.error, m_endpoint.api_key);
    return out;
  }
  json j = json::parse(sent.last.body, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("models") || !j["models"].is_array()) {
    out.status = ChatStatus::BadResponse;
    out.code = "E708";
    out.error = detail::redact(fmt::format("the model list from {} is not {{\"models\":[...]}}: {}", http.url,
                                           detail::excerpt(sent.last.body)),
                               m_endpoint.api_key);
    return out;
  }
  for (const auto& m : j["models"]) {
    if (!m.is_object()) continue;
    std::string name = string_or_empty(m, "name");
    if (name.empty()) name = string_or_empty(m, "model");
    if (!name.empty()) out.models.push_back(name);
  }
  return out;
}

}  // namespace t2r::llm
