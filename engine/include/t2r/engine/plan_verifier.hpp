// Verifying a proposed plan before it is executed: the verdict a person sees in `t2r validate` and an LLM sees in a
// repair round.
//
// Overview: whoever made a plan (a person, a planner, an LLM), `verify_plan` checks it from the state it will be
// executed in, with the validator's own simulation (validator.hpp):
//   - E403 an operation applied to an object whose groups do not declare it (the Constraint Statement `Z(O1, ...)`,
//     checked on the operation's first argument); this check is the only one of its kind (the plan reader does not
//     repeat it), an error by default for every entry point (`t2r validate`, `t2r llm parse`, the LLM methods), and
//     `require_declared = false` (the commands' `--allow-undeclared`) skips it,
//   - E401 the first step that is not executable, with every false precondition and the repair advice,
//   - E402 the goal literals still unmet at the end.
// Names that do not exist cannot reach this point: the reply parser (translators/) reports them (E303, E304) while
// resolving the plan, and callers merge its diagnostics with these. `step_ranges`, when given, point each
// diagnostic at the step's text in the reply or plan file. Scheduled changes (`validation.interferences`) that fire
// while the plan runs are in `validation.changes`; `describe_changes` puts them in words.
//
// `t2r validate` and `t2r llm parse` print `text`, and their JSON is built from the same Verification
// (tools/verdict_output.hpp), so a person and an LLM get the same verdict for the same plan.
//
//   Verification v = verify_plan(grounded, state, calls);
//   if (!v.valid()) send_back(v.text);   // "Plan failed to execute: step 3, Pick(Lettuce, Fridge), ..."
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/source.hpp"
#include "t2r/engine/grounded_task.hpp"
#include "t2r/engine/validator.hpp"

namespace t2r::engine {

enum class VerifyVerdict { Valid, Undeclared, StepFailed, GoalNotSatisfied };
const char* to_string(VerifyVerdict v);  // "valid", "operation not declared", "step not executable", "goal not ..."
// The verdict's stable id in JSON documents: "valid", "undeclared", "step_failed", "goal_not_satisfied".
const char* verdict_id(VerifyVerdict v);

struct VerifyOptions {
  bool require_declared = true;  // E403 rejects the plan; false: the check is skipped
  ValidationOptions validation;
};

struct Verification {
  VerifyVerdict verdict = VerifyVerdict::Valid;
  ValidationResult validation;      // the simulation (always run, also when E403 already rejects the plan)
  domain::Diagnostics diagnostics;  // E401, E402, E403
  std::string text;                 // the verdict in words, one finding per line
  bool valid() const { return verdict == VerifyVerdict::Valid; }
};

Verification verify_plan(const GroundedTask& task, const State& start, const std::vector<ActionCall>& plan,
                         const VerifyOptions& options = {},
                         const std::vector<domain::SourceRange>* step_ranges = nullptr);
// The same for a plan indexed by its distinct calls; step_range(i) is where step i is written (none: no positions).
Verification verify_plan(const GroundedTask& task, const State& start, const IndexedPlan& plan,
                         const VerifyOptions& options,
                         const std::function<domain::SourceRange(std::size_t)>& step_range = {});

// The validator's verdict in words: "Plan valid: 11 steps, cost 11, the goal holds.", "Plan failed to execute: step
// 3, ...", "Goal not satisfied after 11 steps: ...". Steps are numbered from 1.
std::string describe_validation(const GroundedTask& task, const std::vector<ActionCall>& plan,
                                const ValidationResult& result);
std::string describe_validation(const GroundedTask& task, const IndexedPlan& plan, const ValidationResult& result);

// The scheduled changes that fired, one line each, in the order they fired: "Change before step 10: Someone made the
// lettuce dirty again." (`after step N` once the last of `steps` steps ran, `at the start` for an empty plan).
// `step_word` names the steps ("prefix step" for a prefix).
std::vector<std::string> describe_changes(const std::vector<FiredChange>& changes, std::size_t steps,
                                          std::string_view step_word = "step");

}  // namespace t2r::engine
