// The one translation unit that includes OMPL. Collision shapes are Boost.Geometry polygons (scene_geometry.hpp).
//
// A query is decided in three stages, cheapest first:
//   1. the start and the goal must be collision-free (else Infeasible, naming what they hit);
//   2. a proof of disconnection: the disc inscribed in the footprint must be able to get from start to goal through
//      the free space (obstacles grown by its radius). The grown obstacles are polygons inscribed in the true grown
//      shapes, so the free space is over-approximated and "disconnected" is a sound proof (else Infeasible, naming
//      the closed doors whose opening would connect them). The arm's counterpart is its reach annulus;
//   3. OMPL (RRT-Connect) searches a path within the budget (Feasible with the path, else Unknown).
#include "motion_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <numbers>
#include <optional>

#include <fmt/format.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include "scene_geometry.hpp"

namespace t2r::engine::motion_detail {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using domain::Point2;
using domain::Pose2;

namespace {

using Clock = std::chrono::steady_clock;

constexpr double pi = std::numbers::pi;

double wrap_angle(double a) {
  // A large angle in one step (the loops below would take a + 2 pi == a for ever); small ones exactly as always.
  if (std::abs(a) > 64 * pi) a = std::remainder(a, 2 * pi);
  while (a > pi) a -= 2 * pi;
  while (a < -pi) a += 2 * pi;
  return a;
}

// The fraction of the space's extent between two validity checks along a motion, for checks every `step` (in the
// units of the extent). OMPL refuses a fraction outside (epsilon, 1), and counts the checks of one motion in an
// unsigned int; a space that needs more than max_checks_across checks to cross it at `step` is not checked at all
// (nullopt), rather than with a coarser step that could let a wall slip between two checks.
constexpr double max_checks_across = 1e9;

std::optional<double> resolution_fraction(double step, double extent) {
  if (!(step > 0) || !(extent > 0) || !std::isfinite(extent) || !(extent / step <= max_checks_across))
    return std::nullopt;
  return std::min(0.5, step / extent);
}

// Samplers with their own seed: every query then samples the same sequence whatever ran before it.
class SeededSE2Sampler : public ob::StateSampler {
 public:
  SeededSE2Sampler(const ob::StateSpace* space, std::uint32_t seed) : ob::StateSampler(space) {
    rng_.setLocalSeed(seed);
  }
  void sampleUniform(ob::State* state) override {
    const auto& b = space_->as<ob::SE2StateSpace>()->getBounds();
    auto* s = state->as<ob::SE2StateSpace::StateType>();
    s->setXY(rng_.uniformReal(b.low[0], b.high[0]), rng_.uniformReal(b.low[1], b.high[1]));
    s->setYaw(rng_.uniformReal(-pi, pi));
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const auto& b = space_->as<ob::SE2StateSpace>()->getBounds();
    const auto* n = near->as<ob::SE2StateSpace::StateType>();
    auto* s = state->as<ob::SE2StateSpace::StateType>();
    s->setXY(std::clamp(n->getX() + rng_.uniformReal(-distance, distance), b.low[0], b.high[0]),
             std::clamp(n->getY() + rng_.uniformReal(-distance, distance), b.low[1], b.high[1]));
    s->setYaw(wrap_angle(n->getYaw() + rng_.uniformReal(-distance, distance)));
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stddev) override {
    const auto& b = space_->as<ob::SE2StateSpace>()->getBounds();
    const auto* m = mean->as<ob::SE2StateSpace::StateType>();
    auto* s = state->as<ob::SE2StateSpace::StateType>();
    s->setXY(std::clamp(rng_.gaussian(m->getX(), stddev), b.low[0], b.high[0]),
             std::clamp(rng_.gaussian(m->getY(), stddev), b.low[1], b.high[1]));
    s->setYaw(wrap_angle(rng_.gaussian(m->getYaw(), stddev)));
  }
};

class SeededRealVectorSampler : public ob::RealVectorStateSampler {
 public:
  SeededRealVectorSampler(const ob::StateSpace* space, std::uint32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

class SeededRRTConnect : public og::RRTConnect {
 public:
  SeededRRTConnect(const ob::SpaceInformationPtr& si, std::uint32_t seed) : og::RRTConnect(si) {
    rng_.setLocalSeed(seed);
  }
};

// The configurations whose end effector is within `tolerance` of the target; samples them by solving the last two
// joints analytically after drawing the others.
class ReachGoal : public ob::GoalSampleableRegion {
 public:
  ReachGoal(const ob::SpaceInformationPtr& si, const domain::ArmModel& arm, Pose2 base, Point2 target, double tolerance,
            std::uint32_t seed)
      : ob::GoalSampleableRegion(si), m_arm(arm), m_base(base), m_target(target) {
    setThreshold(tolerance);
    m_rng.setLocalSeed(seed ^ 0x5bd1e995u);
  }

  double distanceGoal(const ob::State* st) const override {
    Point2 e = arm_points(m_arm, m_base, values(st)).back();
    return std::hypot(e.x - m_target.x, e.y - m_target.y);
  }

  void sampleGoal(ob::State* st) const override {
    auto* s = st->as<ob::RealVectorStateSpace::StateType>();
    const std::size_t n = m_arm.links.size();
    for (int attempt = 0; attempt < 32; ++attempt) {
      std::vector<double> q(n, 0.0);
      for (std::size_t i = 0; i + 2 < n; ++i) q[i] = m_rng.uniformReal(m_arm.limits[i].first, m_arm.limits[i].second);
      if (solve_last_two(q)) {
        for (std::size_t i = 0; i < n; ++i) s->values[i] = q[i];
        return;
      }
    }
    // No solution drawn: an out-of-bounds state, which OMPL discards before using it.
    for (std::size_t i = 0; i < n; ++i) s->values[i] = m_arm.limits[i].second + 1.0;
  }

  unsigned int maxSampleCount() const override { return std::numeric_limits<unsigned int>::max(); }

 private:
  std::vector<double> values(const ob::State* st) const {
    const auto* s = st->as<ob::RealVectorStateSpace::StateType>();
    return std::vector<double>(s->values, s->values + m_arm.links.size());
  }

  bool in_limits(std::size_t i, double& a) const {
    for (double shift : {0.0, 2 * pi, -2 * pi}) {
      double v = a + shift;
      if (v >= m_arm.limits[i].first && v <= m_arm.limits[i].second) {
        a = v;
        return true;
      }
    }
    return false;
  }

  bool solve_last_two(std::vector<double>& q) const {
    const std::size_t n = q.size();
    std::vector<Point2> pts = arm_points(m_arm, m_base, q);
    double heading = m_base.theta;
    for (std::size_t i = 0; i + 2 < n; ++i) heading += q[i];
    if (n == 1) {
      Point2 w = pts[0];
      double a = wrap_angle(std::atan2(m_target.y - w.y, m_target.x - w.x) - heading);
      if (!in_limits(0, a)) return false;
      q[0] = a;
      return true;
    }
    Point2 w = pts[n - 2];
    double l1 = m_arm.links[n - 2], l2 = m_arm.links[n - 1];
    double dx = m_target.x - w.x, dy = m_target.y - w.y;
    double d2 = dx * dx + dy * dy;
    double c = (d2 - l1 * l1 - l2 * l2) / (2 * l1 * l2);
    if (c < -1 || c > 1) return false;
    double elbow = std::acos(c);
    bool up_first = m_rng.uniformBool();
    for (int k = 0; k < 2; ++k) {
      double q2 = ((k == 0) == up_first) ? elbow : -elbow;
      double q1 = wrap_angle(std::atan2(dy, dx) - std::atan2(l2 * std::sin(q2), l1 + l2 * std::cos(q2)) - heading);
      if (in_limits(n - 2, q1) && in_limits(n - 1, q2)) {
        q[n - 2] = q1;
        q[n - 1] = q2;
        return true;
      }
    }
    return false;
  }

  domain::ArmModel m_arm;
  Pose2 m_base;
  Point2 m_target;
  mutable ompl::RNG m_rng;
};

MotionVerdict verdict(MotionStatus s, std::string reason) {
  MotionVerdict v;
  v.status = s;
  v.reason = std::move(reason);
  v.motion = true;
  return v;
}

}  // namespace

struct MotionPlanner::Impl {
  SceneGeometry geometry;
  MotionOptions options;
  std::uint64_t checks = 0;
  // The budget of the running phase (search, then shortcut). Validity checks test it themselves: one motion of a
  // large scene can take millions of checks, and OMPL asks its termination condition only between motions.
  Clock::time_point deadline;

  Impl(const domain::Scene& s, const MotionOptions& o) : geometry(s), options(o) {}

  void start_budget() {
    checks = 0;
    deadline = Clock::now() + std::chrono::microseconds(static_cast<std::int64_t>(options.budget_ms * 1000));
  }

  bool out_of_budget() const {
    return (options.max_checks != 0 && checks >= options.max_checks) || Clock::now() >= deadline;
  }

  // A state checked after the budget ran out counts as invalid: the motion being checked is then given up at once,
  // and the planner stops at its next termination check. Nothing is proven by it, so the verdict stays Unknown.
  template <class Valid>
  bool budgeted(Valid valid) {
    if (out_of_budget()) return false;
    ++checks;
    return valid();
  }

  ob::PlannerTerminationCondition termination() {
    return ob::PlannerTerminationCondition([this] { return out_of_budget(); });
  }

  std::string budget_text() const {
    return options.max_checks != 0 ? fmt::format("{:g} ms / {} checks", options.budget_ms, options.max_checks)
                                   : fmt::format("{:g} ms", options.budget_ms);
  }

  // Greedy shortcutting: from each waypoint jump to the farthest one reachable in a straight motion. Deterministic,
  // unlike OMPL's randomized simplifier.
  static void shortcut(const ob::SpaceInformationPtr& si, og::PathGeometric& path) {
    auto& states = path.getStates();
    if (states.size() < 3) return;
    std::vector<ob::State*> kept{states.front()};
    std::size_t i = 0;
    while (i + 1 < states.size()) {
      std::size_t j = states.size() - 1;
      while (j > i + 1 && !si->checkMotion(states[i], states[j])) --j;
      kept.push_back(states[j]);
      i = j;
    }
    og::PathGeometric out(si);
    for (ob::State* s : kept) out.append(s);
    path = out;
  }

  MotionVerdict plan_base(const Pose2& start, const Pose2& goal, const std::string& goal_name, DoorMask closed) {
    World& w = geometry.world(closed);
    const std::string from = geometry.place_name(start.point()), to = geometry.place_name(goal.point());
    if (!geometry.base_valid(start, w))
      return verdict(MotionStatus::Infeasible,
                     fmt::format("the base at {} in {} collides with {}", fmt_point(start.point()), from,
                                 geometry.base_collision(start, w)));
    if (!geometry.base_valid(goal, w))
      return verdict(MotionStatus::Infeasible,
                     fmt::format("the interaction pose of {} at {} collides with {}", goal_name,
                                 fmt_point(goal.point()), geometry.base_collision(goal, w)));
    if (geometry.inscribed() > 0) {
      const BMulti& free = geometry.free_space(w);
      int a = geometry.component(free, start.point()), b = geometry.component(free, goal.point());
      if (a >= 0 && b >= 0 && a != b) {
        std::string cause = geometry.door_cause(start, goal, closed);
        return verdict(MotionStatus::Infeasible,
                       fmt::format("no collision-free base path from {} to {} ({}): {}", from, to, goal_name, cause));
      }
    }

    auto space = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds rb(2);
    const BBox& bounds = geometry.bounds();
    rb.setLow(0, bounds.min_corner().x());
    rb.setHigh(0, bounds.max_corner().x());
    rb.setLow(1, bounds.min_corner().y());
    rb.setHigh(1, bounds.max_corner().y());
    space->setBounds(rb);
    const std::uint32_t seed = options.seed;
    space->setStateSamplerAllocator(
        [seed](const ob::StateSpace* s) { return std::make_shared<SeededSE2Sampler>(s, seed); });
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([this, &w](const ob::State* st) {
      return budgeted([&] {
        const auto* s = st->as<ob::SE2StateSpace::StateType>();
        return geometry.base_valid(Pose2{s->getX(), s->getY(), s->getYaw()}, w);
      });
    });
    const std::string what = fmt::format("base path from {} to {} ({})", from, to, goal_name);
    // Motions are checked at steps of a quarter of the footprint's smallest radius, so no wall slips between checks.
    const double inscribed = geometry.inscribed();
    double step = std::max(0.01, std::min(inscribed > 0 ? inscribed : geometry.footprint_radius(), 0.4) / 4);
    auto fraction = resolution_fraction(step, si->getMaximumExtent());
    if (!fraction) return too_large(what, step, si->getMaximumExtent(), "m");
    si->setStateValidityCheckingResolution(*fraction);
    si->setup();
    ob::ScopedState<ob::SE2StateSpace> s0(space), s1(space);
    s0->setXY(start.x, start.y);
    s0->setYaw(wrap_angle(start.theta));
    s1->setXY(goal.x, goal.y);
    s1->setYaw(wrap_angle(goal.theta));
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(s0, s1, 1e-6);
    return solve(
        si, pdef, seed,
        [&](const ob::State* st) {
          const auto* s = st->as<ob::SE2StateSpace::StateType>();
          return std::vector<double>{s->getX(), s->getY(), s->getYaw()};
        },
        what, MotionPath::Kind::Base, start);
  }

  MotionVerdict plan_arm(const Pose2& base, const Point2& target, const std::string& target_name, DoorMask closed) {
    const auto& robot = geometry.scene().robot;
    const auto& arm = robot.arm;
    if (!robot.has_arm) return verdict(MotionStatus::Infeasible, "the robot has no arm");
    World& w = geometry.world(closed);
    std::vector<Point2> rest = arm_points(arm, base, arm.rest);
    if (geometry.arm_hits(rest, w.arm_blocked))
      return verdict(MotionStatus::Infeasible,
                     fmt::format("the arm's rest pose collides with {}", geometry.arm_collision(rest, w)));
    double reach = 0, longest = 0;
    for (double l : arm.links) {
      reach += l;
      longest = std::max(longest, l);
    }
    const Point2 shoulder = rest.front();
    const double d = std::hypot(target.x - shoulder.x, target.y - shoulder.y);
    if (d > reach + options.reach_tolerance)
      return verdict(MotionStatus::Infeasible,
                     fmt::format("{} at {} is {:.2f} m from the arm's shoulder; the arm reaches {:.2f} m", target_name,
                                 fmt_point(target), d, reach));
    const double inner = std::max(0.0, 2 * longest - reach);
    if (d + options.reach_tolerance < inner)
      return verdict(
          MotionStatus::Infeasible,
          fmt::format("{} at {} is {:.2f} m from the arm's shoulder, closer than the arm can fold ({:.2f} m)",
                      target_name, fmt_point(target), d, inner));

    const std::size_t n = arm.links.size();
    auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(n));
    ob::RealVectorBounds rb(static_cast<unsigned>(n));
    for (std::size_t i = 0; i < n; ++i) {
      rb.setLow(static_cast<unsigned>(i), arm.limits[i].first);
      rb.setHigh(static_cast<unsigned>(i), arm.limits[i].second);
    }
    space->setBounds(rb);
    const std::uint32_t seed = options.seed;
    space->setStateSamplerAllocator(
        [seed](const ob::StateSpace* s) { return std::make_shared<SeededRealVectorSampler>(s, seed); });
    auto si = std::make_shared<ob::SpaceInformation>(space);
    auto values = [n](const ob::State* st) {
      const auto* s = st->as<ob::RealVectorStateSpace::StateType>();
      return std::vector<double>(s->values, s->values + n);
    };
    si->setStateValidityChecker([this, &w, &arm, base, values](const ob::State* st) {
      return budgeted([&] { return !geometry.arm_hits(arm_points(arm, base, values(st)), w.arm_blocked); });
    });
    const std::string what = fmt::format("arm path to {} at {}", target_name, fmt_point(target));
    // About 1 cm of end-effector travel between checks.
    const double step = 0.01 / std::max(reach, 0.1);
    auto fraction = resolution_fraction(step, si->getMaximumExtent());
    if (!fraction) return too_large(what, step, si->getMaximumExtent(), "rad");
    si->setStateValidityCheckingResolution(*fraction);
    si->setup();
    ob::ScopedState<ob::RealVectorStateSpace> s0(space);
    for (std::size_t i = 0; i < n; ++i) s0[static_cast<unsigned>(i)] = arm.rest[i];
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->addStartState(s0);
    pdef->setGoal(std::make_shared<ReachGoal>(si, arm, base, target, options.reach_tolerance, seed));
    return solve(si, pdef, seed, values, what, MotionPath::Kind::Arm, base);
  }

  static MotionVerdict too_large(const std::string& what, double step, double extent, const char* unit) {
    return verdict(MotionStatus::Unknown,
                   fmt::format("{} not searched: crossing the space ({:.3g} {}) with a check every {:.3g} {} takes "
                               "{:.3g} validity checks, more than the {:g} a motion may take",
                               what, extent, unit, step, unit, extent / step, max_checks_across));
  }

  template <class Values>
  MotionVerdict solve(const ob::SpaceInformationPtr& si, const ob::ProblemDefinitionPtr& pdef, std::uint32_t seed,
                      Values values, const std::string& what, MotionPath::Kind kind, const Pose2& base) {
    start_budget();
    auto planner = std::make_shared<SeededRRTConnect>(si, seed);
    planner->setProblemDefinition(pdef);
    planner->setup();
    ob::PlannerStatus status = planner->solve(termination());
    if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution())
      return verdict(MotionStatus::Unknown,
                     fmt::format("no {} found within the budget ({}, {} states checked); it may exist", what,
                                 budget_text(), checks));
    auto path = *pdef->getSolutionPath()->as<og::PathGeometric>();
    // The shortcut has a budget of its own; when it runs out, the rest of the path keeps the planner's waypoints.
    start_budget();
    shortcut(si, path);
    auto out = std::make_shared<MotionPath>();
    out->kind = kind;
    out->base = base;
    for (const ob::State* st : path.getStates()) out->waypoints.push_back(values(st));
    MotionVerdict v = verdict(MotionStatus::Feasible, fmt::format("{} ({} waypoints)", what, out->waypoints.size()));
    v.path = std::move(out);
    return v;
  }
};

MotionPlanner::MotionPlanner(const domain::Scene& scene, const MotionOptions& options) {
  static std::once_flag once;
  const std::uint32_t seed = options.seed;
  // The global seed must be set before OMPL makes its first generator; the samplers above reseed per query anyway.
  std::call_once(once, [seed] { ompl::RNG::setSeed(seed); });
  ompl::msg::setLogLevel(options.verbose ? ompl::msg::LOG_INFO : ompl::msg::LOG_NONE);
  m_impl = std::make_unique<Impl>(scene, options);
}

MotionPlanner::~MotionPlanner() = default;

namespace {

// No exception of OMPL or Boost.Geometry leaves a query: what they cannot do is a verdict of Unknown, which proves
// nothing either way (an input they reject, a number they cannot convert). Allocation failures still propagate.
template <class Query>
MotionVerdict guarded(const std::string& geometry_error, const std::string& what, Query query) {
  auto unknown = [&](const std::string& why) {
    return verdict(MotionStatus::Unknown, fmt::format("{} not searched: {}", what, why));
  };
  if (!geometry_error.empty()) return unknown(geometry_error);
  try {
    return query();
  } catch (const ompl::Exception& e) {
    return unknown(std::string("OMPL: ") + e.what());
  } catch (const bg::exception& e) {
    return unknown(std::string("Boost.Geometry: ") + e.what());
  } catch (const boost::numeric::bad_numeric_cast& e) {
    return unknown(std::string("Boost.Geometry: ") + e.what());
  }
}

}  // namespace

MotionVerdict MotionPlanner::plan_base(const Pose2& start, const Pose2& goal, const std::string& goal_name,
                                       DoorMask closed) {
  return guarded(m_impl->geometry.error(), fmt::format("base path to {}", goal_name),
                 [&] { return m_impl->plan_base(start, goal, goal_name, closed); });
}

MotionVerdict MotionPlanner::plan_arm(const Pose2& base, const Point2& target, const std::string& target_name,
                                      DoorMask closed) {
  return guarded(m_impl->geometry.error(), fmt::format("arm path to {}", target_name),
                 [&] { return m_impl->plan_arm(base, target, target_name, closed); });
}

std::string MotionPlanner::place_name(const Point2& p) const {
  if (m_impl->geometry.error().empty()) {
    try {
      return m_impl->geometry.place_name(p);
    } catch (const bg::exception&) {
    } catch (const boost::numeric::bad_numeric_cast&) {
    }
  }
  return fmt_point(p);
}

}  // namespace t2r::engine::motion_detail
