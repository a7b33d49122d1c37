#include "endpoint_common.hpp"

#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include "t2r/llm/error_codes.hpp"

namespace t2r::llm::detail {

std::string normalise_base(std::string base) {
  while (!base.empty() && base.back() == '/') base.pop_back();
  return base;
}

std::string join_url(const std::string& base, std::string_view path) {
  return normalise_base(base) + std::string(path);
}

std::string redact(std::string text, const std::string& secret) {
  if (secret.empty()) return text;
  for (std::size_t pos = text.find(secret); pos != std::string::npos; pos = text.find(secret, pos))
    text.replace(pos, secret.size(), "[redacted]");
  return text;
}

std::string excerpt(std::string_view body, std::size_t max_chars) {
  std::string out;
  for (char c : body) {
    if (out.size() >= max_chars) {
      out += "...";
      break;
    }
    unsigned char u = static_cast<unsigned char>(c);
    if (c == '\n' || c == '\r' || c == '\t')
      out += ' ';
    else if (u < 0x20 || u == 0x7f)
      out += '?';
    else
      out += c;
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

std::string server_message(const std::string& body) {
  if (body.empty()) return "";
  nlohmann::json j = nlohmann::json::parse(body, nullptr, false);
  if (!j.is_discarded() && j.is_object()) {
    auto text_of = [](const nlohmann::json& v) -> std::string {
      if (v.is_string()) return v.get<std::string>();
      return "";
    };
    if (auto it = j.find("error"); it != j.end()) {
      if (it->is_string()) return excerpt(it->get<std::string>(), 500);
      if (it->is_object()) {
        std::string msg = it->contains("message") ? text_of((*it)["message"]) : "";
        if (!msg.empty()) return excerpt(msg, 500);
      }
    }
    for (const char* key : {"message", "detail"})
      if (auto it = j.find(key); it != j.end() && it->is_string()) return excerpt(it->get<std::string>(), 500);
  }
  return excerpt(body);
}

std::string number_text(double v) { return fmt::format("{}", v); }

namespace {

std::string seconds_text(std::chrono::milliseconds ms) { return number_text(static_cast<double>(ms.count()) / 1000.0); }

std::string attempts_text(const RetriedResponse& r) {
  return r.stop_reason.empty() ? (r.attempts == 1 ? "after 1 attempt" : fmt::format("after {} attempts", r.attempts))
                               : r.stop_reason;
}

std::string with_server_message(const std::string& head, const std::string& server) {
  return server.empty() ? head : head + ": " + server;
}

// A t2r server (`t2r llm serve-oracle`) relays its backend's failure with the backend's own code in error.code;
// the result keeps that code and its status, so a served backend fails as it does in-process.
std::optional<ChatStatus> relayed_status(const std::string& body, std::string& code) {
  nlohmann::json j = nlohmann::json::parse(body, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("error") || !j["error"].is_object()) return std::nullopt;
  code = string_or_empty(j["error"], "code");
  if (code.size() != 4 || code.compare(0, 2, "E7") != 0) return std::nullopt;
  static const std::pair<const char*, ChatStatus> statuses[] = {
      {codes::connect_failed, ChatStatus::TransportError},
      {codes::timed_out, ChatStatus::TransportError},
      {codes::unauthorized, ChatStatus::HttpError},
      {codes::not_found, ChatStatus::HttpError},
      {codes::rejected, ChatStatus::HttpError},
      {codes::rate_limited, ChatStatus::HttpError},
      {codes::server_error, ChatStatus::HttpError},
      {codes::bad_response, ChatStatus::BadResponse},
      {codes::truncated, ChatStatus::Truncated},
      {codes::refused, ChatStatus::Refused},
      {codes::replay_miss, ChatStatus::ReplayMiss},
      {codes::config_error, ChatStatus::ConfigError},
  };
  for (const auto& [c, status] : statuses)
    if (code == c) return status;
  return std::nullopt;
}

}  // namespace

ChatResult failure_from(const RetriedResponse& r, const FailureContext& ctx) {
  const HttpResponse& h = r.last;
  ChatResult out;
  out.attempts = r.attempts;
  out.http_status = h.status;
  auto fail = [&](ChatStatus status, const char* code, std::string message) {
    out.status = status;
    out.code = code;
    out.error = std::move(message);
    return out;
  };
  switch (h.outcome) {
    case HttpOutcome::ConnectFailed:
      return fail(
          ChatStatus::TransportError, codes::connect_failed,
          fmt::format("cannot reach the {} server at {}: {} ({}); is the server running and the base URL right?",
                      ctx.kind, ctx.url, h.error, attempts_text(r)));
    case HttpOutcome::Truncated:
      return fail(ChatStatus::TransportError, codes::connect_failed,
                  fmt::format("the connection to {} closed before the whole reply arrived: {} ({})", ctx.url, h.error,
                              attempts_text(r)));
    case HttpOutcome::TimedOut:
      return fail(ChatStatus::TransportError, codes::timed_out,
                  fmt::format("no complete reply from {} within the time limit (--timeout {} s, --connect-timeout {} "
                              "s): {} ({})",
                              ctx.url, seconds_text(ctx.timeout), seconds_text(ctx.connect_timeout), h.error,
                              attempts_text(r)));
    case HttpOutcome::TooLarge:
      return fail(ChatStatus::BadResponse, codes::bad_response,
                  fmt::format("the reply from {} is too large: {}", ctx.url, h.error));
    case HttpOutcome::OtherError:
      return fail(ChatStatus::TransportError, codes::connect_failed,
                  fmt::format("request to {} failed: {}", ctx.url, h.error));
    case HttpOutcome::Response: break;
  }
  std::string server = server_message(h.body);
  long s = h.status;
  std::string relayed_code;
  if (auto status = relayed_status(h.body, relayed_code); status && s >= 400) {
    out.status = *status;
    out.code = relayed_code;
    out.error = with_server_message(fmt::format("{} answered HTTP {}", ctx.url, s), server);
    return out;
  }
  if (s == 401)
    return fail(ChatStatus::HttpError, codes::unauthorized,
                with_server_message(fmt::format("{} answered 401 Unauthorized", ctx.url), server) +
                    fmt::format("; check the API key variable {} ({})", ctx.api_key_env,
                                ctx.api_key_set ? "it is set, but the server does not accept its value"
                                                : "it is not set or empty"));
  if (s == 403)
    return fail(ChatStatus::HttpError, codes::unauthorized,
                with_server_message(fmt::format("{} answered 403 Forbidden", ctx.url), server) +
                    fmt::format("; the key in {} may not have access to model '{}'", ctx.api_key_env, ctx.model));
  if (s == 404)
    return fail(
        ChatStatus::HttpError, codes::not_found,
        with_server_message(fmt::format("{} answered 404 Not Found", ctx.url), server) +
            fmt::format("; model '{}' or path not found at base URL {}{}", ctx.model, ctx.base_url,
                        ctx.kind == "ollama" ? " (the native Ollama API wants the server root, e.g. "
                                               "http://localhost:11434; for its /v1 API use --llm openai)"
                                             : " (OpenAI-compatible servers usually want a base URL ending in /v1)"));
  if (s == 429)
    return fail(ChatStatus::HttpError, codes::rate_limited,
                with_server_message(fmt::format("{} is rate limiting us (429 Too Many Requests)", ctx.url), server) +
                    fmt::format(" ({}); lower --rpm or --max-concurrency", attempts_text(r)));
  if (s >= 500 || s == 408 || s == 409)
    return fail(ChatStatus::HttpError, codes::server_error,
                with_server_message(fmt::format("{} failed with HTTP {}", ctx.url, s), server) +
                    fmt::format(" ({})", attempts_text(r)));
  return fail(ChatStatus::HttpError, codes::rejected,
              with_server_message(fmt::format("{} rejected the request with HTTP {}", ctx.url, s), server));
}

std::string describe_endpoint(const std::string& kind, const ChatDefaults& d, const std::string& base_url) {
  return fmt::format("{} model={} temperature={} top_p={} seed={} base_url={}", kind,
                     d.model.empty() ? "(none)" : d.model, number_text(d.temperature), number_text(d.top_p),
                     d.seed ? std::to_string(*d.seed) : "none", base_url);
}

std::string string_or_empty(const nlohmann::json& obj, const char* key) {
  auto it = obj.find(key);
  return it != obj.end() && it->is_string() ? it->get<std::string>() : std::string();
}

std::int64_t int_or_zero(const nlohmann::json& obj, const char* key) {
  auto it = obj.find(key);
  return it != obj.end() && it->is_number_integer() ? it->get<std::int64_t>() : 0;
}

nlohmann::json messages_json(const ChatRequest& r) {
  nlohmann::json messages = nlohmann::json::array();
  for (const auto& m : r.messages) messages.push_back({{"role", m.role}, {"content", m.content}});
  return messages;
}

domain::Expected<nlohmann::json> response_schema_json(const JsonSchema& schema) {
  nlohmann::json j = nlohmann::json::parse(schema.schema_json, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    domain::Diagnostics ds;
    ds.error(codes::config_error, fmt::format("the response schema '{}' is not a JSON object", schema.name));
    return ds;
  }
  return j;
}

std::string body_text(const nlohmann::json& body) {
  return body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

ChatResult reply_failure(ChatResult out, ChatStatus status, const char* code, std::string message) {
  out.status = status;
  out.code = code;
  out.error = std::move(message);
  return out;
}

ReplyJson parse_reply_object(const std::string& body) {
  ReplyJson r;
  try {
    r.json = nlohmann::json::parse(body);
  } catch (const nlohmann::json::parse_error& e) {
    r.failure = reply_failure({}, ChatStatus::BadResponse, codes::bad_response,
                              fmt::format("the reply is not valid JSON (at byte {}): {}", e.byte, excerpt(body)));
    return r;
  }
  if (!r.json.is_object())
    r.failure = reply_failure({}, ChatStatus::BadResponse, codes::bad_response, "the reply is not a JSON object");
  return r;
}

HttpRequest endpoint_request(const EndpointOptions& e, std::string url, std::optional<std::string> body) {
  HttpRequest http;
  http.url = std::move(url);
  http.headers = {"Accept: application/json"};
  if (body) {
    http.method = "POST";
    http.headers.push_back("Content-Type: application/json");
    http.body = std::move(*body);
  } else {
    http.method = "GET";
  }
  if (!e.api_key.empty()) http.headers.push_back("Authorization: Bearer " + e.api_key);
  http.connect_timeout = e.connect_timeout;
  http.timeout = e.timeout;
  return http;
}

bool is_2xx(const HttpResponse& h) { return h.outcome == HttpOutcome::Response && h.status >= 200 && h.status < 300; }

FailureContext failure_context(std::string kind, std::string url, const EndpointOptions& e, std::string model) {
  return {std::move(kind), std::move(url),     e.base_url, std::move(model),
          e.api_key_env,   !e.api_key.empty(), e.timeout,  e.connect_timeout};
}

ChatResult finish_result(ChatResult out, const EndpointOptions& e, std::chrono::steady_clock::time_point started) {
  out.error = redact(std::move(out.error), e.api_key);
  out.latency = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - started);
  return out;
}

std::optional<nlohmann::json> fetch_model_list(const HttpClient& http, const EndpointOptions& e,
                                               const std::string& kind, const std::string& path,
                                               const std::string& model, const char* expected_member, ModelList& out) {
  HttpRequest req = endpoint_request(e, join_url(e.base_url, path), std::nullopt);
  RetriedResponse sent = send_with_retries(http, req, e.retry, e.limiter.get());
  out.latency = sent.last.elapsed;
  out.http_status = sent.last.status;
  if (!is_2xx(sent.last)) {
    ChatResult f = failure_from(sent, failure_context(kind, req.url, e, model));
    out.status = f.status;
    out.code = f.code;
    out.error = redact(f.error, e.api_key);
    return std::nullopt;
  }
  nlohmann::json j = nlohmann::json::parse(sent.last.body, nullptr, false);
  auto member = j.is_object() ? j.find(expected_member) : j.end();
  if (j.is_discarded() || !j.is_object() || member == j.end() || !member->is_array()) {
    out.status = ChatStatus::BadResponse;
    out.code = codes::bad_response;
    out.error = redact(fmt::format("the model list from {} is not {{\"{}\":[...]}}: {}", req.url, expected_member,
                                   excerpt(sent.last.body)),
                       e.api_key);
    return std::nullopt;
  }
  return j;
}

}  // namespace t2r::llm::detail
