// ServedOracle: `t2r llm serve-oracle ARGS` as a child process, for end-to-end tests of the served oracle.
//
//   t2r_test::ServedOracle s({"--port", "0"});
//   REQUIRE(s.read_port());                           // the "PORT <n>" line, within 30 s
//   ... talk to http://127.0.0.1:<s.port()>/v1 ...
//   s.signal(SIGTERM);
//   CHECK(s.wait_exit() == 0);                        // nullopt: still running after the wait (then killed)
//   CHECK_THAT(s.err(), Contains("serving the oracle backend on"));
//
// Nothing outlives the test: the destructor kills a child that is still running.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "t2r_test/temp_dir.hpp"

extern char** environ;

namespace t2r_test {

class ServedOracle {
 public:
  explicit ServedOracle(std::vector<std::string> args) : m_dir("served_oracle") {
    int out[2];
    if (::pipe2(out, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
    m_err_path = (m_dir / "stderr.txt").string();
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, out[1], 1);
    posix_spawn_file_actions_addopen(&actions, 2, m_err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<std::string> all = {T2R_BINARY, "llm", "serve-oracle"};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    int rc = ::posix_spawn(&m_pid, T2R_BINARY, &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(out[1]);
    m_out = out[0];
    if (rc != 0) throw std::runtime_error("cannot start " + std::string(T2R_BINARY));
  }
  ~ServedOracle() {
    if (m_pid > 0) {
      ::kill(m_pid, SIGKILL);
      ::waitpid(m_pid, nullptr, 0);
    }
    if (m_out >= 0) ::close(m_out);
  }
  ServedOracle(const ServedOracle&) = delete;
  ServedOracle& operator=(const ServedOracle&) = delete;

  // Reads the first line of standard output; true when it is "PORT <n>".
  bool read_port(std::chrono::seconds timeout = std::chrono::seconds(30)) {
    auto deadline = std::chrono::steady_clock::now() + timeout;
    while (m_first_line.find('\n') == std::string::npos) {
      auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      pollfd p{m_out, POLLIN, 0};
      if (left.count() <= 0 || ::poll(&p, 1, static_cast<int>(left.count())) <= 0) return false;
      char buf[64];
      ssize_t n = ::read(m_out, buf, sizeof buf);
      if (n <= 0) return false;
      m_first_line.append(buf, static_cast<std::size_t>(n));
    }
    if (m_first_line.rfind("PORT ", 0) != 0) return false;
    m_port = std::stoi(m_first_line.substr(5));
    return m_port > 0;
  }
  int port() const { return m_port; }
  const std::string& first_line() const { return m_first_line; }
  std::string base_url() const { return "http://127.0.0.1:" + std::to_string(m_port) + "/v1"; }
  std::string root() const { return "http://127.0.0.1:" + std::to_string(m_port); }

  void signal(int sig) const { ::kill(m_pid, sig); }

  // The exit code once the child has exited; nullopt if it is still running after `timeout` (it is then killed) or
  // ended by a signal.
  std::optional<int> wait_exit(std::chrono::seconds timeout = std::chrono::seconds(30)) {
    auto deadline = std::chrono::steady_clock::now() + timeout;
    int status = 0;
    while (::waitpid(m_pid, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() >= deadline) {
        ::kill(m_pid, SIGKILL);
        ::waitpid(m_pid, &status, 0);
        m_pid = -1;
        return std::nullopt;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    m_pid = -1;
    return WIFEXITED(status) ? std::optional<int>(WEXITSTATUS(status)) : std::nullopt;
  }

  // Everything the child wrote to standard error so far.
  std::string err() const { return read_file(m_err_path); }
  // The rest of standard output after the first line (read once the child has exited).
  std::string rest_of_stdout() {
    std::string out = m_first_line.substr(std::min(m_first_line.size(), m_first_line.find('\n') + 1));
    char buf[4096];
    for (ssize_t n; (n = ::read(m_out, buf, sizeof buf)) > 0;) out.append(buf, static_cast<std::size_t>(n));
    return out;
  }

 private:
  TempDir m_dir;
  std::string m_err_path;
  pid_t m_pid = -1;
  int m_out = -1;
  int m_port = 0;
  std::string m_first_line;
};

}  // namespace t2r_test
