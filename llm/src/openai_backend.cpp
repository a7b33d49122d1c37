#include "t2r/llm/openai_backend.hpp"

#include <algorithm>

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

bool is_openai_host(const std::string& base) {
  auto scheme = base.find("://");
  std::string host = base.substr(scheme == std::string::npos ? 0 : scheme + 3);
  host = host.substr(0, host.find_first_of("/:"));
  std::transform(host.begin(), host.end(), host.begin(), [](unsigned char c) { return std::tolower(c); });
  auto ends_with = [&](std::string_view suffix) {
    return host.size() >= suffix.size() && host.compare(host.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return host == "api.openai.com" || ends_with(".openai.azure.com");
}

}  // namespace

domain::Expected<std::string> openai_request_body(const ChatRequest& r, bool use_max_completion_tokens) {
  json body;
  body["model"] = r.model;
  json messages = json::array();
  for (const auto& m : r.messages) messages.push_back({{"role", m.role}, {"content", m.content}});
  body["messages"] = std::move(messages);
  body["temperature"] = r.temperature.value_or(0.0);
  body["top_p"] = r.top_p.value_or(1.0);
  if (r.seed) body["seed"] = *r.seed;
  if (r.max_tokens) body[use_max_completion_tokens ? "max_completion_tokens" : "max_tokens"] = *r.max_tokens;
  if (!r.stop.empty()) body["stop"] = r.stop;
  if (r.response_schema) {
    json schema = json::parse(r.response_schema->schema_json, nullptr, false);
    if (schema.is_discarded() || !schema.is_object()) {
      domain::Diagnostics ds;
      ds.error("E712", fmt::format("the response schema '{}' is not a JSON object", r.response_schema->name));
      return ds;
    }
    body["response_format"] = {
        {"type", "json_schema"},
        {"json_schema",
         {{"name", r.response_schema->name}, {"schema", std::move(schema)}, {"strict", r.response_schema->strict}}}};
  }
  // Replies that cannot be encoded (invalid UTF-8 in a message) are replaced rather than aborting the run.
  return body.dump(-1, ' ', false, json::error_handler_t::replace);
}

ChatResult parse_openai_reply(const std::string& body) {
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
  out.model = string_or_empty(j, "model");
  out.system_fingerprint = string_or_empty(j, "system_fingerprint");
  if (auto u = j.find("usage"); u != j.end() && u->is_object()) {
    out.usage.prompt = int_or_zero(*u, "prompt_tokens");
    out.usage.completion = int_or_zero(*u, "completion_tokens");
    out.usage.total = int_or_zero(*u, "total_tokens");
    if (out.usage.total == 0) out.usage.total = out.usage.prompt + out.usage.completion;
  }
  auto choices = j.find("choices");
  if (choices == j.end() || !choices->is_array() || choices->empty() || !(*choices)[0].is_object()) {
    std::string server = detail::server_message(body);
    return fail(ChatStatus::BadResponse, "E708", fmt::format("the reply has no choices: {}", server));
  }
  const json& choice = (*choices)[0];
  out.finish_reason = string_or_empty(choice, "finish_reason");
  auto message = choice.find("message");
  if (message == choice.end() || !message->is_object())
    return fail(ChatStatus::BadResponse, "E708", "the reply's first choice has no message");
  std::string refusal = string_or_empty(*message, "refusal");
  out.content = string_or_empty(*message, "content");
  if (!refusal.empty()) return fail(ChatStatus::Refused, "E710", "the model refused: " + detail::excerpt(refusal, 500));
  if (out.finish_reason == "content_filter")
    return fail(ChatStatus::Refused, "E710",
                "the server's content filter stopped the reply (finish_reason content_filter)");
  if (out.finish_reason == "length")
    return fail(
        ChatStatus::Truncated, "E709",
        "the reply was cut at the token limit (finish_reason length); raise --max-tokens or shorten the prompt");
  if (out.finish_reason == "tool_calls" || out.finish_reason == "function_call")
    return fail(ChatStatus::BadResponse, "E708", "the model asked for a tool call; we send no tools and expect text");
  auto content = message->find("content");
  if (content == message->end() || !content->is_string())
    return fail(ChatStatus::BadResponse, "E708", "the reply's message has no text content");
  return out;
}

OpenAiBackend::OpenAiBackend(EndpointOptions endpoint, ChatDefaults defaults, TokenField token_field)
    : m_endpoint(std::move(endpoint)),
      m_defaults(std::move(defaults)),
      m_token_field(token_field),
      m_use_completion_field(token_field == TokenField::MaxCompletionTokens ||
                             (token_field == TokenField::Auto && is_openai_host(m_endpoint.base_url))) {
  m_endpoint.base_url = detail::normalise_base(m_endpoint.base_url);
}

ChatRequest OpenAiBackend::resolve(const ChatRequest& request) const { return llm::resolve(request, m_defaults); }

CacheScope OpenAiBackend::cache_scope() const { return {"openai", m_endpoint.base_url}; }

std::string OpenAiBackend::describe() const {
  return fmt::format("openai model={} temperature={} top_p={} seed={} base_url={}",
                     m_defaults.model.empty() ? "(none)" : m_defaults.model,
                     detail::number_text(m_defaults.temperature), detail::number_text(m_defaults.top_p),
                     m_defaults.seed ? std::to_string(*m_defaults.seed) : "none", m_endpoint.base_url);
}

ChatResult OpenAiBackend::complete(const ChatRequest& request) {
  auto started = std::chrono::steady_clock::now();
  ChatRequest r = resolve(request);
  std::string url = detail::join_url(m_endpoint.base_url, "/chat/completions");
  auto finish = [&](ChatResult out) {
    out.error = detail::redact(std::move(out.error), m_endpoint.api_key);
    out.latency = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - started);
    return out;
  };
  if (r.model.empty())
    return finish(make_failure(ChatStatus::ConfigError, "E712", "no model given: pass --model or set T2R_LLM_MODEL"));

  HttpRequest http;
  http.url = url;
  http.headers = {"Content-Type: application/json", "Accept: application/json"};
  if (!m_endpoint.api_key.empty()) http.headers.push_back("Authorization: Bearer " + m_endpoint.api_key);
  http.connect_timeout = m_endpoint.connect_timeout;
  http.timeout = m_endpoint.timeout;

  bool completion_field = m_use_completion_field.load();
  bool switched = false;
  int attempts = 0;
  for (;;) {
    auto body = openai_request_body(r, completion_field);
    if (!body) return finish(make_failure(ChatStatus::ConfigError, "E712", body.diagnostics().items()[0].message));
    http.body = std::move(*body);
    RetriedResponse sent = send_with_retries(m_http, http, m_endpoint.retry, m_endpoint.limiter.get());
    attempts += sent.attempts;
    const HttpResponse& h = sent.last;
    bool is_2xx = h.outcome == HttpOutcome::Response && h.status >= 200 && h.status < 300;
    if (!is_2xx) {
      std::string sent_field = completion_field ? "max_completion_tokens" : "max_tokens";
      // A server that does not know the token field we sent says so in a 400; the other one is then the right one.
      if (h.outcome == HttpOutcome::Response && h.status == 400 && r.max_tokens && !switched &&
          m_token_field == TokenField::Auto && detail::server_message(h.body).find(sent_field) != std::string::npos) {
        completion_field = !completion_field;
        switched = true;
        continue;
      }
      detail::FailureContext ctx{"openai",
                                 url,
                                 m_endpoint.base_url,
                                 r.model,
                                 m_endpoint.api_key_env,
                                 !m_endpoint.api_key.empty(),
                                 m_endpoint.timeout,
                                 m_endpoint.connect_timeout};
      ChatResult out = detail::failure_from(sent, ctx);
      out.attempts = attempts;
      return finish(std::move(out));
    }
    if (switched) m_use_completion_field.store(completion_field);
    ChatResult out = parse_openai_reply(h.body);
    if (!out.ok() && out.code == "E708") out.error = fmt::format("{} from {}", out.error, url);
    out.http_status = h.status;
    out.attempts = attempts;
    return finish(std::move(out));
  }
}

ModelList OpenAiBackend::list_models() const {
  ModelList out;
  HttpRequest http;
  http.method = "GET";
  http.url = detail::join_url(m_endpoint.base_url, "/models");
  http.headers = {"Accept: application/json"};
  if (!m_endpoint.api_key.empty()) http.headers.push_back("Authorization: Bearer " + m_endpoint.api_key);
  http.connect_timeout = m_endpoint.connect_timeout;
  http.timeout = m_endpoint.timeout;
  RetriedResponse sent = send_with_retries(m_http, http, m_endpoint.retry, m_endpoint.limiter.get());
  out.latency = sent.last.elapsed;
  out.http_status = sent.last.status;
  if (!(sent.last.outcome == HttpOutcome::Response && sent.last.status >= 200 && sent.last.status < 300)) {
    ChatResult f =
        detail::failure_from(sent, {"openai", http.url, m_endpoint.base_url, m_defaults.model, m_endpoint.api_key_env,
                                    !m_endpoint.api_key.empty(), m_endpoint.timeout, m_endpoint.connect_timeout});
    out.status = f.status;
    out.code = f.code;
    out.error = detail::redact(f.error, m_endpoint.api_key);
    return out;
  }
  json j = json::parse(sent.last.body, nullptr, false);
  auto data = j.is_object() ? j.find("data") : j.end();
  if (j.is_discarded() || !j.is_object() || data == j.end() || !data->is_array()) {
    out.status = ChatStatus::BadResponse;
    out.code = "E708";
    out.error = detail::redact(
        fmt::format("the model list from {} is not {{\"data\":[...]}}: {}", http.url, detail::excerpt(sent.last.body)),
        m_endpoint.api_key);
    return out;
  }
  for (const auto& m : *data)
    if (m.is_object() && m.contains("id") && m["id"].is_string()) out.models.push_back(m["id"].get<std::string>());
  return out;
}

}  // namespace t2r::llm
