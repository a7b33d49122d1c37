// LlmTestServer: starts tests/llm_server.py on a free loopback port for the duration of a test run.
//
//   auto& server = t2r_test::LlmTestServer::shared();  // started once per test executable
//   server.reset();                                    // forget earlier requests
//   OpenAiBackend backend({.base_url = server.openai_base()}, {.model = "test-model"});
//   ... backend.complete(...) ...
//   nlohmann::json sent = server.requests();           // what reached the server: path, headers, body
//
// The server exits when this process ends, however it ends: it watches its stdin, a pipe held by this process.
#pragma once

#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "t2r/llm/http_client.hpp"

extern char** environ;

namespace t2r_test {

class LlmTestServer {
 public:
  explicit LlmTestServer(std::vector<std::string> extra_args = {}) {
    // Loopback requests must never go through a proxy from the environment.
    ::setenv("NO_PROXY", "127.0.0.1,localhost", 1);
    ::setenv("no_proxy", "127.0.0.1,localhost", 1);
    int out_pipe[2], in_pipe[2];
    if (::pipe2(out_pipe, O_CLOEXEC) != 0 || ::pipe2(in_pipe, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, out_pipe[1], 1);
    posix_spawn_file_actions_adddup2(&actions, in_pipe[0], 0);
    std::string script = std::string(T2R_SOURCE_DIR) + "/tests/llm_server.py";
    std::vector<std::string> args = {"python3", script, "--port", "0", "--exit-on-stdin-eof"};
    args.insert(args.end(), extra_args.begin(), extra_args.end());
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    int rc = ::posix_spawnp(&m_pid, "python3", &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(out_pipe[1]);
    ::close(in_pipe[0]);
    m_stdin = in_pipe[1];
    if (rc != 0) throw std::runtime_error("cannot start python3 tests/llm_server.py");
    std::string line;
    auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (line.find('\n') == std::string::npos) {
      auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      pollfd p{out_pipe[0], POLLIN, 0};
      if (left.count() <= 0 || ::poll(&p, 1, static_cast<int>(left.count())) <= 0) break;
      char buf[64];
      ssize_t n = ::read(out_pipe[0], buf, sizeof buf);
      if (n <= 0) break;
      line.append(buf, static_cast<std::size_t>(n));
    }
    ::close(out_pipe[0]);
    if (line.rfind("PORT ", 0) != 0) {
      stop();
      throw std::runtime_error("tests/llm_server.py did not report its port: '" + line + "'");
    }
    m_port = std::stoi(line.substr(5));
  }
  ~LlmTestServer() { stop(); }
  LlmTestServer(const LlmTestServer&) = delete;
  LlmTestServer& operator=(const LlmTestServer&) = delete;

  static LlmTestServer& shared() {
    static LlmTestServer server;
    return server;
  }

  int port() const { return m_port; }
  std::string root() const { return "http://127.0.0.1:" + std::to_string(m_port); }
  std::string openai_base() const { return root() + "/v1"; }
  std::string ollama_base() const { return root(); }

  nlohmann::json requests() const { return get("/_requests"); }
  int peak_concurrency() const { return get("/_stats")["peak_concurrency"].get<int>(); }
  void reset() const {
    t2r::llm::HttpRequest r;
    r.url = root() + "/_reset";
    r.body = "{}";
    auto resp = t2r::llm::HttpClient().send(r);
    if (resp.status != 200) throw std::runtime_error("cannot reset the test server");
  }

 private:
  nlohmann::json get(const std::string& path) const {
    t2r::llm::HttpRequest r;
    r.method = "GET";
    r.url = root() + path;
    auto resp = t2r::llm::HttpClient().send(r);
    if (resp.status != 200) throw std::runtime_error("test server did not answer " + path);
    return nlohmann::json::parse(resp.body);
  }

  void stop() {
    if (m_stdin >= 0) ::close(m_stdin);
    m_stdin = -1;
    if (m_pid > 0) {
      ::kill(m_pid, SIGTERM);
      int status = 0;
      ::waitpid(m_pid, &status, 0);
    }
    m_pid = -1;
  }

  pid_t m_pid = -1;
  int m_stdin = -1;
  int m_port = 0;
};

// A loopback port nothing listens on: bound once, then released.
inline int closed_port() {
  int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr);
  socklen_t len = sizeof addr;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  ::close(fd);
  return ntohs(addr.sin_port);
}

}  // namespace t2r_test
