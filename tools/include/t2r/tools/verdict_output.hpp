// Printing a verified plan, and the JSON answers of the commands with `--json`: one rendering for `t2r validate` and
// `t2r llm parse`, so that both print the same verdict for the same plan.
//
// Overview: a command verifies with engine::verify_plan (engine/plan_verifier.hpp), then prints
// `verification_text` (the changes that fired, the verifier's text, the motion line) and, with `--json`,
// `verification_json`, built from the same Verification. `Answer` keeps what a command reports on its way (diagnostics,
// usage errors): stderr gets them as without `--json`, and with `--json` one document goes to stdout whatever happens,
// carrying them as a `diagnostics` array, with the exit code the command returns. The shapes are documented in
// docs/schemas/ (validate, plan, llm-parse).
//
//   Answer answer(args);
//   if (answer.report(problem.diagnostics())) return answer.finish(no_verification_json(), exit_usage);
//   auto v = engine::verify_plan(g, start.state, calls, options, &ranges);
//   answer.report(v.diagnostics);
//   if (!answer.json()) std::cout << verification_text(g, v, calls.size(), start, scene, "");
//   return answer.finish(verification_json(g, v, [&](std::size_t i) { return ranges[i]; }), v.valid() ? exit_ok : exit_no);
#pragma once

#include <ostream>
#include <sstream>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/engine/grounded_task.hpp"
#include "t2r/engine/plan_verifier.hpp"
#include "t2r/tools/command.hpp"
#include "t2r/tools/start_state.hpp"

namespace t2r::tools {

// True if `--json` is among the flags (before `--`): known before the flags are parsed, so that a usage error is
// answered in JSON too.
bool wants_json(const Args& args);

// [{"code", "severity", "message", "file", "line", "column", "notes": [{"message", "file", "line", "column"}]}];
// file, line and column are null for a diagnostic without a position.
nlohmann::json diagnostics_json(const domain::Diagnostics& ds);

// The verdict as JSON: valid, verdict (engine::verdict_id), text, steps, executed, cost, failure, unmet_goals,
// changes, unknown_checks and, when the validation was traced, trace. `step_range(i)` locates step i (asked for the
// failing step only).
nlohmann::json verification_json(const engine::GroundedTask& g, const engine::Verification& v,
                                 const std::function<domain::SourceRange(std::size_t)>& step_range);
// The same keys for a command that stopped before a verdict: valid false, verdict and text null, ...
nlohmann::json no_verification_json();

// What is printed for a verification: with `trace`, what each step added (+) and deleted (-); the changes that fired
// during the prefix and the plan; the verifier's text, its first line after `verdict_prefix` ("Verdict: " in
// `t2r llm parse`); with a scene, "Motion checked in SCENE." (and the steps the budget left undecided).
std::string verification_text(const engine::GroundedTask& g, const engine::Verification& v, std::size_t plan_steps,
                              const Start& start, const std::string& scene_path, const std::string& verdict_prefix,
                              bool trace = false);

// The answer of one command run; see the overview. Not thread-safe.
class Answer {
 public:
  explicit Answer(const Args& args);
  // A JSON answer that prints nothing (the Python module): report only keeps, document() gives the result.
  static Answer silent(std::string program);

  bool json() const { return m_json; }
  // Prints the diagnostics to stderr and keeps them; true if one is an error.
  bool report(const domain::Diagnostics& ds);
  // Where usage messages go ("t2r validate: unknown option ..."): stderr, and with --json each "PROGRAM: message"
  // line is kept as a diagnostic with code "usage".
  std::ostream& usage();
  // With --json, prints `doc` with "diagnostics" and "exit_code" added to stdout. Returns exit_code.
  int finish(nlohmann::json doc, int exit_code);
  // `doc` with "diagnostics" and "exit_code" added, as finish prints it.
  nlohmann::json document(nlohmann::json doc, int exit_code) const;

 private:
  bool m_silent = false;
  std::string m_program;
  bool m_json = false;
  domain::Diagnostics m_diagnostics;
  std::ostringstream m_usage;
};

}  // namespace t2r::tools
