#include "t2r/llm/chat.hpp"

#include <utility>

namespace t2r::llm {

ChatRequest resolve(const ChatRequest& request, const ChatDefaults& defaults) {
  ChatRequest r = request;
  if (r.model.empty()) r.model = defaults.model;
  if (!r.temperature) r.temperature = defaults.temperature;
  if (!r.top_p) r.top_p = defaults.top_p;
  if (!r.seed) r.seed = defaults.seed;
  if (!r.max_tokens) r.max_tokens = defaults.max_tokens;
  return r;
}

std::string_view to_string(ChatStatus s) {
  switch (s) {
    case ChatStatus::Ok: return "ok";
    case ChatStatus::Truncated: return "truncated";
    case ChatStatus::Refused: return "refused";
    case ChatStatus::TransportError: return "transport-error";
    case ChatStatus::HttpError: return "http-error";
    case ChatStatus::BadResponse: return "bad-response";
    case ChatStatus::ReplayMiss: return "replay-miss";
    case ChatStatus::ConfigError: return "config-error";
  }
  return "unknown";
}

ChatResult make_failure(ChatStatus status, std::string code, std::string message) {
  ChatResult r;
  r.status = status;
  r.code = std::move(code);
  r.error = std::move(message);
  return r;
}

}  // namespace t2r::llm
