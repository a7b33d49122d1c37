// HttpClient and the retry policy: one HTTP exchange, and the loop that repeats it the way the OpenAI SDK does.
//
// Overview: HttpClient::send performs one request with libcurl (connect and total timeouts, TLS verification on,
// no signals, one reused handle per thread) and reports what happened: a status with headers and body, or a
// transport failure. send_with_retries repeats it on connection errors, timeouts, 408, 409, 429 and 5xx:
//
//   t2r::llm::HttpRequest req{.url = base + "/chat/completions", .headers = {"Content-Type: application/json"},
//                             .body = json_text};
//   t2r::llm::RetryPolicy policy;  // 2 retries, min(0.5 * 2^n, 8) s with jitter, Retry-After honoured up to 120 s
//   t2r::llm::RetriedResponse r = t2r::llm::send_with_retries(client, req, policy, limiter.get());
//   if (r.last.outcome == HttpOutcome::Response && r.last.status == 200) parse(r.last.body);
//
// Nothing here knows about chat formats or keys; callers put credentials into headers and keep them out of messages.
#pragma once

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace t2r::llm {

class RateLimiter;

struct HttpRequest {
  std::string method = "POST";  // "POST" or "GET"
  std::string url;
  std::vector<std::string> headers;  // "Name: value"
  std::string body;
  std::chrono::milliseconds connect_timeout{5000};
  std::chrono::milliseconds timeout{600000};  // the whole exchange
};

enum class HttpOutcome {
  Response,       // a status line, headers and the complete body arrived
  ConnectFailed,  // refused, unreachable, DNS, TLS handshake
  TimedOut,       // connect or total timeout
  Truncated,      // the connection closed before the body was complete
  TooLarge,       // the body exceeded the size limit
  OtherError,     // any other transport error
};

struct HttpResponse {
  HttpOutcome outcome = HttpOutcome::OtherError;
  long status = 0;
  std::map<std::string, std::string> headers;  // names lower-cased; the last value wins
  std::string body;
  std::string error;  // transport error text, empty for a Response
  std::chrono::microseconds elapsed{0};

  const std::string* header(std::string_view lower_case_name) const;
};

class HttpClient {
 public:
  static constexpr std::size_t default_max_body = 64u << 20;

  explicit HttpClient(std::size_t max_body_bytes = default_max_body);
  HttpResponse send(const HttpRequest& request) const;

 private:
  std::size_t m_max_body;
};

struct RetryPolicy {
  int max_retries = 2;
  double initial_backoff_s = 0.5;
  double max_backoff_s = 8.0;
  double max_retry_after_s = 120.0;  // a server asking for a longer wait gets no retry
  bool jitter = true;                // up to 25 % shorter waits, so parallel clients spread out
};

// Transport failures and 408, 409, 429, 5xx are worth another attempt; other statuses are final. A response's
// `x-should-retry: true|false` header overrides that, as in the OpenAI SDKs.
bool is_retryable(const HttpResponse& response);
// The wait the server asked for: retry-after-ms, else Retry-After as seconds or an HTTP date (relative to `now`).
std::optional<std::chrono::milliseconds> retry_after(const HttpResponse& response,
                                                     std::chrono::system_clock::time_point now);
// min(initial * 2^retry_index, max) shortened by jitter01 * 25 % (jitter01 in [0, 1)).
std::chrono::milliseconds backoff_delay(int retry_index, const RetryPolicy& policy, double jitter01);

struct RetriedResponse {
  HttpResponse last;
  int attempts = 0;
  std::string stop_reason;  // why a retryable failure was not retried again ("" if it was not retryable or succeeded)
};

// `limiter` may be null. Each attempt holds a permit only while it is on the wire, not while it waits.
RetriedResponse send_with_retries(const HttpClient& client, const HttpRequest& request, const RetryPolicy& policy,
                                  RateLimiter* limiter);

// What an HTTP backend (openai, ollama) needs to reach its server.
struct EndpointOptions {
  std::string base_url;     // "https://api.openai.com/v1", "http://localhost:11434"; a trailing slash is dropped
  std::string api_key;      // "" sends no Authorization header; never logged, never cached, never in a message
  std::string api_key_env;  // the variable the key came from, named in a 401 message
  std::chrono::milliseconds connect_timeout{5000};
  std::chrono::milliseconds timeout{600000};
  RetryPolicy retry;
  std::shared_ptr<RateLimiter> limiter;  // may be null; shared by every backend of a run
};

}  // namespace t2r::llm
