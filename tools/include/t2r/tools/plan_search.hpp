// Planning for a loaded task as `t2r plan` does it, and its `--json` document: the command and the Python module
// share it, so that both give the same answer for the same question.
//
// Overview: `plan_search` grounds the task under the limits (they hold from `t0`, grounding included: E502/E503 end it
// as a limit reached), sets up the motion filter, executes the prefix and searches from where it ends. The result is an
// `Outcome`; `plan_json` is the document (docs/schemas/plan.schema.json, before Answer::finish) and `plan_error_json`
// the one of a run that stopped before the search.
#pragma once

#include <chrono>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "t2r/domain/task.hpp"
#include "t2r/engine/motion/feasibility.hpp"
#include "t2r/engine/search/search.hpp"
#include "t2r/tools/flags.hpp"
#include "t2r/tools/plan_check.hpp"
#include "t2r/tools/read_watchdog.hpp"
#include "t2r/tools/verdict_output.hpp"
#include "t2r/translators/plan.hpp"

namespace t2r::tools {

struct Outcome {
  engine::search::SearchResult result;
  translators::Plan plan;
  double total_seconds = 0;
  std::string scene_path;  // empty: motion not checked
  engine::MotionStats motion;
  bool searched = false;  // false: stopped before the search (bad input, or a limit reached while grounding)
};

// The `t2r plan --json` document; unit_cost is null when grounding stopped before the search.
nlohmann::json plan_json(const Outcome& out, const engine::search::SearchOptions& opt, const domain::Task& task,
                         nlohmann::json unit_cost);
nlohmann::json plan_error_json(const engine::search::SearchOptions& opt);

// The flags of the search (`--search`, `--heuristic`, `--weight`, the limits, `--no-symmetry`, `--no-stubborn-sets`,
// `--no-incremental`) into `opt`; false after printing "PROGRAM: message" to `usage`.
bool search_options(const Args& args, const ParsedFlags& f, engine::search::SearchOptions& opt, std::ostream& usage);

// Where `--time-limit` ends, counted from `t0` (max() without one).
std::chrono::steady_clock::time_point deadline_of(const engine::search::SearchOptions& opt,
                                                  std::chrono::steady_clock::time_point t0);
// What `t2r plan` answers when reading the task passes a limit (ReadWatchdog): E504 (time) or E505 (memory), the
// search's message for that limit after "PROGRAM: " on stderr, and the document with --json. Returns exit_no.
int reading_limit_answer(const std::string& program, const engine::search::SearchOptions& opt,
                         ReadWatchdog::Limit limit, std::chrono::steady_clock::time_point t0, Answer& answer);

// Returns exit_ok (a plan), exit_no (unsolvable or a limit reached: "PROGRAM: reason" goes to `err`) or exit_usage
// (reported to `answer`); `doc` is the document to finish with. Releases nothing it does not own: `task` must outlive
// the call only.
int plan_search(const domain::TaskPtr& task, const StartFlags& flags, const std::string& domain_path,
                const MotionChooser& choose, const engine::search::SearchOptions& opt,
                std::chrono::steady_clock::time_point t0, const std::string& program, Answer& answer, std::ostream& err,
                Outcome& out, nlohmann::json& doc);

}  // namespace t2r::tools
