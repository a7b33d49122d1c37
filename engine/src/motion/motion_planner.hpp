// Private to engine/src/motion: the geometric planner behind the FeasibilityChecker. It knows the scene and nothing
// symbolic; motion_checker.cpp turns a symbolic state into the door states and poses it needs. Its implementation is
// the only translation unit that includes OMPL.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "t2r/domain/scene.hpp"
#include "t2r/engine/motion/feasibility.hpp"

namespace t2r::engine::motion_detail {

// Bit i set: door i of the scene is closed (an obstacle).
using DoorMask = std::uint64_t;
inline constexpr std::size_t max_doors = 64;

class MotionPlanner {
 public:
  MotionPlanner(const domain::Scene& scene, const MotionOptions& options);
  ~MotionPlanner();
  MotionPlanner(const MotionPlanner&) = delete;
  MotionPlanner& operator=(const MotionPlanner&) = delete;

  // A base path from `start` to `goal` (the interaction pose of `goal_name`).
  MotionVerdict plan_base(const domain::Pose2& start, const domain::Pose2& goal, const std::string& goal_name,
                          DoorMask closed);
  // An arm path from the rest pose, with the base at `base`, to a configuration reaching `target`.
  MotionVerdict plan_arm(const domain::Pose2& base, const domain::Point2& target, const std::string& target_name,
                         DoorMask closed);
  // The room (or doorway) that holds `p`, as the reasons name it; its coordinates when none does.
  std::string place_name(const domain::Point2& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace t2r::engine::motion_detail
