// t2r: one binary, git-style subcommands. Thin: parse flags, call libraries, print.
#include <malloc.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/tools/command.hpp"

namespace t2r::tools {

std::vector<Command>& commands() {
  static std::vector<Command> all;
  return all;
}

}  // namespace t2r::tools

namespace {

void print_help() {
  auto cmds = t2r::tools::commands();
  std::sort(cmds.begin(), cmds.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  std::cout << "usage: t2r <command> [arguments]\n\ncommands:\n";
  for (const auto& c : cmds)
    std::cout << "  " << c.name << std::string(c.name.size() < 12 ? 12 - c.name.size() : 1, ' ') << c.summary << "\n";
  std::cout
      << "\n`t2r <command> --help` describes a command. Exit codes: 0 ok, 1 answer is no (invalid plan, unsolvable),\n"
         "2 usage or parse error, 3 external service failed, 4 internal error.\n";
}

}  // namespace

int main(int argc, char** argv) {
  // glibc keeps small freed blocks in fast bins and merges all of them each time a large block is freed; reading a
  // 50 MB problem frees millions of small nodes between large ones, and that merging took a tenth of the run
  // (perf/large_problem.py, 850,000 balls: 10.4 s -> 9.2 s). Planning and benchmark runs measured the same either way.
  mallopt(M_MXFAST, 0);
  using namespace t2r::tools;
  if (argc < 2 || std::string(argv[1]) == "help" || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    print_help();
    return argc < 2 ? exit_usage : exit_ok;
  }
  if (std::string(argv[1]) == "--version") {
    std::cout << "t2r 0.1.0\n";
    return exit_ok;
  }
  std::string name = argv[1];
  for (const auto& c : commands()) {
    if (c.name != name) continue;
    Args args{"t2r " + name, {argv + 2, argv + argc}};
    // Exceptions are for the environment only (I/O, allocation); they end here with a documented code.
    try {
      return c.run(args);
    } catch (const std::bad_alloc&) {
      std::cerr << "t2r: out of memory\n";
      return exit_internal;
    } catch (const std::exception& e) {
      std::cerr << "t2r " << name << ": internal error: " << e.what() << "\n";
      return exit_internal;
    }
  }
  std::vector<std::string> names;
  for (const auto& c : commands()) names.push_back(c.name);
  std::sort(names.begin(), names.end());
  std::cerr << "t2r: " << t2r::domain::unknown_choice("command", name, names) << " (run `t2r help`)\n";
  return exit_usage;
}
