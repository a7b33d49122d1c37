#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "t2r/llm/ollama_backend.hpp"
#include "t2r_test/llm_server.hpp"

using namespace t2r::llm;
using namespace std::chrono_literals;
using Catch::Matchers::Contains;

namespace {

EndpointOptions endpoint(const std::string& base) {
  EndpointOptions e;
  e.base_url = base;
  e.api_key_env = "T2R_TEST_KEY";
  e.timeout = 10s;
  e.retry.initial_backoff_s = 0.01;
  return e;
}

ChatDefaults model(std::string name = "llama3.1:8b") {
  ChatDefaults d;
  d.model = std::move(name);
  return d;
}

ChatRequest ask(std::string text) {
  ChatRequest r;
  r.messages = {{"user", std::move(text)}};
  return r;
}

}  // namespace

TEST_CASE("ollama: /api/chat with stream false and the sampling parameters in options") {
  auto& server = t2r_test::LlmTestServer::shared();
  server.reset();
  ChatDefaults d = model();
  d.temperature = 0.2;
  d.seed = 11;
  OllamaBackend backend(endpoint(server.ollama_base()), d);
  ChatRequest req = ask("plan it [[reply=pong]]");
  req.max_tokens = 100;
  req.stop = {"###"};
  req.response_schema = JsonSchema{"plan", R"({"type":"object"})", true};
  ChatResult r = backend.complete(req);
  REQUIRE(r.ok());
  CHECK(r.content == "pong");
  CHECK(r.finish_reason == "stop");
  CHECK(r.model == "llama3.1:8b");
  CHECK(r.usage == TokenUsage{3, 1, 4});
  auto sent = server.requests().back();
  CHECK(sent["path"] == "/api/chat");
  auto body = sent["body"];
  CHECK(body["stream"] == false);
  CHECK(body["model"] == "llama3.1:8b");
  CHECK(body["options"]["temperature"] == 0.2);
  CHECK(body["options"]["top_p"] == 1.0);
  CHECK(body["options"]["seed"] == 11);
  CHECK(body["options"]["num_predict"] == 100);
  CHECK(body["options"]["stop"] == nlohmann::json::array({"###"}));
  CHECK(body["format"] == nlohmann::json::parse(R"({"type":"object"})"));
  CHECK_FALSE(body.contains("temperature"));  // only inside options
  CHECK_FALSE(sent["headers"].contains("authorization"));
  CHECK(backend.describe() ==
        "ollama model=llama3.1:8b temperature=0.2 top_p=1 seed=11 base_url=" + server.ollama_base());
}

TEST_CASE("ollama: done_reason length is Truncated; a missing model is E704 with its message") {
  auto& server = t2r_test::LlmTestServer::shared();
  server.reset();
  OllamaBackend backend(endpoint(server.ollama_base()), model());
  ChatResult r = backend.complete(ask("[[finish=length]]"));
  CHECK(r.status == ChatStatus::Truncated);
  CHECK(r.code == "E709");
  CHECK(r.error ==
        "the reply was cut at the token limit (done_reason length); raise --max-tokens or shorten the prompt");

  OllamaBackend missing(endpoint(server.ollama_base()), model("missing:7b"));
  r = missing.complete(ask("hi"));
  CHECK(r.code == "E704");
  CHECK(r.attempts == 1);
  CHECK_THAT(r.error, Contains("answered 404 Not Found: model 'missing:7b' not found; model 'missing:7b' or path not "
                               "found at base URL " +
                               server.ollama_base()));

  r = backend.complete(ask("[[status=500;times=1;reply=pong]]"));
  REQUIRE(r.ok());
  CHECK(r.attempts == 2);
  r = backend.complete(ask("[[status=400]]"));
  CHECK(r.code == "E705");
  CHECK(r.error == server.ollama_base() + "/api/chat rejected the request with HTTP 400: injected status 400");
}

TEST_CASE("ollama: parse_ollama_reply rejects errors, stream chunks and load-only answers") {
  CHECK(parse_ollama_reply(R"({"error":"model is loading"})").error == "the server reported: model is loading");
  CHECK(parse_ollama_reply(R"({"message":{"role":"assistant","content":"x"},"done":false})").code == "E708");
  ChatResult r =
      parse_ollama_reply(R"({"message":{"role":"assistant","content":""},"done":true,"done_reason":"load"})");
  CHECK(r.code == "E708");
  CHECK(r.error == "the server only loaded the model and sent no reply (done_reason load)");
  r = parse_ollama_reply(R"({"model":"m","message":{"role":"assistant","content":"fine"},"done":true,)"
                         R"("done_reason":"stop","prompt_eval_count":12,"eval_count":5})");
  REQUIRE(r.ok());
  CHECK(r.usage == TokenUsage{12, 5, 17});
  CHECK(parse_ollama_reply("not json").code == "E708");
}

TEST_CASE("ollama: list_models reads /api/tags") {
  auto& server = t2r_test::LlmTestServer::shared();
  OllamaBackend backend(endpoint(server.ollama_base()), model());
  ModelList m = backend.list_models();
  REQUIRE(m.ok());
  CHECK(m.models == std::vector<std::string>{"llama3.1:8b"});
}
