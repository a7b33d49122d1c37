// Subcommands of the `t2r` command line.
//
// Overview: each subcommand lives in its own file under tools/src/ and registers itself with a static Registration:
//
//   namespace {
//   int run_validate(const t2r::tools::Args& args) { ... return t2r::tools::exit_ok; }
//   const t2r::tools::Registration reg{{"validate", "check a plan against a domain and a task", run_validate}};
//   }
//
// `t2r help` lists them. Exit codes are the documented ones (docs/cli.md).
#pragma once

#include <string>
#include <vector>

namespace t2r::tools {

inline constexpr int exit_ok = 0;        // success; the plan is valid; a plan was found
inline constexpr int exit_no = 1;        // well-formed input, answer "no": invalid plan, unsolvable, infeasible
inline constexpr int exit_usage = 2;     // usage or parse error (bad flags, bad files)
inline constexpr int exit_external = 3;  // an external service failed (LLM endpoint)
inline constexpr int exit_internal = 4;  // an internal error (a bug): please report it

struct Args {
  std::string program;            // "t2r validate"
  std::vector<std::string> argv;  // arguments after the subcommand name
};

struct Command {
  std::string name;
  std::string summary;
  int (*run)(const Args&);
};

std::vector<Command>& commands();

struct Registration {
  explicit Registration(Command c) { commands().push_back(std::move(c)); }
};

}  // namespace t2r::tools
