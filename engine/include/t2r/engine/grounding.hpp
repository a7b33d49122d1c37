// Grounding: Task -> GroundedTask, once per task.
//
// Overview: predicates no effect mentions are static; their facts are evaluated here and never enter the state.
// A relaxed fixpoint from the initial state (ignoring delete effects and negative fluent preconditions) finds the
// reachable fluent atoms; only actions whose preconditions can all hold are kept. Atoms listed in
// `GroundingOptions::may_change` (e.g. what scheduled interferences will set or clear) count as reachable and make
// their predicates fluent, so re-planning after such a change needs no re-grounding. A schema's parameters are bound
// most-constrained first (a precondition literal is checked as soon as its variables are bound); action ids follow
// the schema and then the arguments' ids whatever that order.
//
// Validating one known plan needs only that plan's actions: `GroundingOptions::only_actions` grounds just those, in
// time linear in the task and the plan (no relaxed fixpoint over every schema).
#pragma once

#include <chrono>
#include <cstddef>
#include <optional>
#include <vector>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/task.hpp"
#include "t2r/engine/grounded_task.hpp"

namespace t2r::engine {

struct GroundingOptions {
  std::vector<domain::GroundAtom> may_change;
  // A task that grounds to more actions is refused with E501; it is found out in the first pass over the schemas
  // that reaches the limit, before any action is built.
  std::size_t max_actions = 5'000'000;
  // Limits of the caller's (e.g. `t2r plan --time-limit`, `--memory-limit`); grounding that has not finished by
  // the deadline stops with E502, one whose actions take more memory with E503. 0 / max(): none.
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  std::size_t memory_limit_bytes = 0;
  // Ground only these actions. The atoms are then the initial state's, the may-change ones and every atom these
  // actions' effects can add (conditions on fluent atoms are assumed satisfiable), so an atom without an id is never
  // true along any execution of them: a simulation of the plan gives the verdict the full grounding gives. A call
  // with the wrong arity or argument types, or whose static precondition fails, is left out, as the full grounding
  // leaves it out.
  std::optional<std::vector<ActionKey>> only_actions;
};

domain::Expected<GroundedTask> ground(const domain::TaskPtr& task, const GroundingOptions& options = {});

}  // namespace t2r::engine
