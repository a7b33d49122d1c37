// `t2r llm serve-oracle` end to end: the oracle served over loopback HTTP answers an OpenAI (and an Ollama) client
// exactly as the in-process oracle answers the same messages; bad requests get clean 4xx answers with the OpenAI
// error body; flags and hosts that are not loopback are usage errors; SIGTERM, SIGINT and --max-requests stop it
// with exit 0.
#include <signal.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <fmt/format.h>

#include "t2r/engine/grounding.hpp"
#include "t2r/llm/backend_config.hpp"
#include "t2r/llm/offline_prompt.hpp"
#include "t2r/llm/oracle_backend.hpp"
#include "t2r/llm/replanning_prompt.hpp"
#include "t2r/translators/load.hpp"
#include "t2r_test/raw_http.hpp"
#include "t2r_test/served_oracle.hpp"

using namespace t2r;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

const std::string src = T2R_SOURCE_DIR;

std::shared_ptr<engine::GroundedTask> shipped(const std::string& task) {
  auto p = translators::load_problem(src + "/tasks/domains/kitchen.t2r", src + "/tasks/kitchen/" + task + ".task");
  REQUIRE(p.ok());
  engine::GroundingOptions opt;
  opt.may_change = p->task->interference_atoms();
  auto g = engine::ground(p->task, opt);
  REQUIRE(g.ok());
  return std::make_shared<engine::GroundedTask>(std::move(g.value()));
}

// Real prompts: the Off-Planner's for three shipped tasks, a repair round after a rejected reply, free text.
std::vector<llm::ChatRequest> real_requests() {
  auto lib = llm::PromptLibrary::load();
  INFO(domain::render(lib.diagnostics()));
  REQUIRE(lib.ok());
  std::vector<llm::ChatRequest> out;
  for (const char* task : {"wash_lettuce", "cool_potato", "bowl_pencil"})
    out.push_back(llm::build_offline_request(*lib, *shipped(task)));
  // A repair round: the conversation so far, the rejected reply (an assistant message) and the verifier's verdict.
  out.push_back(llm::build_repair_request(*lib, out.front(),
                                          "def put_washed_lettuce_in_the_refrigerator():\n    "
                                          "pick('Lettuce', 'Fridge')\n",
                                          "Plan failed to execute at step 1 (1-based): Pick(Lettuce, Fridge)\n"
                                          "  unsatisfied precondition: open(Fridge)"));
  const auto& repair = out.back().messages;
  REQUIRE(std::any_of(repair.begin(), repair.end(), [](const auto& m) { return m.role == "assistant"; }));
  llm::ChatRequest free_text;
  free_text.messages = {{"user", "Reply with the single word: pong"}};
  out.push_back(free_text);
  return out;
}

std::shared_ptr<llm::LlmBackend> client(llm::BackendKind kind, const std::string& base_url) {
  llm::BackendConfig config;
  config.kind = kind;
  config.base_url = base_url;
  config.model = "oracle";
  config.timeout_s = 120;
  config.env = [](const std::string&) -> std::optional<std::string> { return std::nullopt; };  // no key, no proxy
  auto backend = llm::make_backend(config, t2r::llm::make_oracle_backend);
  INFO(domain::render(backend.diagnostics()));
  REQUIRE(backend.ok());
  return *backend;
}

// The served reply of a backend equals the in-process one: same status and code, same text, same token counts.
void check_same(const llm::ChatResult& in_process, const llm::ChatResult& served) {
  INFO("in-process: " << in_process.code << " " << in_process.error << "\nserved: " << served.code << " "
                      << served.error);
  CHECK(served.status == in_process.status);
  CHECK(served.code == in_process.code);
  CHECK(served.content == in_process.content);
  CHECK(served.usage == in_process.usage);
  CHECK(served.attempts == 1);
  if (in_process.ok()) {
    CHECK_FALSE(served.content.empty());
    CHECK(served.model == "oracle");
    CHECK(served.finish_reason == "stop");
  } else {
    CHECK(served.http_status == 500);  // the failure came over HTTP with the backend's own code
    CHECK_THAT(served.error, Contains(in_process.error));
  }
}

// The error body every 4xx has: {"error": {"message", "type", "param", "code"}}.
void check_error(const t2r_test::RawResponse& r, int status, const std::string& code, const std::string& message,
                 const nlohmann::json& param = nullptr) {
  INFO(r.body);
  CHECK(r.status == status);
  CHECK(r.header("content-type") == "application/json");
  nlohmann::json e = r.json()["error"];
  CHECK(e["type"] == (status >= 500 ? "server_error" : "invalid_request_error"));
  CHECK(e["code"] == code);
  CHECK(e["param"] == param);
  CHECK_THAT(e["message"].get<std::string>(), StartsWith(message));
}

const std::string chat_path = "/v1/chat/completions";

}  // namespace

TEST_CASE("serve-oracle: an OpenAI client gets exactly the in-process oracle's answers", "[cli][serve-oracle]") {
  t2r_test::ServedOracle served({"--port", "0"});
  REQUIRE(served.read_port());
  auto openai = client(llm::BackendKind::OpenAi, served.base_url());
  llm::OracleBackend oracle(llm::OracleOptions{});
  auto requests = real_requests();
  for (const auto& request : requests) {
    INFO(request.messages.back().content.substr(0, 200));
    check_same(oracle.complete(request), openai->complete(request));
  }
  // Ollama's native API, the same answer again.
  auto ollama = client(llm::BackendKind::Ollama, served.root());
  check_same(oracle.complete(requests.front()), ollama->complete(requests.front()));

  // The wire format of a reply, read raw.
  t2r_test::RawConnection c(served.port());
  nlohmann::json body = {{"model", "oracle"}, {"messages", {{{"role", "user"}, {"content", "Reply with pong"}}}}};
  REQUIRE(c.send(t2r_test::post(chat_path, body.dump())));
  auto raw = c.read_response();
  nlohmann::json j = raw.json();
  INFO(raw.body);
  if (raw.status == 200) {
    CHECK(j["object"] == "chat.completion");
    CHECK(j["created"] == 0);
    CHECK(j["model"] == "oracle");
    CHECK_THAT(j["id"].get<std::string>(), StartsWith("chatcmpl-"));
    CHECK(j["choices"][0]["index"] == 0);
    CHECK(j["choices"][0]["message"]["role"] == "assistant");
    CHECK(j["choices"][0]["finish_reason"] == "stop");
    auto u = j["usage"];
    CHECK(u["total_tokens"] == u["prompt_tokens"].get<int>() + u["completion_tokens"].get<int>());
  } else {
    CHECK(raw.status == 500);
    CHECK(raw.header("x-should-retry") == "false");
    CHECK(j["error"]["type"] == "server_error");
    CHECK_THAT(j["error"]["code"].get<std::string>(), StartsWith("E7"));
  }

  served.signal(SIGINT);
  CHECK(served.wait_exit() == 0);
  CHECK_THAT(served.err(), Contains(fmt::format("stopped after {} chat requests", requests.size() + 2)));
}

TEST_CASE("serve-oracle: bad requests get a clean 4xx with the OpenAI error body", "[cli][serve-oracle]") {
  t2r_test::ServedOracle served({"--port", "0"});
  REQUIRE(served.read_port());
  const int port = served.port();
  {
    // Bad bodies on one keep-alive connection: each is answered and the connection stays usable.
    t2r_test::RawConnection c(port);
    auto ask = [&](const std::string& request) {
      REQUIRE(c.send(request));
      return c.read_response();
    };
    check_error(ask(t2r_test::post(chat_path, R"({"model": "oracle", "messages": [)")), 400, "invalid_json",
                "the request body is not valid JSON: ");
    check_error(ask(t2r_test::post(chat_path, "[1, 2]")), 400, "invalid_json", "the request body is not a JSON object");
    check_error(ask(t2r_test::post(chat_path, R"({"model": "oracle"})")), 400, "missing_required_parameter",
                "missing required parameter 'messages'", "messages");
    check_error(ask(t2r_test::post(chat_path, R"({"messages": "hi"})")), 400, "invalid_type",
                "'messages' must be an array", "messages");
    check_error(ask(t2r_test::post(chat_path, R"({"messages": []})")), 400, "invalid_value",
                "'messages' must not be empty", "messages");
    check_error(ask(t2r_test::post(chat_path, R"({"messages": [{"role": "user", "content": 5}]})")), 400,
                "invalid_type", "'messages[0].content' must be a string", "messages[0].content");
    check_error(ask(t2r_test::post(chat_path, R"({"messages": [{"role": "robot", "content": "x"}]})")), 400,
                "invalid_value", "'messages[0].role' is 'robot'; expected system, user or assistant",
                "messages[0].role");
    check_error(ask(t2r_test::post(chat_path, R"({"messages": [{"role": "user", "content": "x"}], "stream": true})")),
                400, "invalid_value", "streaming is not supported", "stream");
    check_error(ask(t2r_test::post(chat_path, R"({"messages": [{"role": "user", "content": "x"}], "seed": "7"})")), 400,
                "invalid_type", "'seed' must be an integer", "seed");
    check_error(
        ask(t2r_test::post(chat_path, R"({"model": "gpt-4o", "messages": [{"role": "user", "content": "x"}]})")), 404,
        "model_not_found", "the model 'gpt-4o' does not exist: this server serves only 'oracle'", "model");
    check_error(ask(t2r_test::post("/api/chat", R"({"model": "oracle", "messages": [], "stream": false})")), 400,
                "invalid_value", "'messages' must not be empty", "messages");
    check_error(ask("GET /v1/completions HTTP/1.1\r\nHost: x\r\n\r\n"), 404, "unknown_url",
                "unknown path GET /v1/completions: this server answers POST /v1/chat/completions");
    auto wrong_method = ask("GET /v1/chat/completions HTTP/1.1\r\nHost: x\r\n\r\n");
    check_error(wrong_method, 405, "method_not_allowed", "GET is not allowed on /v1/chat/completions: use POST");
    CHECK(wrong_method.header("allow") == "POST");
    CHECK(wrong_method.header("connection") == "keep-alive");

    auto health = ask("GET /health HTTP/1.1\r\nHost: x\r\n\r\n");
    CHECK(health.status == 200);
    CHECK(health.json() == nlohmann::json{{"status", "ok"}});
    auto models = ask("GET /v1/models HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
    CHECK(models.status == 200);
    CHECK(models.json()["object"] == "list");
    CHECK(models.json()["data"][0]["id"] == "oracle");
    CHECK(models.json()["data"][0]["object"] == "model");
    CHECK(models.header("connection") == "close");
    CHECK(c.closed_by_peer());
  }
  // Framing errors close the connection after the answer.
  auto framing = [&](const std::string& request, int status, const std::string& code, const std::string& message) {
    t2r_test::RawConnection c(port);
    REQUIRE(c.send(request));
    auto r = c.read_response();
    check_error(r, status, code, message);
    CHECK(r.header("connection") == "close");
    CHECK(c.closed_by_peer());
  };
  framing("POST /v1/chat/completions HTTP/1.1\r\nHost: x\r\nContent-Length: 9437184\r\n\r\n" + std::string(4096, 'x'),
          413, "request_too_large", "the request body has 9437184 bytes; at most 8388608 are accepted");
  framing("POST /v1/chat/completions HTTP/1.1\r\nHost: x\r\n\r\n", 411, "length_required",
          "a POST request needs a Content-Length header");
  framing("POST /v1/chat/completions HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: chunked\r\n\r\n2\r\n{}\r\n0\r\n\r\n",
          411, "length_required", "chunked request bodies are not supported");
  framing("POST /v1/chat/completions HTTP/1.1\r\nContent-Length: -5\r\n\r\n", 400, "bad_request",
          "invalid Content-Length '-5'");
  framing("hello\r\n\r\n", 400, "bad_request", "the request line is not 'METHOD /path HTTP/1.1'");
  framing("GET /health HTTP/2.0\r\n\r\n", 505, "http_version_not_supported", "HTTP/2.0 is not supported");

  served.signal(SIGTERM);
  CHECK(served.wait_exit() == 0);
  std::string err = served.err();
  CHECK_THAT(err, StartsWith("serving the oracle backend on http://127.0.0.1:" + std::to_string(port) +
                             "/v1 (Ctrl-C to stop)\n"));
  CHECK_THAT(err, Contains("stopped after 0 chat requests"));  // bad requests never reach the backend
}

TEST_CASE("serve-oracle --max-requests N stops by itself after N chat requests", "[cli][serve-oracle]") {
  t2r_test::ServedOracle served({"--max-requests", "2", "--host", "localhost"});
  REQUIRE(served.read_port());
  std::string chat = R"({"model": "oracle", "messages": [{"role": "user", "content": "Put the apple away."}]})";
  t2r_test::RawConnection c(served.port());
  REQUIRE(c.send(t2r_test::post(chat_path, "{}")));
  CHECK(c.read_response().status == 400);
  for (int i = 0; i < 2; ++i) {
    REQUIRE(c.send(t2r_test::post(chat_path, chat)));
    auto r = c.read_response();
    CHECK((r.status == 200 || r.status == 500));  // an answer or the oracle's failure: both are answered requests
    CHECK(r.header("connection") == (i == 0 ? "keep-alive" : "close"));
  }
  CHECK(served.wait_exit() == 0);
  CHECK_THAT(served.err(), Contains("stopped after 2 chat requests"));
}

TEST_CASE("serve-oracle: flags, a host that is not loopback and a port in use are usage errors",
          "[cli][serve-oracle]") {
  auto usage_error = [](std::vector<std::string> args, const std::string& message) {
    t2r_test::ServedOracle s(std::move(args));
    CHECK(s.wait_exit() == 2);
    CHECK_THAT(s.err(), Contains(message));
    CHECK(s.rest_of_stdout().empty());  // no PORT line
  };
  usage_error({"--host", "0.0.0.0"},
              "error[E714]: '0.0.0.0' is not a loopback address: the server listens only on 127.0.0.0/8, ::1 or "
              "localhost");
  usage_error({"--host", "192.168.1.10"}, "error[E714]: '192.168.1.10' is not a loopback address");
  usage_error({"--host", "example.com"}, "error[E714]: 'example.com' is not a loopback address");
  usage_error({"--port", "70000"}, "option '--port' needs a number in [0, 65535], got '70000'");
  usage_error({"--port", "80.5"}, "option '--port' needs a whole number, got '80.5'");
  usage_error({"--max-requests", "-1"}, "option '--max-requests' needs a number");
  usage_error({"--bind", "x"}, "unknown option '--bind'");
  usage_error({"extra"}, "unexpected argument 'extra'");

  t2r_test::ServedOracle first({});
  REQUIRE(first.read_port());
  usage_error({"--port", std::to_string(first.port())},
              "error[E714]: cannot listen on 127.0.0.1:" + std::to_string(first.port()) + ": Address already in use");
  first.signal(SIGTERM);
  CHECK(first.wait_exit() == 0);

  t2r_test::ServedOracle help({"--help"});
  CHECK(help.wait_exit() == 0);
  std::string text = help.rest_of_stdout();
  CHECK_THAT(text, StartsWith("usage: t2r llm serve-oracle [--port P] [--host H] [--max-requests N]\n"));
  CHECK_THAT(text, Contains("Prints `PORT <n>` on the first line"));
  CHECK_THAT(text, Contains("Exit codes: 0 stopped by a signal or after --max-requests, 2 usage error"));
}
