#include "loopback_http.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <system_error>

#include <fmt/format.h>

#include "t2r/domain/names.hpp"

namespace t2r::llm::detail {

namespace {

using Clock = std::chrono::steady_clock;

std::string errno_text(int e) { return std::error_code(e, std::generic_category()).message(); }

int poll_ms(Clock::time_point deadline) {
  auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return static_cast<int>(std::clamp<long long>(left + 1, 1, 60000));
}

// How often idle connections and the accept loop look whether clients wait for a connection slot.
constexpr int crowded_check_ms = 50;

enum class ReadOutcome { Data, Closed, TimedOut, Stopped, Failed };

// What else than data ends a wait for it: inside a request nothing (only the deadline); before the first request of
// a connection a stop; on a kept-alive connection between requests also `crowded`: clients are waiting for a slot,
// and an idle connection is given up for them. Data that has arrived is always read first.
enum class Waiting { InRequest, FirstRequest, Idle };

ReadOutcome read_some(int fd, int wake, std::string& buf, Clock::time_point deadline, Waiting waiting,
                      const std::atomic<bool>& crowded) {
  const bool between = waiting != Waiting::InRequest;
  for (;;) {
    if (Clock::now() >= deadline) return ReadOutcome::TimedOut;
    pollfd fds[2] = {{fd, POLLIN, 0}, {wake, POLLIN, 0}};
    int n = ::poll(fds, between ? 2 : 1,
                   waiting == Waiting::Idle ? std::min(poll_ms(deadline), crowded_check_ms) : poll_ms(deadline));
    if (n < 0 && errno != EINTR) return ReadOutcome::Failed;
    if (n > 0 && (fds[0].revents & (POLLIN | POLLHUP | POLLERR))) {
      char tmp[16384];
      ssize_t r = ::recv(fd, tmp, sizeof tmp, 0);
      if (r > 0) {
        buf.append(tmp, static_cast<std::size_t>(r));
        return ReadOutcome::Data;
      }
      if (r == 0) return ReadOutcome::Closed;
      if (errno != EINTR && errno != EAGAIN) return ReadOutcome::Failed;
      continue;
    }
    if (between && n > 0 && (fds[1].revents & POLLIN)) return ReadOutcome::Stopped;
    if (waiting == Waiting::Idle && crowded.load()) return ReadOutcome::Stopped;
  }
}

bool write_all(int fd, std::string_view data, Clock::time_point deadline) {
  while (!data.empty()) {
    ssize_t n = ::send(fd, data.data(), data.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n > 0) {
      data.remove_prefix(static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) return false;
    if (Clock::now() >= deadline) return false;
    pollfd p{fd, POLLOUT, 0};
    if (::poll(&p, 1, poll_ms(deadline)) < 0 && errno != EINTR) return false;
  }
  return true;
}

// Closing a socket with unread input makes the kernel answer with a reset, which can destroy the response before
// the client has read it (a 413 for a body we refuse to read); so the write side closes first and what the client
// still sends is read and dropped for a moment.
void drain_before_close(int fd) {
  ::shutdown(fd, SHUT_WR);
  auto deadline = Clock::now() + std::chrono::seconds(1);
  while (Clock::now() < deadline) {
    pollfd p{fd, POLLIN, 0};
    int n = ::poll(&p, 1, poll_ms(deadline));
    if (n < 0 && errno != EINTR) return;
    if (n <= 0) continue;
    char tmp[16384];
    if (::recv(fd, tmp, sizeof tmp, 0) <= 0) return;
  }
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

bool is_token(std::string_view s) {
  static constexpr std::string_view extra = "!#$%&'*+-.^_`|~";
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || extra.find(c) != std::string_view::npos;
  });
}

bool has_token(const std::string& list, std::string_view token) {
  for (std::size_t b = 0; b <= list.size();) {
    std::size_t e = std::min(list.find(',', b), list.size());
    if (domain::to_lower(trim(std::string_view(list).substr(b, e - b))) == token) return true;
    b = e + 1;
  }
  return false;
}

struct ParsedHead {
  int error = 0;  // an HTTP status when the head cannot be served
  std::string why;
  ServerRequest request;
  bool keep_alive = true;
  std::size_t content_length = 0;
  bool expect_continue = false;
};

ParsedHead fail(int status, std::string why) {
  ParsedHead h;
  h.error = status;
  h.why = std::move(why);
  return h;
}

ParsedHead parse_head(std::string_view head, const HttpServerLimits& limits) {
  ParsedHead h;
  std::size_t eol = head.find("\r\n");
  std::string_view line = head.substr(0, eol);
  std::size_t s1 = line.find(' '), s2 = s1 == std::string_view::npos ? s1 : line.find(' ', s1 + 1);
  if (s2 == std::string_view::npos || line.find(' ', s2 + 1) != std::string_view::npos)
    return fail(400, "the request line is not 'METHOD /path HTTP/1.1'");
  std::string_view method = line.substr(0, s1), target = line.substr(s1 + 1, s2 - s1 - 1),
                   version = line.substr(s2 + 1);
  if (!is_token(method) || target.empty() || target.front() != '/')
    return fail(400, "the request line is not 'METHOD /path HTTP/1.1'");
  if (version.substr(0, 5) != "HTTP/" || version.size() != 8 || version[6] != '.')
    return fail(400, "the request line does not end in an HTTP version");
  if (version != "HTTP/1.1" && version != "HTTP/1.0")
    return fail(505, fmt::format("{} is not supported; send HTTP/1.1", version));
  h.request.method = std::string(method);
  h.request.target = std::string(target);
  h.request.path = std::string(target.substr(0, target.find('?')));
  for (std::size_t b = eol == std::string_view::npos ? head.size() : eol + 2; b < head.size();) {
    std::size_t e = std::min(head.find("\r\n", b), head.size());
    std::string_view field = head.substr(b, e - b);
    b = e + 2;
    std::size_t colon = field.find(':');
    if (colon == std::string_view::npos || !is_token(field.substr(0, colon)))
      return fail(400, fmt::format("malformed header line '{}'", field.substr(0, 80)));
    std::string name = domain::to_lower(field.substr(0, colon));
    std::string value(trim(field.substr(colon + 1)));
    auto [it, fresh] = h.request.headers.emplace(name, value);
    if (fresh) continue;
    if (name == "content-length" && it->second != value) return fail(400, "conflicting Content-Length headers");
    if (name != "content-length") it->second += ", " + value;
  }
  const auto& hs = h.request.headers;
  auto connection = hs.find("connection");
  h.keep_alive = version == "HTTP/1.1" ? !(connection != hs.end() && has_token(connection->second, "close"))
                                       : connection != hs.end() && has_token(connection->second, "keep-alive");
  auto expect = hs.find("expect");
  h.expect_continue = expect != hs.end() && domain::to_lower(expect->second) == "100-continue";
  auto length = hs.find("content-length");
  if (hs.count("transfer-encoding")) {
    if (length != hs.end()) return fail(400, "a request with both Transfer-Encoding and Content-Length");
    return fail(411, "chunked request bodies are not supported: send the body with a Content-Length header");
  }
  if (length == hs.end()) {
    if (method == "POST" || method == "PUT" || method == "PATCH")
      return fail(411, fmt::format("a {} request needs a Content-Length header", method));
    return h;
  }
  const std::string& v = length->second;
  if (v.empty() || v.size() > 18 || !std::all_of(v.begin(), v.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return fail(400, fmt::format("invalid Content-Length '{}'", v.substr(0, 40)));
  h.content_length = std::stoull(v);
  if (h.content_length > limits.max_body_bytes)
    return fail(413, fmt::format("the request body has {} bytes; at most {} are accepted", h.content_length,
                                 limits.max_body_bytes));
  return h;
}

std::string response_text(const ServerResponse& r, bool keep_alive) {
  std::string out = fmt::format("HTTP/1.1 {} {}\r\nContent-Type: application/json\r\nContent-Length: {}\r\n", r.status,
                                reason_phrase(r.status), r.body.size());
  for (const auto& [name, value] : r.headers) out += name + ": " + value + "\r\n";
  out += keep_alive ? "Connection: keep-alive\r\n\r\n" : "Connection: close\r\n\r\n";
  return out + r.body;
}

}  // namespace

std::string_view reason_phrase(int status) {
  switch (status) {
    case 200: return "OK";
    case 400: return "Bad Request";
    case 404: return "Not Found";
    case 405: return "Method Not Allowed";
    case 408: return "Request Timeout";
    case 411: return "Length Required";
    case 413: return "Content Too Large";
    case 431: return "Request Header Fields Too Large";
    case 500: return "Internal Server Error";
    case 505: return "HTTP Version Not Supported";
    default: return status < 500 ? "Client Error" : "Server Error";
  }
}

LoopbackHttpServer::LoopbackHttpServer(HttpHandlers handlers, HttpServerLimits limits)
    : m_handlers(std::move(handlers)), m_limits(limits) {}

LoopbackHttpServer::~LoopbackHttpServer() {
  for (int fd : {m_listen, m_wake[0], m_wake[1]})
    if (fd >= 0) ::close(fd);
}

std::string LoopbackHttpServer::listen(const std::string& host, int port) {
  sockaddr_in v4{};
  sockaddr_in6 v6{};
  bool ipv6 = false;
  if (::inet_pton(AF_INET, host.c_str(), &v4.sin_addr) == 1) {
    v4.sin_family = AF_INET;
    v4.sin_port = htons(static_cast<std::uint16_t>(port));
  } else if (::inet_pton(AF_INET6, host.c_str(), &v6.sin6_addr) == 1) {
    ipv6 = true;
    v6.sin6_family = AF_INET6;
    v6.sin6_port = htons(static_cast<std::uint16_t>(port));
  } else {
    return fmt::format("'{}' is not a numeric IP address", host);
  }
  int fd = ::socket(ipv6 ? AF_INET6 : AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return "cannot create a socket: " + errno_text(errno);
  int one = 1;
  // A restarted server may take its port back while connections of the previous one are in TIME_WAIT.
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (ipv6) ::setsockopt(fd, IPPROTO_IPV6, IPV6_V6ONLY, &one, sizeof one);
  int rc = ipv6 ? ::bind(fd, reinterpret_cast<sockaddr*>(&v6), sizeof v6)
                : ::bind(fd, reinterpret_cast<sockaddr*>(&v4), sizeof v4);
  if (rc != 0 || ::listen(fd, 128) != 0) {
    std::string why = errno_text(errno);
    ::close(fd);
    return fmt::format("cannot listen on {}:{}: {}", ipv6 ? "[" + host + "]" : host, port, why);
  }
  sockaddr_storage bound{};
  socklen_t len = sizeof bound;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&bound), &len);
  m_port = ntohs(ipv6 ? reinterpret_cast<sockaddr_in6*>(&bound)->sin6_port
                      : reinterpret_cast<sockaddr_in*>(&bound)->sin_port);
  if (::pipe2(m_wake, O_CLOEXEC | O_NONBLOCK) != 0) {
    ::close(fd);
    return "cannot create a pipe: " + errno_text(errno);
  }
  m_listen = fd;
  return "";
}

void LoopbackHttpServer::stop() noexcept {
  m_stopping.store(true);
  if (m_wake[1] >= 0) {
    char c = 1;
    [[maybe_unused]] ssize_t n = ::write(m_wake[1], &c, 1);  // a full pipe already wakes everyone
  }
}

void LoopbackHttpServer::reap(std::unique_lock<std::mutex>& lock) {
  std::vector<std::thread> done;
  for (auto id : m_finished) {
    auto it = m_threads.find(id);
    done.push_back(std::move(it->second));
    m_threads.erase(it);
  }
  m_finished.clear();
  lock.unlock();
  for (auto& t : done) t.join();
  lock.lock();
}

void LoopbackHttpServer::serve() {
  if (m_listen < 0) return;
  while (!m_stopping.load()) {
    {
      // Connections beyond the limit wait in the listen backlog until a thread is free; while one waits, idle
      // keep-alive connections are closed to make room (their clients reconnect when they need to).
      std::unique_lock lock(m_mutex);
      reap(lock);
      while (m_active >= m_limits.max_connections && !m_stopping.load()) {
        lock.unlock();
        pollfd pending{m_listen, POLLIN, 0};
        m_crowded.store(::poll(&pending, 1, 0) > 0);
        lock.lock();
        m_changed.wait_for(lock, std::chrono::milliseconds(crowded_check_ms));
        reap(lock);
      }
      m_crowded.store(false);
    }
    pollfd fds[2] = {{m_listen, POLLIN, 0}, {m_wake[0], POLLIN, 0}};
    if (::poll(fds, 2, -1) <= 0 || (fds[1].revents & POLLIN)) continue;
    int fd = ::accept4(m_listen, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd < 0) {
      if (errno == EMFILE || errno == ENFILE || errno == ENOMEM || errno == ENOBUFS)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));  // out of descriptors: let others finish first
      continue;
    }
    int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    std::unique_lock lock(m_mutex);
    std::uint64_t id = m_next_id++;
    try {
      m_threads.emplace(id, std::thread([this, fd, id] {
                          serve_connection(fd);
                          ::close(fd);
                          std::lock_guard done(m_mutex);
                          --m_active;
                          m_finished.push_back(id);
                          m_changed.notify_all();
                        }));
      ++m_active;
    } catch (const std::system_error&) {
      ::close(fd);  // no thread to be had: this client is refused, the next one may be luckier
    }
  }
  ::close(m_listen);
  m_listen = -1;
  std::unique_lock lock(m_mutex);
  m_changed.wait(lock, [&] { return m_active == 0; });
  reap(lock);
}

void LoopbackHttpServer::serve_connection(int fd) {
  auto answer_and_close = [&](const ServerResponse& r) {
    if (write_all(fd, response_text(r, false), Clock::now() + m_limits.read_timeout)) drain_before_close(fd);
  };
  try {
    std::string buf;
    for (bool served = false;; served = true) {
      // The whole request, head and body, must arrive within the read timeout.
      const auto deadline = Clock::now() + m_limits.read_timeout;
      const auto seconds = static_cast<double>(m_limits.read_timeout.count()) / 1000.0;
      std::size_t end = 0;
      while ((end = buf.find("\r\n\r\n")) == std::string::npos) {
        if (buf.size() > m_limits.max_header_bytes)
          return answer_and_close(m_handlers.error(431, "the request head is too large"));
        Waiting waiting = !buf.empty() ? Waiting::InRequest : served ? Waiting::Idle : Waiting::FirstRequest;
        ReadOutcome r = read_some(fd, m_wake[0], buf, deadline, waiting, m_crowded);
        if (r == ReadOutcome::Data) continue;
        if (r == ReadOutcome::TimedOut && !buf.empty())
          answer_and_close(m_handlers.error(408, fmt::format("the request did not arrive within {} s", seconds)));
        return;
      }
      if (end > m_limits.max_header_bytes)
        return answer_and_close(m_handlers.error(431, "the request head is too large"));
      ParsedHead h = parse_head(std::string_view(buf).substr(0, end), m_limits);
      if (h.error) return answer_and_close(m_handlers.error(h.error, h.why));
      const std::size_t need = end + 4 + h.content_length;
      if (h.expect_continue && buf.size() < need && !write_all(fd, "HTTP/1.1 100 Continue\r\n\r\n", deadline)) return;
      while (buf.size() < need) {
        ReadOutcome r = read_some(fd, m_wake[0], buf, deadline, Waiting::InRequest, m_crowded);
        if (r == ReadOutcome::Data) continue;
        if (r == ReadOutcome::TimedOut)
          answer_and_close(m_handlers.error(408, fmt::format("the request body did not arrive within {} s", seconds)));
        return;
      }
      h.request.body = buf.substr(end + 4, h.content_length);
      buf.erase(0, need);
      ServerResponse response = m_handlers.request(h.request);
      if (h.request.method == "HEAD") response.body.clear();  // an answer to HEAD has no body
      const bool keep = h.keep_alive && !m_stopping.load() && h.request.method != "HEAD";
      if (!keep) return answer_and_close(response);
      if (!write_all(fd, response_text(response, true), Clock::now() + m_limits.read_timeout)) return;
    }
  } catch (const std::exception& e) {
    // Out of memory and the like: this connection ends, the server goes on.
    try {
      answer_and_close(m_handlers.error(500, std::string("internal error: ") + e.what()));
    } catch (const std::exception&) {
    }
  }
}

}  // namespace t2r::llm::detail
