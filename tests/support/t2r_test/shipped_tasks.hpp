// The shipped PDDL instances (tasks/pddl/<family>/), loaded and grounded for the planner tests.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

#include "t2r/engine/grounding.hpp"
#include "t2r/translators/load.hpp"

namespace t2r_test {

// tasks/pddl/<family>/domain.pddl with tasks/pddl/<family>/<problem>, grounded. Throws std::runtime_error (a test
// failure naming the file) if either does not load or the task does not ground.
inline t2r::engine::GroundedTask ground_shipped(const std::string& family, const std::string& problem) {
  const std::string dir = std::string(T2R_SOURCE_DIR) + "/tasks/pddl/" + family + "/";
  auto loaded = t2r::translators::load_problem(dir + "domain.pddl", dir + problem);
  if (!loaded) throw std::runtime_error("cannot load " + dir + problem);
  auto grounded = t2r::engine::ground(loaded->task);
  if (!grounded) throw std::runtime_error("cannot ground " + dir + problem);
  return std::move(grounded).value();
}

}  // namespace t2r_test
