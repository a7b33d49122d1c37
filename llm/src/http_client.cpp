#include "t2r/llm/http_client.hpp"

#include <curl/curl.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <mutex>
#include <random>
#include <thread>

#include <fmt/format.h>

#include "t2r/domain/names.hpp"
#include "t2r/llm/rate_limit.hpp"

namespace t2r::llm {

namespace {

// libcurl wants curl_global_init exactly once, before any thread uses it.
void global_init() {
  static std::once_flag once;
  std::call_once(once, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
}

// One handle per thread: curl_easy_reset keeps its connection cache, so consecutive requests to the same server
// reuse the connection (and the TLS session) without any sharing between threads.
struct ThreadHandle {
  CURL* handle = nullptr;
  ThreadHandle() : handle(curl_easy_init()) {}
  ~ThreadHandle() {
    if (handle) curl_easy_cleanup(handle);
  }
  ThreadHandle(const ThreadHandle&) = delete;
  ThreadHandle& operator=(const ThreadHandle&) = delete;
};

CURL* thread_handle() {
  global_init();
  thread_local ThreadHandle t;
  if (t.handle) curl_easy_reset(t.handle);
  return t.handle;
}

struct SlistGuard {
  curl_slist* list = nullptr;
  ~SlistGuard() { curl_slist_free_all(list); }
};

struct Sink {
  HttpResponse* response;
  std::size_t max_body;
  bool too_large = false;
};

std::size_t on_body(char* data, std::size_t size, std::size_t count, void* user) {
  auto* sink = static_cast<Sink*>(user);
  std::size_t n = size * count;
  if (sink->response->body.size() + n > sink->max_body) {
    sink->too_large = true;
    return 0;  // makes libcurl stop with CURLE_WRITE_ERROR
  }
  sink->response->body.append(data, n);
  return n;
}

std::string trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

std::size_t on_header(char* data, std::size_t size, std::size_t count, void* user) {
  auto* response = static_cast<HttpResponse*>(user);
  std::size_t n = size * count;
  std::string_view line(data, n);
  // Interim responses (100 Continue) start a new header block; only the final one counts.
  if (line.substr(0, 5) == "HTTP/") {
    response->headers.clear();
    return n;
  }
  auto colon = line.find(':');
  if (colon == std::string_view::npos) return n;
  std::string name = domain::to_lower(trim(line.substr(0, colon)));
  response->headers[name] = trim(line.substr(colon + 1));
  return n;
}

HttpOutcome classify(CURLcode code) {
  switch (code) {
    case CURLE_OK: return HttpOutcome::Response;
    case CURLE_COULDNT_CONNECT:
    case CURLE_COULDNT_RESOLVE_HOST:
    case CURLE_COULDNT_RESOLVE_PROXY:
    case CURLE_SSL_CONNECT_ERROR:
    case CURLE_PEER_FAILED_VERIFICATION:
    case CURLE_SEND_ERROR:
    case CURLE_RECV_ERROR:
    case CURLE_GOT_NOTHING:
    case CURLE_HTTP2:
    case CURLE_HTTP2_STREAM: return HttpOutcome::ConnectFailed;
    case CURLE_OPERATION_TIMEDOUT: return HttpOutcome::TimedOut;
    case CURLE_PARTIAL_FILE: return HttpOutcome::Truncated;
    default: return HttpOutcome::OtherError;
  }
}

double jitter01() {
  thread_local std::mt19937_64 rng{std::random_device{}()};
  return std::uniform_real_distribution<double>(0.0, 1.0)(rng);
}

std::optional<double> parse_number(std::string_view s) {
  double v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v) || v < 0) return std::nullopt;
  return v;
}

}  // namespace

const std::string* HttpResponse::header(std::string_view lower_case_name) const {
  auto it = headers.find(std::string(lower_case_name));
  return it == headers.end() ? nullptr : &it->second;
}

HttpClient::HttpClient(std::size_t max_body_bytes) : m_max_body(max_body_bytes) { global_init(); }

HttpResponse HttpClient::send(const HttpRequest& request) const {
  HttpResponse response;
  auto started = std::chrono::steady_clock::now();
  CURL* h = thread_handle();
  if (!h) {
    response.error = "cannot initialise libcurl";
    return response;
  }
  char error_buffer[CURL_ERROR_SIZE] = {0};
  Sink sink{&response, m_max_body};
  SlistGuard headers;
  for (const auto& line : request.headers) headers.list = curl_slist_append(headers.list, line.c_str());
  // Without this libcurl waits for "100 Continue" before sending large bodies, a round trip for nothing.
  headers.list = curl_slist_append(headers.list, "Expect:");

  curl_easy_setopt(h, CURLOPT_URL, request.url.c_str());
  curl_easy_setopt(h, CURLOPT_PROTOCOLS_STR, "http,https");
  curl_easy_setopt(h, CURLOPT_NOSIGNAL, 1L);
  curl_easy_setopt(h, CURLOPT_CONNECTTIMEOUT_MS, static_cast<long>(request.connect_timeout.count()));
  curl_easy_setopt(h, CURLOPT_TIMEOUT_MS, static_cast<long>(request.timeout.count()));
  curl_easy_setopt(h, CURLOPT_SSL_VERIFYPEER, 1L);
  curl_easy_setopt(h, CURLOPT_SSL_VERIFYHOST, 2L);
  curl_easy_setopt(h, CURLOPT_FOLLOWLOCATION, 0L);
  curl_easy_setopt(h, CURLOPT_ACCEPT_ENCODING, "");
  curl_easy_setopt(h, CURLOPT_USERAGENT, "t2r/0.1");
  curl_easy_setopt(h, CURLOPT_ERRORBUFFER, error_buffer);
  curl_easy_setopt(h, CURLOPT_HTTPHEADER, headers.list);
  curl_easy_setopt(h, CURLOPT_WRITEFUNCTION, on_body);
  curl_easy_setopt(h, CURLOPT_WRITEDATA, &sink);
  curl_easy_setopt(h, CURLOPT_HEADERFUNCTION, on_header);
  curl_easy_setopt(h, CURLOPT_HEADERDATA, &response);
  if (request.method == "GET") {
    curl_easy_setopt(h, CURLOPT_HTTPGET, 1L);
  } else {
    curl_easy_setopt(h, CURLOPT_POST, 1L);
    curl_easy_setopt(h, CURLOPT_POSTFIELDS, request.body.data());
    curl_easy_setopt(h, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(request.body.size()));
    if (request.method != "POST") curl_easy_setopt(h, CURLOPT_CUSTOMREQUEST, request.method.c_str());
  }

  CURLcode code = curl_easy_perform(h);
  // The handle outlives this call; it must not keep pointers into this frame.
  curl_easy_setopt(h, CURLOPT_ERRORBUFFER, nullptr);
  curl_easy_setopt(h, CURLOPT_HTTPHEADER, nullptr);
  response.elapsed = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - started);
  if (code == CURLE_OK) {
    curl_easy_getinfo(h, CURLINFO_RESPONSE_CODE, &response.status);
    response.outcome = HttpOutcome::Response;
    return response;
  }
  long status = 0;
  curl_easy_getinfo(h, CURLINFO_RESPONSE_CODE, &status);
  response.status = status;
  if (sink.too_large) {
    response.outcome = HttpOutcome::TooLarge;
    response.error = fmt::format("the response body exceeds {} bytes", m_max_body);
  } else {
    response.outcome = classify(code);
    response.error = error_buffer[0] ? std::string(error_buffer) : std::string(curl_easy_strerror(code));
  }
  return response;
}

bool is_retryable(const HttpResponse& r) {
  switch (r.outcome) {
    case HttpOutcome::ConnectFailed:
    case HttpOutcome::TimedOut:
    case HttpOutcome::Truncated: return true;
    case HttpOutcome::TooLarge:
    case HttpOutcome::OtherError: return false;
    case HttpOutcome::Response: break;
  }
  // The server's own word wins, as in the OpenAI SDKs: a t2r server says false for a failure that would repeat.
  if (const std::string* should = r.header("x-should-retry")) {
    if (*should == "true") return true;
    if (*should == "false") return false;
  }
  return r.status == 408 || r.status == 409 || r.status == 429 || r.status >= 500;
}

std::optional<std::chrono::milliseconds> retry_after(const HttpResponse& r, std::chrono::system_clock::time_point now) {
  if (const std::string* ms = r.header("retry-after-ms")) {
    if (auto v = parse_number(*ms)) return std::chrono::milliseconds(static_cast<long long>(std::ceil(*v)));
  }
  const std::string* value = r.header("retry-after");
  if (!value || value->empty()) return std::nullopt;
  if (auto v = parse_number(*value)) return std::chrono::milliseconds(static_cast<long long>(std::ceil(*v * 1000.0)));
  time_t when = curl_getdate(value->c_str(), nullptr);
  if (when == -1) return std::nullopt;
  auto delta = std::chrono::system_clock::from_time_t(when) - now;
  if (delta.count() < 0) return std::chrono::milliseconds(0);
  return std::chrono::duration_cast<std::chrono::milliseconds>(delta);
}

std::chrono::milliseconds backoff_delay(int retry_index, const RetryPolicy& policy, double jitter) {
  double s = std::min(policy.initial_backoff_s * std::pow(2.0, retry_index), policy.max_backoff_s);
  s *= 1.0 - 0.25 * std::clamp(jitter, 0.0, 1.0);
  return std::chrono::milliseconds(static_cast<long long>(std::llround(s * 1000.0)));
}

RetriedResponse send_with_retries(const HttpClient& client, const HttpRequest& request, const RetryPolicy& policy,
                                  RateLimiter* limiter) {
  RetriedResponse out;
  for (int retry = 0;; ++retry) {
    {
      RateLimiter::Permit permit = limiter ? limiter->acquire() : RateLimiter::Permit();
      out.last = client.send(request);
    }
    ++out.attempts;
    if (!is_retryable(out.last)) return out;
    if (retry >= policy.max_retries) {
      out.stop_reason = out.attempts == 1 ? "after 1 attempt" : fmt::format("after {} attempts", out.attempts);
      return out;
    }
    std::chrono::milliseconds wait = backoff_delay(retry, policy, policy.jitter ? jitter01() : 0.0);
    if (auto asked = retry_after(out.last, std::chrono::system_clock::now())) {
      if (asked->count() > policy.max_retry_after_s * 1000.0) {
        out.stop_reason = fmt::format(
            "the server asked to wait {:.0f} s before retrying, longer than the {:.0f} s we wait; try again later",
            asked->count() / 1000.0, policy.max_retry_after_s);
        return out;
      }
      wait = *asked;
    }
    std::this_thread::sleep_for(wait);
  }
}

}  // namespace t2r::llm
