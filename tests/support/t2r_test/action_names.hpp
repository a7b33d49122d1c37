// Ground actions by their printed names (`pick(Ball1, A, Left)`), for tests that write plans by hand.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "t2r/engine/grounded_task.hpp"

namespace t2r_test {

// Throws std::out_of_range (a test failure with the name in it) if the grounding has no such action.
inline t2r::engine::ActionId action_named(const t2r::engine::GroundedTask& g, const std::string& name) {
  for (std::uint32_t i = 0; i < g.num_actions(); ++i)
    if (g.action_name(t2r::engine::ActionId{i}) == name) return t2r::engine::ActionId{i};
  throw std::out_of_range("no ground action " + name);
}

inline std::vector<t2r::engine::ActionId> actions_named(const t2r::engine::GroundedTask& g,
                                                        const std::vector<std::string>& names) {
  std::vector<t2r::engine::ActionId> out;
  for (const auto& n : names) out.push_back(action_named(g, n));
  return out;
}

inline std::vector<std::string> action_names(const t2r::engine::GroundedTask& g,
                                             const std::vector<t2r::engine::ActionId>& plan) {
  std::vector<std::string> out;
  for (auto a : plan) out.push_back(g.action_name(a));
  return out;
}

}  // namespace t2r_test
