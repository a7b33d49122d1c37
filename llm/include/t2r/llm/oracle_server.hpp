// OracleServer: a backend (the offline oracle) served over loopback HTTP as an OpenAI-compatible endpoint.
//
// Overview: `t2r llm serve-oracle` runs one, so that any OpenAI or Ollama client — our own `--llm openai` or
// `--llm ollama`, or another program — can talk to the oracle like to a model server, and a run against it gives
// the results of `--llm oracle` in-process (the oracle answers from the messages' text alone). It answers
//
//   POST /v1/chat/completions   OpenAI Chat Completions (no streaming)   GET /v1/models   {"data":[{"id":"oracle"}]}
//   POST /api/chat              Ollama's native chat (stream false)      GET /api/tags    {"models":[...]}
//   GET  /health                {"status":"ok"}
//
// A request becomes a ChatRequest for the backend; its ChatResult becomes the reply (content, finish_reason, token
// counts). A backend failure is HTTP 500 with the OpenAI error body, the backend's E7xx code in `error.code` and
// `x-should-retry: false` when asking again cannot help; our client keeps that code (docs/llm.md). Bad requests get
// 4xx with the same body: malformed JSON or messages 400, unknown path 404, wrong method 405, no Content-Length 411,
// a body over `max_body_bytes` 413. It listens on a loopback address only (127.0.0.0/8, ::1, localhost).
//
//   auto server = t2r::llm::OracleServer::listen(std::make_shared<t2r::llm::OracleBackend>(), {.port = 0});
//   if (!server) { report(server.diagnostics()); return 2; }   // E714: not loopback, port in use
//   std::cout << "PORT " << (*server)->port() << std::endl;
//   (*server)->serve();                                        // until stop() or max_requests; then returns
//
// The backend is called from several connection threads at once and must be thread-safe (LlmBackend's contract).
// stop() may be called from any thread or a signal handler; serve() answers the requests it is reading or running,
// closes idle connections and returns. The server owns the backend jointly with the caller.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/llm/backend.hpp"

namespace t2r::llm {

struct ServeOptions {
  std::string host = "127.0.0.1";  // a loopback address: 127.0.0.0/8, ::1 ([::1]) or localhost (127.0.0.1)
  int port = 0;                    // 0: a free port, see OracleServer::port()
  std::string model = "oracle";    // the one model served; a request naming another is 404 model_not_found
  std::int64_t max_requests = 0;   // stop after this many chat requests reached the backend; 0: no limit
  int max_connections = 16;        // connections served at once; more wait until one closes
  std::size_t max_body_bytes = 8u << 20;
  std::chrono::milliseconds read_timeout{30000};  // for each whole request to arrive; also the idle keep-alive time
};

// The numeric address to bind for a loopback host ("localhost" is 127.0.0.1, "[::1]" is ::1), or E714 saying that
// the server listens on loopback addresses only.
domain::Expected<std::string> loopback_address(const std::string& host);

class OracleServer {
 public:
  // Binds host:port. E714 when the host is not a loopback address or the address cannot be bound (in use).
  static domain::Expected<std::unique_ptr<OracleServer>> listen(std::shared_ptr<LlmBackend> backend,
                                                                ServeOptions options = {});
  ~OracleServer();
  OracleServer(const OracleServer&) = delete;
  OracleServer& operator=(const OracleServer&) = delete;

  int port() const;
  std::string base_url() const;  // "http://127.0.0.1:PORT/v1": what --base-url of `--llm openai` wants

  // Serves until stop() or max_requests; returns once every open connection is answered and closed.
  void serve();
  void stop() noexcept;                // async-signal-safe
  std::int64_t chat_requests() const;  // chat requests the backend has answered so far

 private:
  struct Impl;
  explicit OracleServer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> m_impl;
};

}  // namespace t2r::llm
