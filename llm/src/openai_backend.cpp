#include "t2r/llm/openai_backend.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include "endpoint_common.hpp"
#include "t2r/domain/names.hpp"
#include "t2r/llm/error_codes.hpp"

namespace t2r::llm {

namespace {

using detail::int_or_zero;
using detail::string_or_empty;
using nlohmann::json;

bool is_openai_host(const std::string& base) {
  auto scheme = base.find("://");
  std::string host = base.substr(scheme == std::string::npos ? 0 : scheme + 3);
  host = domain::to_lower(host.substr(0, host.find_first_of("/:")));
  auto ends_with = [&](std::string_view suffix) {
    return host.size() >= suffix.size() && host.compare(host.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return host == "api.openai.com" || ends_with(".openai.azure.com");
}

}  // namespace

domain::Expected<std::string> openai_request_body(const ChatRequest& r, bool use_max_completion_tokens) {
  json body;
  body["model"] = r.model;
  body["messages"] = detail::messages_json(r);
  body["temperature"] = r.temperature.value_or(0.0);
  body["top_p"] = r.top_p.value_or(1.0);
  if (r.seed) body["seed"] = *r.seed;
  if (r.max_tokens) body[use_max_completion_tokens ? "max_completion_tokens" : "max_tokens"] = *r.max_tokens;
  if (!r.stop.empty()) body["stop"] = r.stop;
  if (r.response_schema) {
    auto schema = detail::response_schema_json(*r.response_schema);
    if (!schema) return schema.diagnostics();
    body["response_format"] = {
        {"type", "json_schema"},
        {"json_schema",
         {{"name", r.response_schema->name}, {"schema", std::move(*schema)}, {"strict", r.response_schema->strict}}}};
  }
  return detail::body_text(body);
}

ChatResult parse_openai_reply(const std::string& body) {
  auto parsed = detail::parse_reply_object(body);
  if (parsed.failure) return *parsed.failure;
  const json& j = parsed.json;
  ChatResult out;
  auto fail = [&](ChatStatus status, const char* code, std::string message) {
    return detail::reply_failure(out, status, code, std::move(message));
  };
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
    return fail(ChatStatus::BadResponse, codes::bad_response, fmt::format("the reply has no choices: {}", server));
  }
  const json& choice = (*choices)[0];
  out.finish_reason = string_or_empty(choice, "finish_reason");
  auto message = choice.find("message");
  if (message == choice.end() || !message->is_object())
    return fail(ChatStatus::BadResponse, codes::bad_response, "the reply's first choice has no message");
  std::string refusal = string_or_empty(*message, "refusal");
  out.content = string_or_empty(*message, "content");
  if (!refusal.empty())
    return fail(ChatStatus::Refused, codes::refused, "the model refused: " + detail::excerpt(refusal, 500));
  if (out.finish_reason == "content_filter")
    return fail(ChatStatus::Refused, codes::refused,
                "the server's content filter stopped the reply (finish_reason content_filter)");
  if (out.finish_reason == "length")
    return fail(
        ChatStatus::Truncated, codes::truncated,
        "the reply was cut at the token limit (finish_reason length); raise --max-tokens or shorten the prompt");
  if (out.finish_reason == "tool_calls" || out.finish_reason == "function_call")
    return fail(ChatStatus::BadResponse, codes::bad_response,
                "the model asked for a tool call; we send no tools and expect text");
  auto content = message->find("content");
  if (content == message->end() || !content->is_string())
    return fail(ChatStatus::BadResponse, codes::bad_response, "the reply's message has no text content");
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
  return detail::describe_endpoint("openai", m_defaults, m_endpoint.base_url);
}

ChatResult OpenAiBackend::complete(const ChatRequest& request) {
  auto started = std::chrono::steady_clock::now();
  ChatRequest r = resolve(request);
  std::string url = detail::join_url(m_endpoint.base_url, "/chat/completions");
  auto finish = [&](ChatResult out) { return detail::finish_result(std::move(out), m_endpoint, started); };
  if (r.model.empty())
    return finish(make_failure(ChatStatus::ConfigError, codes::config_error,
                               "no model given: pass --model or set T2R_LLM_MODEL"));

  HttpRequest http = detail::endpoint_request(m_endpoint, url, std::string());

  bool completion_field = m_use_completion_field.load();
  bool switched = false;
  int attempts = 0;
  for (;;) {
    auto body = openai_request_body(r, completion_field);
    if (!body)
      return finish(make_failure(ChatStatus::ConfigError, codes::config_error, body.diagnostics().items()[0].message));
    http.body = std::move(*body);
    RetriedResponse sent = send_with_retries(m_http, http, m_endpoint.retry, m_endpoint.limiter.get());
    attempts += sent.attempts;
    const HttpResponse& h = sent.last;
    if (!detail::is_2xx(h)) {
      std::string sent_field = completion_field ? "max_completion_tokens" : "max_tokens";
      // A server that does not know the token field we sent says so in a 400; the other one is then the right one.
      if (h.outcome == HttpOutcome::Response && h.status == 400 && r.max_tokens && !switched &&
          m_token_field == TokenField::Auto && detail::server_message(h.body).find(sent_field) != std::string::npos) {
        completion_field = !completion_field;
        switched = true;
        continue;
      }
      ChatResult out = detail::failure_from(sent, detail::failure_context("openai", url, m_endpoint, r.model));
      out.attempts = attempts;
      return finish(std::move(out));
    }
    if (switched) m_use_completion_field.store(completion_field);
    ChatResult out = parse_openai_reply(h.body);
    if (!out.ok() && out.code == codes::bad_response) out.error = fmt::format("{} from {}", out.error, url);
    out.http_status = h.status;
    out.attempts = attempts;
    return finish(std::move(out));
  }
}

ModelList OpenAiBackend::list_models() const {
  ModelList out;
  auto j = detail::fetch_model_list(m_http, m_endpoint, "openai", "/models", m_defaults.model, "data", out);
  if (!j) return out;
  for (const auto& m : (*j)["data"])
    if (m.is_object() && m.contains("id") && m["id"].is_string()) out.models.push_back(m["id"].get<std::string>());
  return out;
}

}  // namespace t2r::llm
