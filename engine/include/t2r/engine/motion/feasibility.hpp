// Motion feasibility of symbolic actions: is there a collision-free base or arm path for this step?
//
// Overview: a FeasibilityChecker answers, for a state and a ground action, Feasible (with the path), Infeasible (with
// a reason a person understands) or Unknown (the time budget ran out). The checker made by make_motion_checker plans
// with OMPL (SE(2) base paths, joint-space arm paths) against a domain::Scene whose geometric state is derived from the
// symbolic state (see scene.hpp for the bindings). Verdicts are cached by the geometry-relevant atoms of the state
// plus the action, so search never solves the same query twice.
//
//   auto checker = make_motion_checker(scene, grounded, MotionOptions{});
//   MotionVerdict v = checker->check(grounded, state, action);
//   if (v.status == MotionStatus::Infeasible) std::cout << v.reason << "\n";
//   search_options.action_filter = make_action_filter(*checker, grounded);  // planners skip infeasible actions
//
// A checker is not thread-safe; use one per thread.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "t2r/domain/ids.hpp"
#include "t2r/domain/scene.hpp"
#include "t2r/engine/grounded_task.hpp"
#include "t2r/engine/state.hpp"
#include "t2r/engine/validator.hpp"

namespace t2r::engine {

enum class MotionStatus { Feasible, Infeasible, Unknown };
const char* to_string(MotionStatus s);

struct MotionPath {
  enum class Kind { None, Base, Arm };
  Kind kind = Kind::None;
  // Base: (x, y, theta) per waypoint. Arm: the joint angles per waypoint.
  std::vector<std::vector<double>> waypoints;
  domain::Pose2 base;  // where the base stood when the motion began (Arm: the pose the arm moved from)
};

struct MotionVerdict {
  MotionStatus status = MotionStatus::Feasible;
  std::string reason;                      // why (Infeasible, Unknown) or what was checked (Feasible)
  std::shared_ptr<const MotionPath> path;  // Feasible: never null (Kind::None when no motion is needed)
  bool motion = false;                     // false: the operation needs no motion (not bound in the scene)
  bool cached = false;                     // answered from the cache
  double time_ms = 0;                      // planning time of the query that produced it
  // Feasible while the robot is at a place with several interaction poses (near(Door1) does not say at which one the
  // base stands, so the action must be feasible from each): the verdict from each pose, in the scene's order. The
  // fields above are those of the first, with a reason that says so. Empty otherwise.
  std::vector<MotionVerdict> from_each;
};

struct MotionOptions {
  double budget_ms = 50;          // per query; `--motion-budget-ms`
  std::uint64_t max_checks = 0;   // per query, validity checks; 0 = unlimited. Deterministic budget for tests.
  std::uint32_t seed = 42;        // every query samples from this seed, so verdicts do not depend on query order
  double reach_tolerance = 0.02;  // metres between end effector and target
  bool cache = true;
  bool verbose = false;  // OMPL's console output
};

struct MotionStats {
  std::uint64_t queries = 0;                                // checks of motion actions
  std::uint64_t cache_hits = 0;                             // answered without planning
  std::uint64_t feasible = 0, infeasible = 0, unknown = 0;  // of the planned (non-cached) queries
  double planning_ms = 0;
  double hit_rate() const {
    return queries == 0 ? 0.0 : static_cast<double>(cache_hits) / static_cast<double>(queries);
  }
};

class FeasibilityChecker {
 public:
  virtual ~FeasibilityChecker() = default;
  virtual MotionVerdict check(const GroundedTask& task, const State& state, ActionId action) = 0;
  virtual MotionStats stats() const = 0;
};

// Names in the scene that the task does not know are ignored here (a door whose atom does not exist is never open);
// translators::check_scene reports them to the user first.
std::unique_ptr<FeasibilityChecker> make_motion_checker(const domain::Scene& scene, const GroundedTask& task,
                                                        MotionOptions options);

// What a planner does with an Unknown verdict. Allow (the default): the action stays applicable, because a budget
// running out proves nothing and pruning it could make a solvable task look unsolvable; the validator still reports
// the step as unknown. Reject: only proven-feasible actions are applicable.
enum class UnknownPolicy { Allow, Reject };

// Whether a planner may apply an action of this verdict.
bool passes(MotionStatus status, UnknownPolicy unknown = UnknownPolicy::Allow);

// The planner's SearchOptions::action_filter: true when the action may be applied. The checker must outlive it.
std::function<bool(const State&, ActionId)> make_action_filter(FeasibilityChecker& checker, const GroundedTask& task,
                                                               UnknownPolicy unknown = UnknownPolicy::Allow);

// The adapters between motion verdicts and the validator's and executor's per-step checks, in one place.
// A verdict as a step check's result: Infeasible fails the step, Unknown leaves it undecided, each with the checker's
// reason. `prefixed` (texts that mix motion with other checks, e.g. an episode's end reason) puts "motion infeasible: "
// or "motion undecided: " before it and keeps no reason for a feasible step; otherwise the reason is kept as it is.
StepCheckResult step_check_result(const MotionVerdict& v, bool prefixed);
// The step check of `checker` on `task`; both must outlive it.
StepCheck make_step_check(FeasibilityChecker& checker, const GroundedTask& task, bool prefixed);
// A planner's action filter from a step check: an action passes unless its check fails (an undecided check passes,
// as UnknownPolicy::Allow says). Null for a null check.
std::function<bool(const State&, ActionId)> action_filter_of(StepCheck check);

}  // namespace t2r::engine
