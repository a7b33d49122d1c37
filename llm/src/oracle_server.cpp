#include "t2r/llm/oracle_server.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>

#include <algorithm>
#include <atomic>
#include <optional>

#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include "loopback_http.hpp"
#include "t2r/domain/names.hpp"
#include "t2r/llm/error_codes.hpp"

namespace t2r::llm {

namespace {

using detail::ServerRequest;
using detail::ServerResponse;
using nlohmann::json;

std::string dump(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); }

// Every error, also on the Ollama routes, has the OpenAI body; both of our clients read its message.
ServerResponse error_response(int status, const std::string& message, const std::string& code,
                              const std::string& param = "") {
  json error = {{"message", message},
                {"type", status >= 500 ? "server_error" : "invalid_request_error"},
                {"param", param.empty() ? json(nullptr) : json(param)},
                {"code", code}};
  return {status, dump({{"error", std::move(error)}}), {}};
}

const char* framing_code(int status) {
  switch (status) {
    case 408: return "request_timeout";
    case 411: return "length_required";
    case 413: return "request_too_large";
    case 431: return "headers_too_large";
    case 505: return "http_version_not_supported";
    case 500: return "internal_error";
    default: return "bad_request";
  }
}

// Why a chat request is not served: status, message, OpenAI-style code and the parameter at fault.
struct Rejection {
  int status = 400;
  std::string message;
  std::string code;
  std::string param;
};
using Check = std::optional<Rejection>;

Check type_error(const std::string& where, const char* expected) {
  return Rejection{400, fmt::format("'{}' must be {}", where, expected), "invalid_type", where};
}
Check value_error(const std::string& where, std::string message) {
  return Rejection{400, std::move(message), "invalid_value", where};
}

// A member that is present and not null.
const json* member(const json& obj, const char* key) {
  auto it = obj.find(key);
  return it == obj.end() || it->is_null() ? nullptr : &*it;
}

Check read_model(const json& body, const std::string& served, std::string& out) {
  out = served;
  const json* m = member(body, "model");
  if (!m) return std::nullopt;
  if (!m->is_string()) return type_error("model", "a string");
  const std::string& asked = m->get_ref<const std::string&>();
  if (!asked.empty() && asked != served && asked != served + ":latest")
    return Rejection{404, fmt::format("the model '{}' does not exist: this server serves only '{}'", asked, served),
                     "model_not_found", "model"};
  return std::nullopt;
}

Check read_messages(const json& body, std::vector<ChatMessage>& out) {
  const json* m = member(body, "messages");
  if (!m) return Rejection{400, "missing required parameter 'messages'", "missing_required_parameter", "messages"};
  if (!m->is_array()) return type_error("messages", "an array of {\"role\": ..., \"content\": ...} objects");
  if (m->empty()) return value_error("messages", "'messages' must not be empty");
  for (std::size_t i = 0; i < m->size(); ++i) {
    const json& x = (*m)[i];
    const std::string where = fmt::format("messages[{}]", i);
    if (!x.is_object()) return type_error(where, "an object with \"role\" and \"content\"");
    const json* role = member(x, "role");
    const json* content = member(x, "content");
    if (!role || !role->is_string()) return type_error(where + ".role", "a string");
    const std::string& r = role->get_ref<const std::string&>();
    if (r != "system" && r != "user" && r != "assistant")
      return value_error(where + ".role",
                         fmt::format("'{}.role' is '{}'; expected system, user or assistant", where, r));
    if (!content || !content->is_string()) return type_error(where + ".content", "a string");
    out.push_back({r, content->get<std::string>()});
  }
  return std::nullopt;
}

Check read_stream(const json& body) {
  const json* s = member(body, "stream");
  if (!s) return std::nullopt;
  if (!s->is_boolean()) return type_error("stream", "a boolean");
  if (s->get<bool>()) return value_error("stream", "streaming is not supported: send \"stream\": false");
  return std::nullopt;
}

// temperature, top_p, seed, stop and the token limits (the last key of `token_keys` that is present wins), from `obj`
// whose members are named `prefix` + key in messages ("options.seed").
Check read_sampling(const json& obj, const std::string& prefix, std::initializer_list<const char*> token_keys,
                    bool nonpositive_limit_is_none, ChatRequest& r) {
  for (auto [key, slot] : {std::pair{"temperature", &r.temperature}, std::pair{"top_p", &r.top_p}}) {
    const json* v = member(obj, key);
    if (v && !v->is_number()) return type_error(prefix + key, "a number");
    if (v) *slot = v->get<double>();
  }
  if (const json* v = member(obj, "seed")) {
    if (!v->is_number_integer()) return type_error(prefix + "seed", "an integer");
    r.seed = v->get<std::int64_t>();
  }
  for (const char* key : token_keys) {
    const json* v = member(obj, key);
    if (!v) continue;
    if (!v->is_number_integer()) return type_error(prefix + key, "an integer");
    std::int64_t n = v->get<std::int64_t>();
    if (n < 1 && nonpositive_limit_is_none) continue;  // Ollama: -1 means no limit
    if (n < 1 || n > 100'000'000)
      return value_error(prefix + key, fmt::format("'{}{}' must be a positive integer", prefix, key));
    r.max_tokens = static_cast<int>(n);
  }
  if (const json* v = member(obj, "stop")) {
    if (v->is_string()) {
      r.stop = {v->get<std::string>()};
    } else if (v->is_array() && std::all_of(v->begin(), v->end(), [](const json& s) { return s.is_string(); })) {
      r.stop = v->get<std::vector<std::string>>();
    } else {
      return type_error(prefix + "stop", "a string or an array of strings");
    }
  }
  return std::nullopt;
}

enum class Api { OpenAi, Ollama };

Check read_chat(const std::string& text, Api api, const std::string& served, ChatRequest& r) {
  json body;
  try {
    body = json::parse(text);
  } catch (const json::parse_error& e) {
    return Rejection{400, fmt::format("the request body is not valid JSON: {}", e.what()), "invalid_json", ""};
  }
  if (!body.is_object()) return Rejection{400, "the request body is not a JSON object", "invalid_json", ""};
  if (auto bad = read_model(body, served, r.model)) return bad;
  if (auto bad = read_messages(body, r.messages)) return bad;
  if (auto bad = read_stream(body)) return bad;
  if (api == Api::Ollama) {
    const json* options = member(body, "options");
    if (options && !options->is_object()) return type_error("options", "an object");
    return options ? read_sampling(*options, "options.", {"num_predict"}, true, r) : std::nullopt;
  }
  if (const json* n = member(body, "n"); n && !(n->is_number_integer() && n->get<std::int64_t>() == 1))
    return value_error("n", "only one choice is served: 'n' must be 1");
  return read_sampling(body, "", {"max_tokens", "max_completion_tokens"}, false, r);
}

// A deterministic reply id: the FNV-1a hash of the request body.
std::string reply_id(const std::string& body) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : body) h = (h ^ c) * 1099511628211ull;
  return fmt::format("chatcmpl-{:016x}", h);
}

ServerResponse backend_failure(const ChatResult& r) {
  ServerResponse out = error_response(500, r.error.empty() ? "the backend failed" : r.error,
                                      r.code.empty() ? codes::server_error : r.code);
  // The same request fails the same way again, unless the backend's own server or network failed.
  if (r.status != ChatStatus::TransportError && r.status != ChatStatus::HttpError)
    out.headers.emplace_back("x-should-retry", "false");
  return out;
}

}  // namespace

domain::Expected<std::string> loopback_address(const std::string& host) {
  std::string h = domain::to_lower(host);
  if (h == "localhost") return std::string("127.0.0.1");
  if (h.size() > 2 && h.front() == '[' && h.back() == ']') h = h.substr(1, h.size() - 2);
  in_addr v4{};
  in6_addr v6{};
  if (::inet_pton(AF_INET, h.c_str(), &v4) == 1 && (ntohl(v4.s_addr) >> 24) == 127) return h;
  if (::inet_pton(AF_INET6, h.c_str(), &v6) == 1 && IN6_IS_ADDR_LOOPBACK(&v6)) return h;
  domain::Diagnostics ds;
  ds.error(codes::cannot_serve,
           fmt::format("'{}' is not a loopback address: the server listens only on 127.0.0.0/8, ::1 or "
                       "localhost, so that nothing outside this machine can reach it",
                       host));
  return ds;
}

struct OracleServer::Impl {
  Impl(std::shared_ptr<LlmBackend> b, ServeOptions o, std::string a)
      : backend(std::move(b)),
        options(std::move(o)),
        address(std::move(a)),
        http({[this](const ServerRequest& r) { return route(r); },
              [](int status, const std::string& why) { return error_response(status, why, framing_code(status)); }},
             {options.max_connections, 64u << 10, options.max_body_bytes, options.read_timeout}) {}

  ServerResponse route(const ServerRequest& r);
  ServerResponse chat(const ServerRequest& r, Api api);

  std::shared_ptr<LlmBackend> backend;
  ServeOptions options;
  std::string address;
  std::atomic<std::int64_t> answered{0};
  detail::LoopbackHttpServer http;
};

ServerResponse OracleServer::Impl::chat(const ServerRequest& http_request, Api api) {
  ChatRequest request;
  if (auto bad = read_chat(http_request.body, api, options.model, request))
    return error_response(bad->status, bad->message, bad->code, bad->param);
  ChatResult r = backend->complete(request);
  if (++answered >= options.max_requests && options.max_requests > 0)
    http.stop();  // this reply still goes out, with Connection: close
  if (!r.ok() && r.status != ChatStatus::Truncated) return backend_failure(r);
  // A reply cut at the token limit keeps its partial text, as a model server's does.
  const char* finish = r.status == ChatStatus::Truncated ? "length" : "stop";
  json message = {{"role", "assistant"}, {"content", r.content}};
  if (api == Api::Ollama)
    return {200,
            dump({{"model", options.model},
                  {"created_at", "1970-01-01T00:00:00Z"},
                  {"message", std::move(message)},
                  {"done", true},
                  {"done_reason", finish},
                  {"prompt_eval_count", r.usage.prompt},
                  {"eval_count", r.usage.completion}}),
            {}};
  json choice = {{"index", 0}, {"message", std::move(message)}, {"finish_reason", finish}};
  json usage = {
      {"prompt_tokens", r.usage.prompt}, {"completion_tokens", r.usage.completion}, {"total_tokens", r.usage.total}};
  return {200,
          dump({{"id", reply_id(http_request.body)},
                {"object", "chat.completion"},
                {"created", 0},
                {"model", options.model},
                {"choices", json::array({std::move(choice)})},
                {"usage", std::move(usage)}}),
          {}};
}

ServerResponse OracleServer::Impl::route(const ServerRequest& r) {
  struct Route {
    const char* method;
    const char* path;
    ServerResponse (*answer)(Impl&, const ServerRequest&);
  };
  static const Route routes[] = {
      {"POST", "/v1/chat/completions", [](Impl& s, const ServerRequest& q) { return s.chat(q, Api::OpenAi); }},
      {"POST", "/api/chat", [](Impl& s, const ServerRequest& q) { return s.chat(q, Api::Ollama); }},
      {"GET", "/v1/models",
       [](Impl& s, const ServerRequest&) {
         json model = {{"id", s.options.model}, {"object", "model"}, {"created", 0}, {"owned_by", "t2r"}};
         return ServerResponse{200, dump({{"object", "list"}, {"data", json::array({model})}}), {}};
       }},
      {"GET", "/api/tags",
       [](Impl& s, const ServerRequest&) {
         json model = {{"name", s.options.model}, {"model", s.options.model}};
         return ServerResponse{200, dump({{"models", json::array({model})}}), {}};
       }},
      {"GET", "/health",
       [](Impl&, const ServerRequest&) {
         return ServerResponse{200, R"({"status":"ok"})", {}};
       }},
  };
  std::string allowed, all;
  for (const Route& route : routes) {
    all += fmt::format("{}{} {}", all.empty() ? "" : ", ", route.method, route.path);
    if (r.path != route.path) continue;
    if (r.method == route.method) return route.answer(*this, r);
    allowed += (allowed.empty() ? "" : ", ") + std::string(route.method);
  }
  if (!allowed.empty()) {
    ServerResponse out = error_response(405, fmt::format("{} is not allowed on {}: use {}", r.method, r.path, allowed),
                                        "method_not_allowed");
    out.headers.emplace_back("Allow", allowed);
    return out;
  }
  return error_response(404, fmt::format("unknown path {} {}: this server answers {}", r.method, r.path, all),
                        "unknown_url");
}

domain::Expected<std::unique_ptr<OracleServer>> OracleServer::listen(std::shared_ptr<LlmBackend> backend,
                                                                     ServeOptions options) {
  auto address = loopback_address(options.host);
  if (!address) return address.diagnostics();
  domain::Diagnostics ds;
  if (options.port < 0 || options.port > 65535) {
    ds.error(codes::cannot_serve, fmt::format("port {} is not in [0, 65535]", options.port));
    return ds;
  }
  options.max_connections = std::max(options.max_connections, 1);
  int port = options.port;
  auto impl = std::make_unique<Impl>(std::move(backend), std::move(options), *address);
  if (std::string why = impl->http.listen(impl->address, port); !why.empty()) {
    ds.error(codes::cannot_serve, why);
    return ds;
  }
  return std::unique_ptr<OracleServer>(new OracleServer(std::move(impl)));
}

OracleServer::OracleServer(std::unique_ptr<Impl> impl) : m_impl(std::move(impl)) {}
OracleServer::~OracleServer() = default;

int OracleServer::port() const { return m_impl->http.port(); }

std::string OracleServer::base_url() const {
  const std::string& a = m_impl->address;
  return fmt::format("http://{}:{}/v1", a.find(':') != std::string::npos ? "[" + a + "]" : a, port());
}

void OracleServer::serve() { m_impl->http.serve(); }
void OracleServer::stop() noexcept { m_impl->http.stop(); }
std::int64_t OracleServer::chat_requests() const { return m_impl->answered.load(); }

}  // namespace t2r::llm
