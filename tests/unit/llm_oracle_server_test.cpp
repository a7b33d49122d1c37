// OracleServer in-process, serving a scripted backend: what our OpenAI and Ollama clients read back is exactly what
// the backend wrote (content, usage, failures with their codes), what the backend receives is what the client sent,
// and the HTTP side holds up: bounded connections, keep-alive and pipelining, a stalled client timed out, stop().
#include <stdlib.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include "t2r/llm/ollama_backend.hpp"
#include "t2r/llm/openai_backend.hpp"
#include "t2r/llm/oracle_server.hpp"
#include "t2r_test/raw_http.hpp"

using namespace t2r::llm;
using namespace std::chrono_literals;
using Catch::Matchers::Contains;

namespace {

// Answers "answer to: <last message>" with fixed token counts; "fail" and "cut" in the last message fail.
class Scripted : public LlmBackend {
 public:
  explicit Scripted(std::chrono::milliseconds delay = 0ms) : m_delay(delay) {}
  ChatResult complete(const ChatRequest& request) override {
    {
      std::lock_guard lock(m_mutex);
      m_requests.push_back(request);
      m_peak = std::max(m_peak, ++m_in_flight);
    }
    std::this_thread::sleep_for(m_delay);
    {
      std::lock_guard lock(m_mutex);
      --m_in_flight;
    }
    const std::string& last = request.messages.back().content;
    if (last == "fail") return make_failure(ChatStatus::ConfigError, "E712", "scripted: cannot read this");
    ChatResult r = last == "cut" ? make_failure(ChatStatus::Truncated, "E709", "cut") : ChatResult{};
    r.content = last == "cut" ? "partial" : "answer to: " + last;
    r.usage = {11, 7, 18};
    r.model = "scripted";
    return r;
  }
  std::string describe() const override { return "scripted"; }
  std::vector<ChatRequest> requests() {
    std::lock_guard lock(m_mutex);
    return m_requests;
  }
  int peak() {
    std::lock_guard lock(m_mutex);
    return m_peak;
  }

 private:
  std::chrono::milliseconds m_delay;
  std::mutex m_mutex;
  std::vector<ChatRequest> m_requests;
  int m_in_flight = 0, m_peak = 0;
};

// A server on a free port, serving on its own thread until the end of the test.
struct Running {
  explicit Running(std::shared_ptr<Scripted> b, ServeOptions options = {}) : backend(std::move(b)) {
    ::setenv("NO_PROXY", "127.0.0.1,localhost", 1);  // loopback requests never go through a proxy
    ::setenv("no_proxy", "127.0.0.1,localhost", 1);
    auto s = OracleServer::listen(backend, options);
    REQUIRE(s.ok());
    server = std::move(*s);
    thread = std::thread([this] { server->serve(); });
  }
  ~Running() {
    server->stop();
    thread.join();
  }
  EndpointOptions endpoint(bool ollama = false) const {
    EndpointOptions e;
    e.base_url = ollama ? "http://127.0.0.1:" + std::to_string(server->port()) : server->base_url();
    e.timeout = 20s;
    e.retry.initial_backoff_s = 0.01;
    return e;
  }

  std::shared_ptr<Scripted> backend;
  std::unique_ptr<OracleServer> server;
  std::thread thread;
};

ChatDefaults oracle_model() {
  ChatDefaults d;
  d.model = "oracle";
  return d;
}

ChatRequest ask(std::string text) {
  ChatRequest r;
  r.messages = {{"system", "You are a planner."}, {"user", std::move(text)}};
  return r;
}

}  // namespace

TEST_CASE("oracle server: an OpenAI client reads the reply as the backend wrote it", "[llm][serve-oracle]") {
  Running s(std::make_shared<Scripted>());
  CHECK(s.server->base_url() == "http://127.0.0.1:" + std::to_string(s.server->port()) + "/v1");
  for (TokenField field : {TokenField::MaxTokens, TokenField::MaxCompletionTokens}) {
    OpenAiBackend client(s.endpoint(), oracle_model(), field);
    ChatRequest req = ask("Put the apple in the fridge.");
    req.temperature = 0.5;
    req.top_p = 0.9;
    req.seed = 7;
    req.max_tokens = 64;
    req.stop = {"END"};
    ChatResult r = client.complete(req);
    REQUIRE(r.ok());
    CHECK(r.content == "answer to: Put the apple in the fridge.");
    CHECK(r.usage == TokenUsage{11, 7, 18});
    CHECK(r.model == "oracle");
    CHECK(r.finish_reason == "stop");
    CHECK(r.attempts == 1);
    ChatRequest got = s.backend->requests().back();
    CHECK(got.model == "oracle");
    CHECK(got.messages == req.messages);
    CHECK(got.temperature == 0.5);
    CHECK(got.top_p == 0.9);
    CHECK(got.seed == 7);
    CHECK(got.max_tokens == 64);
    CHECK(got.stop == std::vector<std::string>{"END"});
  }
  ModelList models = OpenAiBackend(s.endpoint(), oracle_model()).list_models();
  REQUIRE(models.ok());
  CHECK(models.models == std::vector<std::string>{"oracle"});
}

TEST_CASE("oracle server: a backend failure reaches the client with its own code, not retried", "[llm][serve-oracle]") {
  Running s(std::make_shared<Scripted>());
  OpenAiBackend client(s.endpoint(), oracle_model());
  ChatResult failed = client.complete(ask("fail"));
  CHECK(failed.status == ChatStatus::ConfigError);
  CHECK(failed.code == "E712");
  CHECK(failed.http_status == 500);
  CHECK(failed.attempts == 1);  // x-should-retry: false
  CHECK_THAT(failed.error, Contains("answered HTTP 500: scripted: cannot read this"));
  ChatResult cut = client.complete(ask("cut"));
  CHECK(cut.status == ChatStatus::Truncated);
  CHECK(cut.code == "E709");
  CHECK(cut.content == "partial");
  OllamaBackend ollama(s.endpoint(true), oracle_model());
  ChatResult native = ollama.complete(ask("fail"));
  CHECK(native.code == "E712");
  CHECK(native.attempts == 1);
}

TEST_CASE("oracle server: Ollama's native chat and model list", "[llm][serve-oracle]") {
  Running s(std::make_shared<Scripted>());
  OllamaBackend client(s.endpoint(true), oracle_model());
  ChatRequest req = ask("Close the fridge.");
  req.seed = 3;
  req.max_tokens = 32;
  req.temperature = 0.25;
  ChatResult r = client.complete(req);
  REQUIRE(r.ok());
  CHECK(r.content == "answer to: Close the fridge.");
  CHECK(r.usage == TokenUsage{11, 7, 18});
  CHECK(r.finish_reason == "stop");
  ChatRequest got = s.backend->requests().back();
  CHECK(got.messages == req.messages);
  CHECK(got.seed == 3);
  CHECK(got.max_tokens == 32);
  CHECK(got.temperature == 0.25);
  ModelList models = client.list_models();
  REQUIRE(models.ok());
  CHECK(models.models == std::vector<std::string>{"oracle"});
}

TEST_CASE("oracle server: connections beyond the limit wait, idle ones make room", "[llm][serve-oracle]") {
  ServeOptions options;
  options.max_connections = 2;
  auto backend = std::make_shared<Scripted>(150ms);
  Running s(backend, options);
  std::vector<ChatResult> results(6);
  auto started = std::chrono::steady_clock::now();
  {
    std::vector<std::thread> clients;
    for (std::size_t i = 0; i < results.size(); ++i)
      clients.emplace_back([&, i] {
        OpenAiBackend client(s.endpoint(), oracle_model());  // each thread keeps its connection alive
        results[i] = client.complete(ask("request " + std::to_string(i)));
      });
    for (auto& t : clients) t.join();
  }
  auto took = std::chrono::steady_clock::now() - started;
  for (std::size_t i = 0; i < results.size(); ++i) {
    INFO(results[i].error);
    CHECK(results[i].content == "answer to: request " + std::to_string(i));
  }
  CHECK(backend->peak() == 2);
  CHECK(took < 10s);  // far below the 30 s an idle keep-alive connection would otherwise hold its slot
}

TEST_CASE("oracle server: keep-alive, pipelining, a stalled client timed out", "[llm][serve-oracle]") {
  ServeOptions options;
  options.read_timeout = 400ms;
  Running s(std::make_shared<Scripted>(), options);
  int port = s.server->port();

  t2r_test::RawConnection pipelined(port);
  std::string chat = R"({"model":"oracle","messages":[{"role":"user","content":"one"}]})";
  REQUIRE(pipelined.send(t2r_test::post("/v1/chat/completions", chat) + "GET /health HTTP/1.1\r\nHost: x\r\n\r\n"));
  auto first = pipelined.read_response();
  CHECK(first.status == 200);
  CHECK(first.json()["choices"][0]["message"]["content"] == "answer to: one");
  CHECK(first.header("connection") == "keep-alive");
  auto second = pipelined.read_response();
  CHECK(second.status == 200);
  CHECK(second.body == R"({"status":"ok"})");

  t2r_test::RawConnection stalled(port);
  REQUIRE(stalled.send("POST /v1/chat/completions HTTP/1.1\r\nContent-Length: 100\r\n\r\n{\"model\""));
  t2r_test::RawConnection other(port);  // served while the stalled one waits
  REQUIRE(other.send("GET /health HTTP/1.1\r\nHost: x\r\n\r\n"));
  CHECK(other.read_response().status == 200);
  auto timed_out = stalled.read_response();
  CHECK(timed_out.status == 408);
  CHECK(timed_out.json()["error"]["code"] == "request_timeout");
  CHECK(timed_out.header("connection") == "close");
  CHECK(stalled.closed_by_peer());
  CHECK(pipelined.closed_by_peer());  // idle for longer than the read timeout
}

TEST_CASE("oracle server: stop() ends serve() with an idle connection open; max_requests stops it",
          "[llm][serve-oracle]") {
  {
    auto backend = std::make_shared<Scripted>();
    auto server = OracleServer::listen(backend, {});
    REQUIRE(server.ok());
    std::thread t([&] { (*server)->serve(); });
    t2r_test::RawConnection idle((*server)->port());
    REQUIRE(idle.send("GET /health HTTP/1.1\r\nHost: x\r\n\r\n"));
    CHECK(idle.read_response().status == 200);
    auto asked = std::chrono::steady_clock::now();
    (*server)->stop();
    t.join();
    CHECK(std::chrono::steady_clock::now() - asked < 5s);
    CHECK(idle.closed_by_peer());
  }
  ServeOptions options;
  options.max_requests = 2;
  auto server = OracleServer::listen(std::make_shared<Scripted>(), options);
  REQUIRE(server.ok());
  std::thread t([&] { (*server)->serve(); });
  t2r_test::RawConnection c((*server)->port());
  std::string chat = R"({"messages":[{"role":"user","content":"x"}]})";
  REQUIRE(c.send(t2r_test::post("/v1/chat/completions", "{}") + t2r_test::post("/v1/chat/completions", chat)));
  CHECK(c.read_response().status == 400);  // not a chat request the backend answered: not counted
  CHECK(c.read_response().status == 200);
  t2r_test::RawConnection last((*server)->port());
  REQUIRE(last.send(t2r_test::post("/api/chat", chat)));
  auto reply = last.read_response();
  CHECK(reply.status == 200);
  CHECK(reply.header("connection") == "close");
  CHECK(reply.json()["done"] == true);
  t.join();  // serve() returns by itself
  CHECK((*server)->chat_requests() == 2);
}

TEST_CASE("oracle server: loopback addresses only (E714)", "[llm][serve-oracle]") {
  CHECK(loopback_address("localhost").value() == "127.0.0.1");
  CHECK(loopback_address("127.0.0.1").value() == "127.0.0.1");
  CHECK(loopback_address("127.8.9.10").value() == "127.8.9.10");
  CHECK(loopback_address("[::1]").value() == "::1");
  CHECK(loopback_address("::1").value() == "::1");
  for (const char* host :
       {"0.0.0.0", "10.0.0.1", "192.168.1.2", "::", "::ffff:127.0.0.1", "example.com", "", "127.1"}) {
    INFO(host);
    auto a = loopback_address(host);
    REQUIRE_FALSE(a.ok());
    CHECK(a.diagnostics().items()[0].code == "E714");
    CHECK_THAT(a.diagnostics().items()[0].message, Contains("is not a loopback address"));
  }
  ServeOptions options;
  options.host = "0.0.0.0";
  auto refused = OracleServer::listen(std::make_shared<Scripted>(), options);
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.diagnostics().items()[0].code == "E714");
  auto first = OracleServer::listen(std::make_shared<Scripted>(), {});
  REQUIRE(first.ok());
  options.host = "127.0.0.1";
  options.port = (*first)->port();
  auto taken = OracleServer::listen(std::make_shared<Scripted>(), options);
  REQUIRE_FALSE(taken.ok());
  CHECK(taken.diagnostics().items()[0].message ==
        "cannot listen on 127.0.0.1:" + std::to_string(options.port) + ": Address already in use");
}
