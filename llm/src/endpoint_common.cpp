#include "endpoint_common.hpp"

#include <nlohmann/json.hpp>

#include <fmt/format.h>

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
          ChatStatus::TransportError, "E701",
          fmt::format("cannot reach the {} server at {}: {} ({}); is the server running and the base URL right?",
                      ctx.kind, ctx.url, h.error, attempts_text(r)));
    case HttpOutcome::Truncated:
      return fail(ChatStatus::TransportError, "E701",
                  fmt::format("the connection to {} closed before the whole reply arrived: {} ({})", ctx.url, h.error,
                              attempts_text(r)));
    case HttpOutcome::TimedOut:
      return fail(ChatStatus::TransportError, "E702",
                  fmt::format("no complete reply from {} within the time limit (--timeout {} s, --connect-timeout {} "
                              "s): {} ({})",
                              ctx.url, seconds_text(ctx.timeout), seconds_text(ctx.connect_timeout), h.error,
                              attempts_text(r)));
    case HttpOutcome::TooLarge:
      return fail(ChatStatus::BadResponse, "E708", fmt::format("the reply from {} is too large: {}", ctx.url, h.error));
    case HttpOutcome::OtherError:
      return fail(ChatStatus::TransportError, "E701", fmt::format("request to {} failed: {}", ctx.url, h.error));
    case HttpOutcome::Response: break;
  }
  std::string server = server_message(h.body);
  long s = h.status;
  if (s == 401)
    return fail(ChatStatus::HttpError, "E703",
                with_server_message(fmt::format("{} answered 401 Unauthorized", ctx.url), server) +
                    fmt::format("; check the API key variable {} ({})", ctx.api_key_env,
                                ctx.api_key_set ? "it is set, but the server does not accept its value"
                                                : "it is not set or empty"));
  if (s == 403)
    return fail(ChatStatus::HttpError, "E703",
                with_server_message(fmt::format("{} answered 403 Forbidden", ctx.url), server) +
                    fmt::format("; the key in {} may not have access to model '{}'", ctx.api_key_env, ctx.model));
  if (s == 404)
    return fail(
        ChatStatus::HttpError, "E704",
        with_server_message(fmt::format("{} answered 404 Not Found", ctx.url), server) +
            fmt::format("; model '{}' or path not found at base URL {}{}", ctx.model, ctx.base_url,
                        ctx.kind == "ollama" ? " (the native Ollama API wants the server root, e.g. "
                                               "http://localhost:11434; for its /v1 API use --llm openai)"
                                             : " (OpenAI-compatible servers usually want a base URL ending in /v1)"));
  if (s == 429)
    return fail(ChatStatus::HttpError, "E706",
                with_server_message(fmt::format("{} is rate limiting us (429 Too Many Requests)", ctx.url), server) +
                    fmt::format(" ({}); lower --rpm or --max-concurrency", attempts_text(r)));
  if (s >= 500 || s == 408 || s == 409)
    return fail(ChatStatus::HttpError, "E707",
                with_server_message(fmt::format("{} failed with HTTP {}", ctx.url, s), server) +
                    fmt::format(" ({})", attempts_text(r)));
  return fail(ChatStatus::HttpError, "E705",
              with_server_message(fmt::format("{} rejected the request with HTTP {}", ctx.url, s), server));
}

}  // namespace t2r::llm::detail
