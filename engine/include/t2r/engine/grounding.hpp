// Grounding: Task -> GroundedTask, once per task.
//
// Overview: predicates no effect mentions are static; their facts are evaluated here and never enter the state.
// A relaxed fixpoint from the initial state (ignoring delete effects and negative fluent preconditions) finds the
// reachable fluent atoms; only actions whose preconditions can all hold are kept. Atoms listed in
// `GroundingOptions::may_change` (e.g. what scheduled interferences will set or clear) count as reachable and make
// their predicates fluent, so re-planning after such a change needs no re-grounding.
#pragma once

#include <cstddef>
#include <vector>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/task.hpp"
#include "t2r/engine/grounded_task.hpp"

namespace t2r::engine {

struct GroundingOptions {
  std::vector<domain::GroundAtom> may_change;
  std::size_t max_actions = 50'000'000;  // a limit, reported as error E501 when exceeded
};

domain::Expected<GroundedTask> ground(const domain::TaskPtr& task, const GroundingOptions& options = {});

}  // namespace t2r::engine
