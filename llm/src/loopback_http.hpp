// A minimal HTTP/1.1 server on a loopback socket, behind OracleServer (oracle_server.hpp); not a public header.
//
// It reads requests with a Content-Length body (no chunked bodies: 411), keeps connections alive as HTTP/1.1 says,
// serves each connection on its own thread (at most `max_connections` at once; further connections wait in the
// listen backlog, and idle keep-alive connections close to make room for them) and gives every request `read_timeout`
// to arrive completely, so a stalled client costs one thread for that long and no more. What a request means is the
// handlers' business; framing errors (400, 408, 411, 413, 431, 505) are answered through `HttpHandlers::error` and
// close the connection.
//
//   LoopbackHttpServer server({on_request, on_error}, limits);
//   if (std::string why = server.listen("127.0.0.1", 0); !why.empty()) fail(why);
//   std::thread t([&] { server.serve(); });   // until stop()
//   server.stop();                             // async-signal-safe
//   t.join();
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

namespace t2r::llm::detail {

struct ServerRequest {
  std::string method;
  std::string target;                          // as sent: "/v1/models?x=1"
  std::string path;                            // without the query: "/v1/models"
  std::map<std::string, std::string> headers;  // names lower-cased
  std::string body;
};

struct ServerResponse {
  int status = 200;
  std::string body;                                          // JSON text
  std::vector<std::pair<std::string, std::string>> headers;  // besides Content-Type, Content-Length, Connection
};

struct HttpServerLimits {
  int max_connections = 16;
  std::size_t max_header_bytes = 64u << 10;
  std::size_t max_body_bytes = 8u << 20;
  std::chrono::milliseconds read_timeout{30000};
};

struct HttpHandlers {
  std::function<ServerResponse(const ServerRequest&)> request;
  // The answer to a request that could not be read: its status and why.
  std::function<ServerResponse(int status, const std::string& message)> error;
};

// "OK", "Not Found", ...
std::string_view reason_phrase(int status);

class LoopbackHttpServer {
 public:
  LoopbackHttpServer(HttpHandlers handlers, HttpServerLimits limits);
  ~LoopbackHttpServer();
  LoopbackHttpServer(const LoopbackHttpServer&) = delete;
  LoopbackHttpServer& operator=(const LoopbackHttpServer&) = delete;

  // Binds and listens on a numeric address ("127.0.0.1", "::1"); port 0 picks a free one. "" on success, else why not.
  std::string listen(const std::string& numeric_host, int port);
  int port() const { return m_port; }

  // Accepts connections until stop(); returns when every connection has been answered and closed.
  void serve();
  // Idle connections close, requests being read or answered finish first. Safe from a signal handler.
  void stop() noexcept;
  bool stopping() const noexcept { return m_stopping.load(); }

 private:
  void serve_connection(int fd);
  void reap(std::unique_lock<std::mutex>& lock);

  HttpHandlers m_handlers;
  HttpServerLimits m_limits;
  int m_listen = -1;
  int m_wake[2] = {-1, -1};  // a byte in the pipe wakes every poll(): the server is stopping
  int m_port = 0;
  std::atomic<bool> m_stopping{false};
  std::atomic<bool> m_crowded{false};  // every slot is taken and a new connection waits: idle ones should close

  std::mutex m_mutex;
  std::condition_variable m_changed;
  int m_active = 0;
  std::uint64_t m_next_id = 0;
  std::map<std::uint64_t, std::thread> m_threads;
  std::vector<std::uint64_t> m_finished;  // threads that have returned, to be joined
};

}  // namespace t2r::llm::detail
