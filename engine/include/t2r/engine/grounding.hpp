// Grounding: Task -> GroundedTask, once per task.
//
// Overview: predicates no effect mentions are static; their facts are evaluated here and never enter the state.
// A relaxed fixpoint from the initial state (ignoring delete effects and negative fluent preconditions) finds the
// reachable fluent atoms; only actions whose preconditions can all hold are kept. Atoms listed in
// `GroundingOptions::may_change` (e.g. what scheduled interferences will set or clear) count as reachable and make
// their predicates fluent, so re-planning after such a change needs no re-grounding. A schema's parameters are bound
// most-constrained first (a precondition literal is checked as soon as its variables are bound); action ids follow
// the schema and then the arguments' ids whatever that order.
#pragma once

#include <chrono>
#include <cstddef>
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
};

domain::Expected<GroundedTask> ground(const domain::TaskPtr& task, const GroundingOptions& options = {});

}  // namespace t2r::engine
