#include <catch2/catch.hpp>

#include <chrono>
#include <cstdlib>

#include "t2r/llm/cache.hpp"
#include "t2r/llm/http_client.hpp"
#include "t2r_test/llm_server.hpp"

using namespace t2r::llm;
using namespace std::chrono_literals;

namespace {
HttpResponse with_headers(long status, std::map<std::string, std::string> headers) {
  HttpResponse r;
  r.outcome = HttpOutcome::Response;
  r.status = status;
  r.headers = std::move(headers);
  return r;
}
}  // namespace

TEST_CASE("retryable: transport failures and 408, 409, 429, 5xx; not other 4xx") {
  for (long s : {408L, 409L, 429L, 500L, 502L, 503L, 504L}) CHECK(is_retryable(with_headers(s, {})));
  for (long s : {200L, 400L, 401L, 403L, 404L, 422L}) CHECK_FALSE(is_retryable(with_headers(s, {})));
  HttpResponse r;
  for (auto o : {HttpOutcome::ConnectFailed, HttpOutcome::TimedOut, HttpOutcome::Truncated}) {
    r.outcome = o;
    CHECK(is_retryable(r));
  }
  r.outcome = HttpOutcome::TooLarge;
  CHECK_FALSE(is_retryable(r));
}

TEST_CASE("Retry-After: retry-after-ms first, then seconds, then an HTTP date") {
  auto now = std::chrono::system_clock::from_time_t(1445412480);  // Wed, 21 Oct 2015 07:28:00 GMT
  CHECK(retry_after(with_headers(429, {{"retry-after-ms", "250"}, {"retry-after", "9"}}), now) == 250ms);
  CHECK(retry_after(with_headers(429, {{"retry-after", "3"}}), now) == 3000ms);
  CHECK(retry_after(with_headers(429, {{"retry-after", "1.5"}}), now) == 1500ms);
  CHECK(retry_after(with_headers(429, {{"retry-after", "Wed, 21 Oct 2015 07:28:30 GMT"}}), now) == 30000ms);
  CHECK(retry_after(with_headers(429, {{"retry-after", "Wed, 21 Oct 2015 07:00:00 GMT"}}), now) == 0ms);
  CHECK_FALSE(retry_after(with_headers(429, {{"retry-after", "soon"}}), now));
  CHECK_FALSE(retry_after(with_headers(429, {{"retry-after", "-4"}}), now));
  CHECK_FALSE(retry_after(with_headers(429, {}), now));
}

TEST_CASE("backoff doubles from 0.5 s up to 8 s and jitter shortens by at most a quarter") {
  RetryPolicy p;
  CHECK(backoff_delay(0, p, 0.0) == 500ms);
  CHECK(backoff_delay(1, p, 0.0) == 1000ms);
  CHECK(backoff_delay(3, p, 0.0) == 4000ms);
  CHECK(backoff_delay(4, p, 0.0) == 8000ms);
  CHECK(backoff_delay(10, p, 0.0) == 8000ms);
  CHECK(backoff_delay(0, p, 1.0) == 375ms);
  CHECK(backoff_delay(4, p, 0.5) == 7000ms);
}

TEST_CASE("sha256 matches the FIPS 180-4 test vectors") {
  CHECK(sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  CHECK(sha256_hex(std::string(1000000, 'a')) == "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST_CASE("a refused connection is ConnectFailed, retried, and never hangs") {
  HttpClient client;
  HttpRequest req;
  req.url = "http://127.0.0.1:" + std::to_string(t2r_test::closed_port()) + "/v1/chat/completions";
  req.body = "{}";
  req.connect_timeout = 2000ms;
  req.timeout = 3000ms;
  RetryPolicy policy;
  policy.initial_backoff_s = 0.01;
  auto start = std::chrono::steady_clock::now();
  RetriedResponse r = send_with_retries(client, req, policy, nullptr);
  CHECK(std::chrono::steady_clock::now() - start < 5s);
  CHECK(r.last.outcome == HttpOutcome::ConnectFailed);
  CHECK(r.attempts == 3);
  CHECK(r.stop_reason == "after 3 attempts");
  CHECK_FALSE(r.last.error.empty());
}

TEST_CASE("a non-http URL is refused by the client, not fetched") {
  HttpClient client;
  HttpRequest req;
  req.method = "GET";
  req.url = "file:///etc/passwd";
  HttpResponse r = client.send(req);
  CHECK(r.outcome == HttpOutcome::OtherError);
  CHECK(r.body.empty());
}

TEST_CASE("a body over the size limit stops the transfer") {
  auto& server = t2r_test::LlmTestServer::shared();
  HttpClient client(64);
  HttpRequest req;
  req.method = "GET";
  req.url = server.openai_base() + "/models";
  HttpResponse r = client.send(req);
  CHECK(r.outcome == HttpOutcome::TooLarge);
  CHECK(r.error == "the response body exceeds 64 bytes");
}

TEST_CASE("headers are collected with lower-case names") {
  auto& server = t2r_test::LlmTestServer::shared();
  HttpClient client;
  HttpRequest req;
  req.method = "GET";
  req.url = server.openai_base() + "/models";
  HttpResponse r = client.send(req);
  REQUIRE(r.outcome == HttpOutcome::Response);
  CHECK(r.status == 200);
  REQUIRE(r.header("content-type"));
  CHECK(*r.header("content-type") == "application/json");
  CHECK(r.header("Content-Type") == nullptr);
}
