// Plan validation: simulate a plan step by step with the shared successor function and explain the first failure.
//
// Overview: `validate_plan` executes calls (operation + objects, already resolved from names by translators/) from a
// start state. It stops at the first step whose precondition does not hold and lists *every* unsatisfied precondition
// literal of that step; for a plan that runs to the end but misses the goal it lists every unmet goal literal. An
// optional `StepCheck` (motion feasibility) is consulted for each symbolically applicable step. With `trace` on, the
// result records what each step added and deleted.
//
// Scheduled changes of the world (a task's interferences) can be applied while the plan runs, exactly as the executor
// applies them in an episode: before each step, and once more after the last step (before the goal is tested), every
// change that has not fired yet and whose trigger holds fires — an `at step N` change before the step with episode
// index N (`first_step` is the episode index of the plan's first step, e.g. the length of an executed prefix), a
// `when ...` change the first time its condition holds. Changes firing at the same point are all judged on the state
// before any of them.
//
//   auto result = validate_plan(grounded, grounded.initial_state(), calls, {.trace = true});
//   if (result.verdict != PlanVerdict::Valid) print(result.failure);
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "t2r/engine/grounded_task.hpp"

namespace t2r::engine {

// An operation applied to objects, before it is known whether the grounding has it.
struct ActionCall {
  SchemaId schema;
  std::vector<ObjectId> args;
};

// A verdict of an additional per-step check (e.g. motion feasibility).
struct StepCheckResult {
  enum class Status { Ok, Failed, Unknown };
  Status status = Status::Ok;
  std::string reason;  // for Failed/Unknown: what a person needs to know ("Door1 is closed")
};
using StepCheck = std::function<StepCheckResult(const State&, ActionId)>;

enum class PlanVerdict { Valid, StepFailed, GoalNotSatisfied };

struct StepFailure {
  std::size_t step = 0;                  // 0-based index of the failing step
  std::string action;                    // Pick(Lettuce, Fridge)
  std::vector<std::string> unsatisfied;  // every precondition literal that is false, in schema order
  std::vector<GroundLiteral> repair;     // the literals that would have to change ("set open(Fridge) to true")
  std::string check_reason;              // set when the extra check failed although the preconditions hold
  bool check_unknown = false;            // the extra check could not decide within its budget
  std::string undefined_cost;            // "(road-length b d)": the action's cost function has no value here
};

struct StepTrace {
  std::string action;
  std::vector<AtomId> added, deleted;
  StepCheckResult check;
};

struct ValidationOptions {
  bool trace = false;
  StepCheck check;                                  // empty: no extra check
  bool unknown_is_failure = false;                  // treat an undecided extra check as a failed step
  std::vector<domain::Interference> interferences;  // changes applied while the plan runs (see the overview)
  std::size_t first_step = 0;                       // the episode index of plan[0], for `at step N` triggers
  bool fire_after_last_step = true;  // false for a prefix: the plan that follows fires them before its first step
};

// A scheduled change that fired while the plan ran.
struct FiredChange {
  std::size_t before_step = 0;      // 0-based index of the plan step it fired before; the plan's length: after the last
  std::string name;                 // the interference's name
  std::string text;                 // its sentence ("Someone made the lettuce dirty again.") or one rendered from it
  std::vector<GroundAtom> ignored;  // edits of atoms the grounding does not know (static facts), not applied
};

struct ValidationResult {
  PlanVerdict verdict = PlanVerdict::Valid;
  std::size_t steps = 0;                 // steps in the plan
  std::size_t executed = 0;              // steps executed before the verdict
  std::uint64_t cost = 0;                // cost of the executed steps
  StepFailure failure;                   // when verdict == StepFailed
  std::vector<std::string> unmet_goals;  // when verdict == GoalNotSatisfied
  std::vector<StepTrace> trace;          // when options.trace
  std::size_t unknown_checks = 0;        // steps whose extra check was undecided (and not counted as failures)
  std::vector<FiredChange> changes;      // the scheduled changes that fired, in order
  State final_state;
  bool valid() const { return verdict == PlanVerdict::Valid; }
};

ValidationResult validate_plan(const GroundedTask& task, const State& start, const std::vector<ActionCall>& plan,
                               const ValidationOptions& options = {});

// A plan as its distinct calls and, per step, the index of its call: a long plan over a few actions takes four bytes a
// step, and each distinct call is looked up in the grounding once (`t2r validate`, translators::CompactPlan).
struct IndexedPlan {
  std::vector<ActionCall> calls;
  std::vector<std::uint32_t> steps;
  std::size_t size() const { return steps.size(); }
  bool empty() const { return steps.empty(); }
  const ActionCall& operator[](std::size_t i) const { return calls[steps[i]]; }
};
ValidationResult validate_plan(const GroundedTask& task, const State& start, const IndexedPlan& plan,
                               const ValidationOptions& options = {});

// A ground literal as the verifier's messages show it: "reachable(r3) (derived)" for a derived predicate's.
std::string shown_literal(const GroundedTask& task, const GroundLiteral& l);

// Every precondition literal of `call` that is false in `s`, in schema order, as text and as ground literals (the
// literals a repair would set: a derived predicate's are not among them, only its axioms make it hold). Works for
// calls the grounding pruned (statically false or unreachable preconditions).
void unsatisfied_preconditions(const GroundedTask& task, const ActionCall& call, const State& s,
                               std::vector<std::string>& text, std::vector<GroundLiteral>& literals);

// The unmet goal literals in `s`, in task order.
std::vector<std::string> unmet_goals(const GroundedTask& task, const State& s);

// Operation(Arg, ...) in the author's spelling.
std::string call_name(const GroundedTask& task, const ActionCall& call);

// "closed(Fridge) does not hold", "near(Fridge), handempty do not hold": false literals in the verifier's words (the
// verdict text, failure feedback in prompts). Past the first 10, only their number is said ("... and 990 more do not
// hold"): a goal of 100,000 literals would otherwise make a verdict of megabytes (the JSON lists them all).
std::string unsatisfied_text(const std::vector<std::string>& literals);

// The call's cost function at its arguments, "(road-length b d)"; "" when the schema's cost is a constant.
std::string cost_term(const domain::Task& task, const ActionCall& call);

}  // namespace t2r::engine
