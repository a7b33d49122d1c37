// Running the t2r binary from end-to-end tests.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

namespace t2r_test {

struct CliRun {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

inline const std::filesystem::path& source_dir() {
  static const std::filesystem::path root = T2R_SOURCE_DIR;
  return root;
}

inline std::string quote(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `t2r ARGS` (ARGS already quoted as needed) in `cwd` (the source directory unless given); stderr goes to a
// temporary file. With `time_limit_s`, the run is killed after that many seconds (coreutils `timeout`): the exit code
// is then 124 (or 137), so a hang fails the test instead of stalling it. A run killed by a signal exits 128 + signal.
inline CliRun run_cli(const std::string& args, const std::filesystem::path& cwd = source_dir(), int time_limit_s = 0) {
  static int counter = 0;
  auto err_path = std::filesystem::temp_directory_path() /
                  ("t2r_cli_err_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".txt");
  const std::string limit = time_limit_s > 0 ? "timeout -k 5 " + std::to_string(time_limit_s) + " " : std::string();
  const std::string cmd =
      "cd " + quote(cwd) + " && " + limit + quote(T2R_BINARY) + " " + args + " 2>" + quote(err_path);
  CliRun r;
  FILE* p = ::popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = slurp(err_path);
  std::filesystem::remove(err_path);
  return r;
}

}  // namespace t2r_test
