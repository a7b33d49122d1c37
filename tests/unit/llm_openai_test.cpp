#include <catch2/catch.hpp>

#include <chrono>
#include <clocale>
#include <cstdio>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "t2r/llm/openai_backend.hpp"
#include "t2r/llm/rate_limit.hpp"
#include "t2r_test/llm_server.hpp"

using namespace t2r::llm;
using namespace std::chrono_literals;
using Catch::Matchers::Contains;

namespace {

EndpointOptions endpoint(const std::string& base, std::string key = "") {
  EndpointOptions e;
  e.base_url = base;
  e.api_key = std::move(key);
  e.api_key_env = "T2R_TEST_KEY";
  e.timeout = 10s;
  e.retry.initial_backoff_s = 0.01;
  e.retry.max_backoff_s = 0.05;
  return e;
}

ChatDefaults model(std::string name = "test-model") {
  ChatDefaults d;
  d.model = std::move(name);
  return d;
}

ChatRequest ask(std::string text) {
  ChatRequest r;
  r.messages = {{"system", "You are a planner."}, {"user", std::move(text)}};
  return r;
}

nlohmann::json last_body(const t2r_test::LlmTestServer& s) { return s.requests().back()["body"]; }

}  // namespace

TEST_CASE("openai: a completion reads content, finish reason, usage, model and fingerprint") {
  auto& server = t2r_test::LlmTestServer::shared();
  server.reset();
  OpenAiBackend backend(endpoint(server.openai_base()), model());
  ChatResult r = backend.complete(ask("put the apple away [[reply=pong]]"));
  REQUIRE(r.ok());
  CHECK(r.code.empty());
  CHECK(r.content == "pong");
  CHECK(r.finish_reason == "stop");
  CHECK(r.model == "test-model");
  CHECK(r.system_fingerprint == "fp_test");
  CHECK(r.usage == TokenUsage{9, 1, 10});
  CHECK(r.attempts == 1);
  CHECK(r.http_status == 200);
  CHECK(r.latency > 0us);
  CHECK_FALSE(r.from_cache);
}

TEST_CASE("openai: temperature and top_p are always sent, with seed, stop, token limit and schema when given") {
  auto& server = t2r_test::LlmTestServer::shared();
  server.reset();
  OpenAiBackend backend(endpoint(server.openai_base()), model());
  backend.complete(ask("hello"));
  auto body = last_body(server);
  CHECK(body["model"] == "test-model");
  CHECK(body["temperature"] == 0.0);
  CHECK(body["top_p"] == 1.0);
  CHECK_FALSE(body.contains("seed"));
  CHECK_FALSE(body.contains("max_tokens"));
  CHECK_FALSE(body.contains("max_completion_tokens"));
  CHECK_FALSE(body.contains("stop"));
  CHECK_FALSE(body.contains("response_format"));
  CHECK(
      body["messages"] ==
      nlohmann::json::parse(R"([{"role":"system","content":"You are a planner."},{"role":"user","content":"hello"}])"));

  ChatRequest req = ask("hello");
  req.temperature = 0.7;
  req.top_p = 0.9;
  req.seed = 42;
  req.max_tokens = 256;
  req.stop = {"END"};
  req.response_schema = JsonSchema{
      "plan",
      R"({"type":"object","properties":{"plan":{"type":"array"}},"required":["plan"],"additionalProperties":false})",
      true};
  REQUIRE(backend.complete(req).ok());
  body = last_body(server);
  CHECK(body["temperature"] == 0.7);
  CHECK(body["top_p"] == 0.9);
  CHECK(body["seed"] == 42);
  CHECK(body["max_tokens"] == 256);  // a local server reads max_tokens
  CHECK_FALSE(body.contains("max_completion_tokens"));
  CHECK(body["stop"] == nlohmann::json::array({"END"}));
  CHECK(body["response_format"]["type"] == "json_schema");
  CHECK(body["response_format"]["json_schema"]["name"] == "plan");
  CHECK(body["response_format"]["json_schema"]["strict"] == true);
  CHECK(body["response_format"]["json_schema"]["schema"]["required"][0] == "plan");
  auto headers = server.requests().back()["headers"];
  CHECK(headers["content-type"] == "application/json");
  CHECK_FALSE(headers.contains("authorization"));  // no key, no header
  CHECK(server.requests().back()["path"] == "/v1/chat/completions");
}

TEST_CASE("openai: the key goes only into the Authorization header") {
  auto& server = t2r_test::LlmTestServer::shared();
  server.reset();
  OpenAiBackend backend(endpoint(server.openai_base() + "/", "sk-header-only-123"), model());
  REQUIRE(backend.complete(ask("hi")).ok());
  auto req = server.requests().back();
  CHECK(req["headers"]["authorization"] == "Bearer sk-header-only-123");
  CHECK(req["raw"].get<std::string>().find("sk-header-only-123") == std::string::npos);
  CHECK(req["path"] == "/v1/chat/completions");  // the trailing slash of the base URL is dropped
  CHECK_THAT(backend.describe(), !Contains("sk-header-only"));
}

TEST_CASE("openai: an invalid schema is a configuration error and nothing is sent") {
  auto& server = t2r_test::LlmTestServer::shared();
  server.reset();
  OpenAiBackend backend(endpoint(server.openai_base()), model());
  ChatRequest req = ask("hi");
  req.response_schema = JsonSchema{"plan", "{not json", true};
  ChatResult r = backend.complete(req);
  CHECK(r.status == ChatStatus::ConfigError);
  CHECK(r.code == "E712");
  CHECK(r.error == "the response schema 'plan' is not a JSON object");
  CHECK(server.requests().empty());
}

TEST_CASE("openai: no model is a configuration error") {
  OpenAiBackend backend(endpoint("http://127.0.0.1:9/v1"), ChatDefaults{});
  ChatResult r = backend.complete(ask("hi"));
  CHECK(r.status == ChatStatus::ConfigError);
  CHECK(r.code == "E712");
  CHECK(r.error == "no model given: pass --model or set T2R_LLM_MODEL");
}

TEST_CASE("openai: 500 then 200 is retried and succeeds") {
  auto& server = t2r_test::LlmTestServer::shared();
  server.reset();
  OpenAiBackend backend(endpoint(server.openai_base()), model());
  ChatResult r = backend.complete(ask("go [[status=500;times=1;reply=pong]]"));
  REQUIRE(r.ok());
  CHECK(r.content == "pong");
  CHECK(r.attempts == 2);
  CHECK(server.requests().size() == 2);
}

TEST_CASE("openai: 500 every time gives E707 after 1 + 2 attempts, with the server's message") {
  auto& server = t2r_test::LlmTestServer::shared();
  server.reset();
  OpenAiBackend backend(endpoint(server.openai_base()), model());
  ChatResult r = backend.complete(ask("go [[status=503]]"));
  CHECK(r.status == ChatStatus::HttpError);
  CHECK(r.code == "E707");
  CHECK(r.http_status == 503);
  CHECK(r.attempts == 3);
  CHECK(r.error ==
        server.openai_base() + "/chat/completions failed with HTTP 503: injected status 503 (after 3 attempts)");
}

TEST_CASE("openai: 429 honours retry-after-ms and Retry-After seconds") {
  auto& server = t2r_test::LlmTestServer::shared();
  server.reset();
  auto e = endpoint(server.openai_base());
  e.retry.initial_backoff_s = 5.0;  // were Retry-After ignored, the test would wait 5 s
  e.retry.jitter = false;
  OpenAiBackend backend(e, model());
  auto start = std::chrono::steady_clock::now();
  ChatResult r = backend.complete(ask("go [[status=429;times=2;retry_after_ms=100;reply=pong]]"));
  auto took = std::chrono::steady_clock::now() - start;
  REQUIRE(r.ok());
  CHECK(r.attempts == 3);
  CHECK(took >= 200ms);
  CHECK(took < 4s);

  start = std::chrono::steady_clock::now();
  r = backend.complete(ask("go [[status=429;times=1;retry_after=1;reply=pong]]"));
  took = std::chrono::steady_clock::now() - start;
  REQUIRE(r.ok());
  CHECK(r.attempts == 2);
  CHECK(took >= 1s);
  CHECK(took < 4s);
}

TEST_CASE("openai: a Retry-After over 120 s is not waited for") {
  auto& server = t2r_test::LlmTestServer::shared();
  server.reset();
  OpenAiBackend backend(endpoint(server.openai_base()), model());
  auto start = std::chrono::steady_clock::now();
  ChatResult r = backend.complete(ask("go [[status=429;retry_after=300]]"));
  CHECK(std::chrono::steady_clock::now() - start < 2s);
  CHECK(r.code == "E706");
  CHECK(r.attempts == 1);
  CHECK(r.error == server.openai_base() +
                       "/chat/completions is rate limiting us (429 Too Many Requests): injected status 429 (the "
                       "server asked to wait 300 s before retrying, longer than the 120 s we wait; try again later); "
                       "lower --rpm or --max-concurrency");
}

TEST_CASE("openai: 400, 401, 403 and 404 are not retried and say what to check") {
  auto& server = t2r_test::LlmTestServer::shared();
  server.reset();
  OpenAiBackend backend(endpoint(server.openai_base()), model());
  std::string url = server.openai_base() + "/chat/completions";

  ChatResult r = backend.complete(ask("[[status=401]]"));
  CHECK(r.code == "E703");
  CHECK(r.attempts == 1);
  CHECK(r.error == url +
                       " answered 401 Unauthorized: injected status 401; check the API key variable T2R_TEST_KEY "
                       "(it is not set or empty)");

  r = backend.complete(ask("[[status=403;error_style=string]]"));
  CHECK(r.code == "E703");
  CHECK(r.error == url +
                       " answered 403 Forbidden: injected status 403; the key in T2R_TEST_KEY may not have access "
                       "to model 'test-model'");

  r = backend.complete(ask("[[status=400]]"));
  CHECK(r.code == "E705");
  CHECK(r.attempts == 1);
  CHECK(r.error == url + " rejected the request with HTTP 400: injected status 400");

  OpenAiBackend missing(endpoint(server.openai_base()), model("missing-model"));
  r = missing.complete(ask("hi"));
  CHECK(r.code == "E704");
  CHECK(r.http_status == 404);
  CHECK(r.attempts == 1);
  CHECK(r.error == url +
                       " answered 404 Not Found: The model `missing-model` does not exist or you do not have access "
                       "to it.; model 'missing-model' or path not found at base URL " +
                       server.openai_base() + " (OpenAI-compatible servers usually want a base URL ending in /v1)");
  CHECK(server.requests().size() == 4);
}

TEST_CASE("openai: 401 from a server that requires a key names the variable") {
  t2r_test::LlmTestServer keyed({"--api-key", "sk-right"});
  OpenAiBackend wrong(endpoint(keyed.openai_base(), "sk-wrong"), model());
  ChatResult r = wrong.complete(ask("hi"));
  CHECK(r.code == "E703");
  CHECK_THAT(r.error, Contains("Incorrect API key provided.; check the API key variable T2R_TEST_KEY (it is set, but "
                               "the server does not accept its value)"));
  OpenAiBackend right(endpoint(keyed.openai_base(), "sk-right"), model());
  CHECK(right.complete(ask("hi")).ok());
}

TEST_CASE("openai: a reply slower than the timeout is E702 and does not hang") {
  auto& server = t2r_test::LlmTestServer::shared();
  server.reset();
  auto e = endpoint(server.openai_base());
  e.timeout = 300ms;
  e.retry.max_retries = 1;
  OpenAiBackend backend(e, model());
  auto start = std::chrono::steady_clock::now();
  ChatResult r = backend.complete(ask("[[delay=3]]"));
  CHECK(std::chrono::steady_clock::now() - start < 2500ms);
  CHECK(r.status == ChatStatus::TransportError);
  CHECK(r.code == "E702");
  CHECK(r.attempts == 2);
  CHECK_THAT(r.error, Contains("no complete reply from " + server.openai_base() +
                               "/chat/completions within the time limit (--timeout 0.3 s, --connect-timeout 5 s)"));
  CHECK_THAT(r.error, Contains("(after 2 attempts)"));
}

TEST_CASE("openai: a truncated body is retried, then E701") {
  auto& server = t2r_test::LlmTestServer::shared();
  server.reset();
  OpenAiBackend backend(endpoint(server.openai_base()), model());
  ChatResult r = backend.complete(ask("[[truncate;times=1;reply=pong]]"));
  REQUIRE(r.ok());
  CHECK(r.attempts == 2);
  r = backend.complete(ask("[[truncate]]"));
  CHECK(r.status == ChatStatus::TransportError);
  CHECK(r.code == "E701");
  CHECK(r.attempts == 3);
  CHECK_THAT(r.error, Contains("closed before the whole reply arrived"));
}

TEST_CASE("openai: a refused connection is E701 naming the URL") {
  std::string base = "http://127.0.0.1:" + std::to_string(t2r_test::closed_port()) + "/v1";
  auto e = endpoint(base);
  e.retry.max_retries = 0;
  OpenAiBackend backend(e, model());
  ChatResult r = backend.complete(ask("hi"));
  CHECK(r.code == "E701");
  CHECK(r.attempts == 1);
  CHECK_THAT(r.error, Contains("cannot reach the openai server at " + base + "/chat/completions"));
  CHECK_THAT(r.error, Contains("is the server running and the base URL right?"));
}

TEST_CASE("openai: invalid JSON, length, refusal and content filter give their statuses") {
  auto& server = t2r_test::LlmTestServer::shared();
  server.reset();
  OpenAiBackend backend(endpoint(server.openai_base()), model());
  ChatResult r = backend.complete(ask("[[invalid_json]]"));
  CHECK(r.status == ChatStatus::BadResponse);
  CHECK(r.code == "E708");
  CHECK(r.attempts == 1);
  CHECK(r.error == "the reply is not valid JSON (at byte 1): <html>upstream proxy error</html> from " +
                       server.openai_base() + "/chat/completions");

  r = backend.complete(ask("[[finish=length;reply=three_hop]]"));
  CHECK(r.status == ChatStatus::Truncated);
  CHECK(r.code == "E709");
  CHECK(retryable_by_planner(r.status));
  CHECK(r.finish_reason == "length");
  CHECK_THAT(r.content, Contains("Final plan"));  // the partial reply is kept
  CHECK(r.error ==
        "the reply was cut at the token limit (finish_reason length); raise --max-tokens or shorten the prompt");

  r = backend.complete(ask("[[refusal]]"));
  CHECK(r.status == ChatStatus::Refused);
  CHECK(r.code == "E710");
  CHECK(retryable_by_planner(r.status));
  CHECK(r.content.empty());
  CHECK(r.error == "the model refused: I can't help with that.");

  r = backend.complete(ask("[[finish=content_filter]]"));
  CHECK(r.status == ChatStatus::Refused);
  CHECK(r.code == "E710");
  CHECK_FALSE(retryable_by_planner(ChatStatus::HttpError));
}

TEST_CASE("openai: parse_openai_reply rejects bodies without choices or content") {
  ChatResult r = parse_openai_reply(R"({"error":{"message":"upstream overloaded"}})");
  CHECK(r.code == "E708");
  CHECK(r.error == "the reply has no choices: upstream overloaded");
  r = parse_openai_reply(R"({"choices":[{"message":{"role":"assistant","content":null},"finish_reason":"stop"}]})");
  CHECK(r.code == "E708");
  CHECK(r.error == "the reply's message has no text content");
  r = parse_openai_reply(
      R"({"choices":[{"message":{"role":"assistant","content":"x"},"finish_reason":"tool_calls"}]})");
  CHECK(r.code == "E708");
  r = parse_openai_reply("[1,2]");
  CHECK(r.error == "the reply is not a JSON object");
  r = parse_openai_reply(
      R"({"choices":[{"message":{"content":"ok"}}],"usage":{"prompt_tokens":3,"completion_tokens":4}})");
  CHECK(r.ok());
  CHECK(r.usage.total == 7);
}

TEST_CASE("openai: max_completion_tokens for api.openai.com, max_tokens elsewhere, switching on a 400 naming it") {
  auto& server = t2r_test::LlmTestServer::shared();
  server.reset();
  ChatRequest req = ask("hi [[reject_field=max_tokens]]");
  req.max_tokens = 64;
  OpenAiBackend backend(endpoint(server.openai_base()), model());
  ChatResult r = backend.complete(req);
  REQUIRE(r.ok());
  CHECK(r.attempts == 2);
  auto sent = server.requests();
  REQUIRE(sent.size() == 2);
  CHECK(sent[0]["body"]["max_tokens"] == 64);
  CHECK(sent[1]["body"]["max_completion_tokens"] == 64);
  CHECK_FALSE(sent[1]["body"].contains("max_tokens"));
  // The switch is remembered for the rest of the run.
  r = backend.complete(req);
  REQUIRE(r.ok());
  CHECK(r.attempts == 1);

  // Forcing a field disables the switch: the 400 is reported.
  OpenAiBackend forced(endpoint(server.openai_base()), model(), TokenField::MaxTokens);
  r = forced.complete(req);
  CHECK(r.code == "E705");
  CHECK_THAT(r.error, Contains("Unsupported parameter: 'max_tokens'"));

  auto body = openai_request_body(resolve(req, model()), true);
  REQUIRE(body);
  CHECK(nlohmann::json::parse(*body)["max_completion_tokens"] == 64);
}

TEST_CASE("openai: list_models reads /models") {
  auto& server = t2r_test::LlmTestServer::shared();
  OpenAiBackend backend(endpoint(server.openai_base()), model());
  ModelList m = backend.list_models();
  REQUIRE(m.ok());
  CHECK(m.models == std::vector<std::string>{"test-model", "other-model"});
}

TEST_CASE("openai: describe names backend, model, sampling and base URL") {
  ChatDefaults d = model("gpt-4o-mini");
  d.temperature = 0.7;
  d.seed = 7;
  OpenAiBackend backend(endpoint("https://api.openai.com/v1/", "sk-secret"), d);
  CHECK(backend.describe() ==
        "openai model=gpt-4o-mini temperature=0.7 top_p=1 seed=7 base_url=https://api.openai.com/v1");
  CHECK(backend.cache_scope() == CacheScope{"openai", "https://api.openai.com/v1"});
}

namespace {

// A locale whose decimal separator is a comma: an installed one, or one compiled into a temporary directory.
bool switch_to_comma_locale() {
  for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8"})
    if (std::setlocale(LC_NUMERIC, name)) return true;
  std::string dir = "/tmp/t2r_llm_locale_" + std::to_string(::getpid());
  std::string cmd = "mkdir -p " + dir + " && localedef -i de_DE -f UTF-8 " + dir + "/de_DE.UTF-8 >/dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) return false;
  ::setenv("LOCPATH", dir.c_str(), 1);
  return std::setlocale(LC_NUMERIC, "de_DE.UTF-8") != nullptr;
}

std::string sampling_body() {
  ChatRequest r;
  r.temperature = 0.25;
  r.top_p = 0.5;
  return *openai_request_body(resolve(r, model()), false);
}

}  // namespace

TEST_CASE("openai: numbers are written the same under any C locale") {
  // LC_NUMERIC decides the decimal separator of printf and strtod; the request body must not depend on it.
  std::string before = sampling_body();
  CHECK_THAT(before, Contains("\"temperature\":0.25"));
  if (!switch_to_comma_locale()) {
    WARN("no comma-decimal locale could be installed; only the C locale was checked");
    return;
  }
  char printed[32];
  std::snprintf(printed, sizeof printed, "%.2f", 0.25);
  std::string after = sampling_body();
  auto parsed = parse_openai_reply(
      R"({"choices":[{"message":{"content":"x"},"finish_reason":"stop"}],"usage":{"prompt_tokens":1.5e1}})");
  std::setlocale(LC_NUMERIC, "C");
  CHECK(std::string(printed) == "0,25");  // the locale really is in effect
  CHECK(after == before);
  CHECK(parsed.ok());
}
