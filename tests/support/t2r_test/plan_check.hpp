// Executes a plan with the shared successor function: the check the planner tests make of every plan they get.
#pragma once

#include <vector>

#include "t2r/engine/grounded_task.hpp"

namespace t2r_test {

// True if every step applies in turn from `start` and the goal holds at the end.
inline bool plan_reaches_goal(const t2r::engine::GroundedTask& g, const t2r::engine::State& start,
                              const std::vector<t2r::engine::ActionId>& plan) {
  t2r::engine::State s = start;
  for (auto a : plan) {
    if (!g.is_applicable(a, s)) return false;
    s = g.successor(s, a);
  }
  return g.is_goal(s);
}

}  // namespace t2r_test
