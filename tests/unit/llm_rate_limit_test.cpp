#include <catch2/catch.hpp>

#include <atomic>
#include <thread>

#include "t2r/llm/openai_backend.hpp"
#include "t2r/llm/rate_limit.hpp"
#include "t2r_test/llm_server.hpp"

using namespace t2r::llm;
using namespace std::chrono_literals;

TEST_CASE("rate limit: starts are spaced 60/rpm seconds apart") {
  RateLimiter limiter(RateLimits{600.0, 0});  // one start every 100 ms
  auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 4; ++i) limiter.acquire();
  auto took = std::chrono::steady_clock::now() - start;
  CHECK(took >= 290ms);  // 3 gaps
  CHECK(took < 2s);
}

TEST_CASE("rate limit: unlimited does not wait") {
  RateLimiter limiter(RateLimits{});
  auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 1000; ++i) limiter.acquire();
  CHECK(std::chrono::steady_clock::now() - start < 200ms);
}

TEST_CASE("rate limit: the concurrency cap holds across threads, locally and at the server") {
  auto& server = t2r_test::LlmTestServer::shared();
  server.reset();
  auto limiter = std::make_shared<RateLimiter>(RateLimits{0.0, 2});
  EndpointOptions e;
  e.base_url = server.openai_base();
  e.limiter = limiter;
  ChatDefaults d;
  d.model = "test-model";
  OpenAiBackend backend(e, d);
  std::atomic<int> ok{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 6; ++t)
    threads.emplace_back([&, t] {
      ChatRequest r;
      r.messages = {{"user", "slow " + std::to_string(t) + " [[delay=0.2]]"}};
      if (backend.complete(r).ok()) ++ok;
    });
  for (auto& th : threads) th.join();
  CHECK(ok == 6);
  CHECK(limiter->peak_concurrency() == 2);
  CHECK(server.peak_concurrency() <= 2);
  CHECK(server.peak_concurrency() >= 1);
}

TEST_CASE("rate limit: a permit is released when it goes out of scope or is moved from") {
  RateLimiter limiter(RateLimits{0.0, 1});
  {
    auto p = limiter.acquire();
    RateLimiter::Permit q = std::move(p);
  }
  auto again = limiter.acquire();  // would block forever if the slot leaked
  again.release();
  CHECK(limiter.peak_concurrency() == 1);
}
