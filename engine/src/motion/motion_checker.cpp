// The symbolic side of motion checks: the scene's bindings resolved against a grounded task, the geometric state
// derived from a symbolic State, and the verdict cache.
#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <numeric>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <fmt/format.h>

#include "motion_planner.hpp"
#include "t2r/engine/motion/feasibility.hpp"

namespace t2r::engine {

const char* to_string(MotionStatus s) {
  switch (s) {
    case MotionStatus::Feasible: return "feasible";
    case MotionStatus::Infeasible: return "infeasible";
    case MotionStatus::Unknown: return "unknown";
  }
  return "unknown";
}

namespace {

using domain::GroundAtom;
using domain::Point2;
using domain::Pose2;
using domain::PredicateId;
using motion_detail::DoorMask;

// A ground atom the geometry depends on: static ones are decided once, fluent ones are read from the state.
struct Watched {
  GroundAtom atom;
  AtomId id;                  // fluent: its bit; none(): static or unreachable
  bool static_value = false;  // when id is none()
};

struct CacheKey {
  std::vector<std::uint64_t> words;  // the action, then the bits of the watched atoms
  friend bool operator==(const CacheKey&, const CacheKey&) = default;
};
struct CacheKeyHash {
  std::size_t operator()(const CacheKey& k) const noexcept {
    std::size_t h = 0xcbf29ce484222325ull;
    for (auto w : k.words) h = (h ^ w) * 0x100000001b3ull + (h >> 31);
    return h;
  }
};

class MotionChecker final : public FeasibilityChecker {
 public:
  MotionChecker(const domain::Scene& scene, const GroundedTask& task, MotionOptions options)
      : m_scene(scene), m_task(&task), m_options(options), m_planner(scene, options) {
    const auto& t = task.task();
    const auto& d = task.domain();
    m_scene_object.assign(t.objects().size(), npos);
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
      ObjectId o = t.find_object(scene.objects[i].name);
      if (o.valid() && m_scene_object[o.index()] == npos) m_scene_object[o.index()] = i;
    }
    for (const auto& b : scene.bindings.navigation) bind_operation(d, b, Kind::Navigation);
    for (const auto& b : scene.bindings.arm) bind_operation(d, b, Kind::Arm);

    // A door whose predicate or objects are unknown has no atom that could open it: it stays closed.
    for (const auto& door : scene.doors) {
      std::optional<Watched> w;
      PredicateId p = d.find_predicate(door.open_predicate);
      GroundAtom atom{p, {}};
      bool ok = p.valid() && d.predicate(p).params.size() == door.open_args.size();
      for (const auto& name : door.open_args) {
        ObjectId o = t.find_object(name);
        ok = ok && o.valid();
        atom.args.push_back(o);
      }
      if (ok) w = watch(atom);
      m_doors.push_back(w);
    }

    PredicateId at = scene.bindings.robot_at.empty() ? PredicateId::none() : d.find_predicate(scene.bindings.robot_at);
    if (at.valid() && d.predicate(at).params.size() == 1) {
      for (std::size_t o = 0; o < m_scene_object.size(); ++o) {
        if (m_scene_object[o] != npos)
          m_robot_at.push_back({watch(GroundAtom{at, {ObjectId{static_cast<std::uint32_t>(o)}}}), o});
      }
    }
    m_placed_in = scene.bindings.placed_in.empty() ? PredicateId::none() : d.find_predicate(scene.bindings.placed_in);
    if (m_placed_in.valid() && d.predicate(m_placed_in).params.size() != 2) m_placed_in = PredicateId::none();
  }

  MotionVerdict check(const GroundedTask& task, const State& state, ActionId action) override {
    assert(task.task_ptr() == m_task->task_ptr());
    (void)task;
    const GroundAction& a = m_task->action(action);
    auto op = m_operations.find(a.schema);
    if (op == m_operations.end() || op->second.argument >= a.args.size()) {
      static const std::shared_ptr<const MotionPath> none = std::make_shared<const MotionPath>();
      MotionVerdict v;
      v.reason = "no motion needed";
      v.path = none;
      return v;
    }
    ++m_stats.queries;
    const ObjectId subject = a.args[op->second.argument];
    CacheKey key = make_key(state, action, op->second.kind, subject);
    if (m_options.cache) {
      auto it = m_cache.find(key);
      if (it != m_cache.end()) {
        ++m_stats.cache_hits;
        MotionVerdict v = it->second;
        v.cached = true;
        return v;
      }
    }
    auto t0 = std::chrono::steady_clock::now();
    MotionVerdict v = op->second.kind == Kind::Navigation ? navigate(state, subject) : reach(state, subject);
    v.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    v.motion = true;
    if (v.status == MotionStatus::Feasible && !v.path) v.path = std::make_shared<MotionPath>();
    m_stats.planning_ms += v.time_ms;
    switch (v.status) {
      case MotionStatus::Feasible: ++m_stats.feasible; break;
      case MotionStatus::Infeasible: ++m_stats.infeasible; break;
      case MotionStatus::Unknown: ++m_stats.unknown; break;
    }
    if (m_options.cache) m_cache.emplace(std::move(key), v);
    return v;
  }

  MotionStats stats() const override { return m_stats; }

 private:
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  enum class Kind { Navigation, Arm };
  struct Operation {
    Kind kind;
    std::size_t argument;
  };
  struct RobotAt {
    Watched atom;
    std::size_t object;  // ObjectId index
  };

  void bind_operation(const domain::Domain& d, const domain::OperationBinding& b, Kind kind) {
    SchemaId s = d.find_schema(b.operation);
    if (s.valid()) m_operations.emplace(s, Operation{kind, b.argument});
  }

  Watched watch(const GroundAtom& atom) const {
    Watched w{atom, AtomId::none(), false};
    if (m_task->is_static_predicate(atom.predicate))
      w.static_value = m_task->is_static_fact(atom);
    else
      w.id = m_task->find_atom(atom);
    return w;
  }

  bool holds(const Watched& w, const State& s) const { return w.id.valid() ? s.test(w.id) : w.static_value; }

  // The atoms `in(x, r)` for every r the scene places, computed once per object.
  const std::vector<std::pair<Watched, std::size_t>>& placements(ObjectId x) {
    auto it = m_placements.find(x);
    if (it != m_placements.end()) return it->second;
    std::vector<std::pair<Watched, std::size_t>> list;
    if (m_placed_in.valid()) {
      for (std::size_t r = 0; r < m_scene_object.size(); ++r) {
        if (m_scene_object[r] == npos || r == x.index()) continue;
        Watched w = watch(GroundAtom{m_placed_in, {x, ObjectId{static_cast<std::uint32_t>(r)}}});
        if (w.id.valid() || w.static_value) list.emplace_back(w, r);
      }
    }
    return m_placements.emplace(x, std::move(list)).first->second;
  }

  CacheKey make_key(const State& s, ActionId action, Kind kind, ObjectId subject) {
    CacheKey k;
    k.words.push_back(action.value);
    std::uint64_t word = 0;
    unsigned bit = 0;
    auto push = [&](const Watched& w) {
      if (!w.id.valid()) return;
      if (s.test(w.id)) word |= std::uint64_t{1} << bit;
      if (++bit == 64) {
        k.words.push_back(word);
        word = 0;
        bit = 0;
      }
    };
    for (const auto& r : m_robot_at) push(r.atom);
    for (const auto& d : m_doors) {
      if (d) push(*d);
    }
    if (kind == Kind::Arm) {
      for (const auto& [w, r] : placements(subject)) push(w);
    }
    k.words.push_back(word);
    return k;
  }

  DoorMask closed_doors(const State& s) const {
    DoorMask m = 0;
    for (std::size_t i = 0; i < m_doors.size() && i < motion_detail::max_doors; ++i) {
      if (!m_doors[i] || holds(*m_doors[i], s) == m_scene.doors[i].open_negated) m |= DoorMask{1} << i;
    }
    return m;
  }

  // One pose the base may stand at in a state.
  struct BaseAt {
    Pose2 pose;
    std::size_t object = npos;  // the scene object whose interaction pose it is; npos: the robot's start pose
    std::size_t index = 0;      // which of the object's interaction poses
    std::string label;          // for reasons: "Table", "Door1's pose in Hall at (6.00, 2.50)", "its start pose"
  };

  // Where the base may stand: at an interaction pose of the first object the robot is at, else at its start. When
  // that object has several poses the state does not say at which one the base stands (GoTo went to whichever it
  // could reach), so the callers require an action to be feasible from each of them.
  std::vector<BaseAt> base_poses(const State& s) const {
    for (const auto& r : m_robot_at) {
      const std::size_t idx = m_scene_object[r.object];
      const auto& obj = m_scene.objects[idx];
      if (!holds(r.atom, s) || !obj.has_interaction()) continue;
      std::vector<BaseAt> out;
      for (std::size_t i = 0; i < obj.interactions.size(); ++i) {
        const Pose2& p = obj.interactions[i].pose;
        out.push_back({p, idx, i,
                       obj.interactions.size() == 1 ? obj.name
                                                    : fmt::format("{}'s pose in {} at ({:.2f}, {:.2f})", obj.name,
                                                                  m_planner.place_name(p.point()), p.x, p.y)});
      }
      return out;
    }
    return {BaseAt{m_scene.robot.start, npos, 0, "its start pose"}};
  }

  // Says, after an infeasible reason, where the base stood; with several candidate poses, which one failed.
  std::string standing(const BaseAt& at, std::size_t candidates) const {
    if (candidates <= 1) return fmt::format(" (the base stands at {})", at.label);
    return fmt::format(" (the base may stand at {}, one of its {} interaction poses)", at.label, candidates);
  }

  const std::string& name_of(ObjectId o) const { return m_task->task().object(o).name; }

  MotionVerdict infeasible(std::string reason) const {
    MotionVerdict v;
    v.status = MotionStatus::Infeasible;
    v.reason = std::move(reason);
    return v;
  }

  // Feasible when from every pose the base may stand at, some interaction pose of `dest` can be reached.
  MotionVerdict navigate(const State& s, ObjectId dest) {
    if (m_scene.robot.kind == domain::RobotModel::Kind::Fixed)
      return infeasible("the robot is a fixed arm; its base cannot move");
    std::size_t idx = m_scene_object[dest.index()];
    if (idx == npos) return infeasible(fmt::format("{} has no place in the scene", name_of(dest)));
    const auto& obj = m_scene.objects[idx];
    if (!obj.has_interaction())
      return infeasible(fmt::format("{} has no interaction pose in the scene, so the base cannot go to it", obj.name));
    const DoorMask closed = closed_doors(s);
    return from_every(base_poses(s), false, [&](const BaseAt& from) { return go_to(from.pose, obj, closed); });
  }

  // A base path from `start` to whichever interaction pose of `obj` it can reach, trying the nearest first.
  MotionVerdict go_to(const Pose2& start, const domain::SceneObject& obj, DoorMask closed) {
    const auto& poses = obj.interactions;
    if (poses.size() == 1) return m_planner.plan_base(start, poses[0].pose, obj.name, closed);
    std::vector<std::size_t> order(poses.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    auto distance = [&](std::size_t i) { return std::hypot(poses[i].pose.x - start.x, poses[i].pose.y - start.y); };
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return distance(a) < distance(b); });
    std::vector<std::string> reasons(poses.size());
    std::optional<MotionVerdict> unknown;
    for (std::size_t i : order) {
      MotionVerdict v = m_planner.plan_base(start, poses[i].pose, obj.name, closed);
      if (v.status == MotionStatus::Feasible) return v;
      if (v.status == MotionStatus::Unknown && !unknown) unknown = v;
      reasons[i] = std::move(v.reason);
    }
    if (unknown) return *unknown;
    std::string all;
    for (const auto& r : reasons) all += (all.empty() ? "" : "; ") + r;
    return infeasible(
        fmt::format("none of the {} interaction poses of {} can be reached: {}", poses.size(), obj.name, all));
  }

  // Feasible when from every pose the base may stand at, the arm reaches the target. From an interaction pose of
  // the target (or of the receptacle holding it) the arm reaches for that pose's reach point.
  MotionVerdict reach(const State& s, ObjectId target) {
    const std::size_t idx = m_scene_object[target.index()];
    std::size_t owner = idx;  // the scene object whose reach points apply; npos: `fixed` is the target's place
    Point2 fixed;
    std::string label = name_of(target);
    bool placed = false;
    for (const auto& [w, r] : placements(target)) {
      if (holds(w, s)) {
        const std::size_t holder = m_scene_object[r];
        if (m_scene.objects[holder].surface && idx != npos) {
          owner = npos;
          fixed = m_scene.objects[idx].position;
        } else {
          owner = holder;
        }
        label = fmt::format("{} (in {})", name_of(target), name_of(ObjectId{static_cast<std::uint32_t>(r)}));
        placed = true;
        break;
      }
    }
    if (!placed && idx == npos) return infeasible(fmt::format("{} has no place in the scene", name_of(target)));
    const DoorMask closed = closed_doors(s);
    const bool mobile = m_scene.robot.kind == domain::RobotModel::Kind::Mobile;
    return from_every(base_poses(s), mobile, [&](const BaseAt& base) {
      Point2 where = fixed;
      if (owner != npos) {
        const auto& o = m_scene.objects[owner];
        where = base.object == owner ? o.reach_from(base.index) : o.position;
      }
      return m_planner.plan_arm(base.pose, where, label, closed);
    });
  }

  // An action that must be feasible from each pose the base may stand at: the first infeasible verdict (saying where
  // the base stood when there are several poses, or always with `say_where`), else the first unknown one, else the
  // first feasible one with all of them in from_each.
  template <class Check>
  MotionVerdict from_every(const std::vector<BaseAt>& bases, bool say_where, Check check) {
    std::vector<MotionVerdict> feasible;
    std::optional<MotionVerdict> unknown;
    for (const auto& base : bases) {
      MotionVerdict v = check(base);
      if (v.status == MotionStatus::Infeasible) {
        if (say_where || bases.size() > 1) v.reason += standing(base, bases.size());
        return v;
      }
      if (v.status == MotionStatus::Unknown) {
        if (!unknown) unknown = std::move(v);
      } else {
        feasible.push_back(std::move(v));
      }
    }
    if (unknown) return *unknown;
    if (feasible.size() == 1) return std::move(feasible.front());
    MotionVerdict v = feasible.front();
    v.reason += fmt::format("; feasible from each of {}'s {} interaction poses", m_scene.objects[bases[0].object].name,
                            bases.size());
    v.from_each = std::move(feasible);
    return v;
  }

  domain::Scene m_scene;
  const GroundedTask* m_task;
  MotionOptions m_options;
  motion_detail::MotionPlanner m_planner;
  std::vector<std::size_t> m_scene_object;  // ObjectId index -> scene object index, or npos
  std::unordered_map<SchemaId, Operation> m_operations;
  std::vector<std::optional<Watched>> m_doors;
  std::vector<RobotAt> m_robot_at;
  PredicateId m_placed_in;
  std::unordered_map<ObjectId, std::vector<std::pair<Watched, std::size_t>>> m_placements;
  std::unordered_map<CacheKey, MotionVerdict, CacheKeyHash> m_cache;
  MotionStats m_stats;
};

}  // namespace

std::unique_ptr<FeasibilityChecker> make_motion_checker(const domain::Scene& scene, const GroundedTask& task,
                                                        MotionOptions options) {
  return std::make_unique<MotionChecker>(scene, task, options);
}

bool passes(MotionStatus status, UnknownPolicy unknown) {
  return status == MotionStatus::Feasible || (status == MotionStatus::Unknown && unknown == UnknownPolicy::Allow);
}

std::function<bool(const State&, ActionId)> make_action_filter(FeasibilityChecker& checker, const GroundedTask& task,
                                                               UnknownPolicy unknown) {
  return [&checker, &task, unknown](const State& s, ActionId a) {
    return passes(checker.check(task, s, a).status, unknown);
  };
}

StepCheckResult step_check_result(const MotionVerdict& v, bool prefixed) {
  using S = StepCheckResult::Status;
  switch (v.status) {
    case MotionStatus::Feasible: return {S::Ok, prefixed ? std::string() : v.reason};
    case MotionStatus::Infeasible: return {S::Failed, prefixed ? "motion infeasible: " + v.reason : v.reason};
    case MotionStatus::Unknown: return {S::Unknown, prefixed ? "motion undecided: " + v.reason : v.reason};
  }
  return {};
}

StepCheck make_step_check(FeasibilityChecker& checker, const GroundedTask& task, bool prefixed) {
  return [&checker, &task, prefixed](const State& s, ActionId a) {
    return step_check_result(checker.check(task, s, a), prefixed);
  };
}

std::function<bool(const State&, ActionId)> action_filter_of(StepCheck check) {
  if (!check) return {};
  return [check = std::move(check)](const State& s, ActionId a) {
    return check(s, a).status != StepCheckResult::Status::Failed;
  };
}

}  // namespace t2r::engine
