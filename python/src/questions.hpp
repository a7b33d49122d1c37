// The questions the Python module answers, in C++: each returns the exit code and the JSON document the matching
// command prints with `--json` (built by the same tools/ functions), so that `to_dict()` equals the CLI's answer.
//
// Overview: a Problem is loaded once (from files or from text) and asked many questions; every answer starts with the
// warnings of loading, as the command's does. Sources given as text are named by the caller ("<plan>"), sources given
// as paths are read as the command line reads them (E001 for an unreadable file). Nothing here touches Python, so the
// module may release the GIL around any of them.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/translators/load.hpp"

namespace t2r::python {

struct Problem {
  translators::LoadedProblem loaded;
  domain::Diagnostics diagnostics;  // the warnings of loading
  std::string domain_path;          // "" when loaded from text: no default scene is looked for
  std::string problem_path;
};

// A file (`is_path`, read like the command line reads it) or a text named `name`.
struct Source {
  bool is_path = false;
  std::string value;
  std::string name;
};

// Where a plan starts and what changes on the way (`--from-state`, `--prefix`, `--interferences`).
struct StartArgs {
  std::optional<Source> state, prefix;
  std::optional<std::vector<std::string>> interferences;
};

// `--no-motion`, `--scene`, `--motion-budget-ms` (nullopt: the command's default).
struct MotionArgs {
  bool off = false;
  std::string scene;
  std::optional<double> budget_ms;
};

struct Reply {
  int exit_code = 0;
  nlohmann::json document;
};

// The problem, or the diagnostics (as diagnostics_json) explaining why there is none.
struct Loaded {
  std::shared_ptr<const Problem> problem;
  nlohmann::json diagnostics;
};
Loaded load_files(const std::string& domain_path, const std::string& problem_path);
Loaded load_texts(const Source& domain, const Source& problem);

// Names, objects, initial facts, goal and interferences of the task.
nlohmann::json describe(const Problem& p);

// `t2r validate DOMAIN PROBLEM PLAN --json [--format F] [--verbose] [--allow-undeclared] ...`.
Reply validate(const Problem& p, const Source& plan, const std::string& format, const StartArgs& start,
               bool allow_undeclared, bool verbose, const MotionArgs& motion);

// `t2r llm parse DOMAIN PROBLEM REPLY --json ...`.
Reply parse_reply(const Problem& p, const Source& reply, const StartArgs& start, bool allow_undeclared,
                  const MotionArgs& motion);

// What an LLM method sends back after this reply: {"accepted", "message" (the repair prompt, null when accepted),
// "note"}, from the Text2Reaction method's own verification with one repair round.
Reply feedback(const Problem& p, const Source& reply, const StartArgs& start, bool allow_undeclared,
               const MotionArgs& motion, const std::string& prompts_dir);

// The Off-Planner's prompt for the task, as `t2r llm prompt DOMAIN TASK` prints it: {"messages": [{"role",
// "content"}]}. `prompts_dir` "" is the shipped prompt library.
Reply offline_prompt(const Problem& p, const std::string& prompts_dir);

struct SearchArgs {
  std::string search;                   // "" : astar
  std::vector<std::string> heuristics;  // empty: the search's default
  std::optional<double> weight, time_limit, node_limit, memory_limit;
  bool symmetry = true, stubborn_sets = true, incremental = true;
};
// `t2r plan DOMAIN PROBLEM --json ...`. Thread-safe for distinct problems; needs no GIL.
Reply plan(const Problem& p, const SearchArgs& search, const StartArgs& start, const MotionArgs& motion);

// The validation of `steps` (validate's document) plus "state": the true atoms after them (static facts aside).
Reply simulate(const Problem& p, const Source& steps, const StartArgs& start, const MotionArgs& motion);

// The impact of the task's interference `name` in the start state with the remaining plan `plan` (default: an optimal
// plan from there), engine::classify_change with optimal costs-to-go from A*/LM-cut.
Reply classify_change(const Problem& p, const std::string& name, const std::optional<Source>& plan,
                      const StartArgs& start, double time_limit);

}  // namespace t2r::python
