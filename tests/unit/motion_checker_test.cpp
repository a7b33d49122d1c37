// Motion feasibility on the shipped Walk-Place and tabletop scenes: verdicts, reasons, budget, determinism, cache.
#include <catch2/catch.hpp>

#include <string>

#include "t2r/engine/grounding.hpp"
#include "t2r/engine/motion/feasibility.hpp"
#include "t2r/translators/load.hpp"
#include "t2r/translators/scene_json.hpp"

namespace {

using namespace t2r;
using engine::MotionStatus;

std::string path(const std::string& rel) { return std::string(T2R_SOURCE_DIR) + "/" + rel; }

struct World {
  translators::LoadedProblem problem;
  domain::Scene scene;
  engine::GroundedTask grounded;

  domain::ObjectId obj(const char* n) const { return problem.task->find_object(n); }
  engine::ActionId action(const char* op, std::vector<const char*> args) const {
    std::vector<domain::ObjectId> ids;
    for (auto* a : args) ids.push_back(obj(a));
    return grounded.find_action(problem.domain->find_schema(op), ids);
  }
  engine::AtomId atom(const char* pred, std::vector<const char*> args) const {
    std::vector<domain::ObjectId> ids;
    for (auto* a : args) ids.push_back(obj(a));
    return grounded.find_atom(domain::GroundAtom{problem.domain->find_predicate(pred), ids});
  }
};

World load(const char* domain_file, const char* task_file, const char* scene_file) {
  auto p = translators::load_problem(path(domain_file), path(task_file));
  INFO(domain::render(p.diagnostics()));
  REQUIRE(p.ok());
  auto src = translators::read_source(path(scene_file));
  REQUIRE(src.ok());
  auto scene = translators::read_scene(src.value());
  INFO(domain::render(scene.diagnostics()));
  REQUIRE(scene.ok());
  auto diags = translators::check_scene(scene.value(), *p->task, src.value());
  INFO(domain::render(diags));
  REQUIRE(!diags.has_errors());
  engine::GroundingOptions go;
  go.may_change = p->task->interference_atoms();
  auto g = engine::ground(p->task, go);
  REQUIRE(g.ok());
  return World{p.value(), scene.value(), std::move(g.value())};
}

World walkplace() {
  return load("tasks/domains/walkplace.t2r", "tasks/realworld/walk_place_door_closed.task",
              "tasks/scenes/walkplace.json");
}

}  // namespace

TEST_CASE("a base query through a closed door is infeasible and names the door", "[motion]") {
  World w = walkplace();
  auto checker = engine::make_motion_checker(w.scene, w.grounded, {});
  auto go = w.action("GoTo", {"Microwave"});
  REQUIRE(go.valid());
  engine::State s = w.grounded.initial_state();
  REQUIRE(s.test(w.atom("closed", {"Door1"})));
  auto v = checker->check(w.grounded, s, go);
  CHECK(v.status == MotionStatus::Infeasible);
  CHECK(v.motion);
  CHECK(v.reason == "no collision-free base path from Kitchen to Hall (Microwave): Door1 is closed");
}

TEST_CASE("the same query with the door open is feasible and its path ends at the interaction pose", "[motion]") {
  World w = walkplace();
  auto checker = engine::make_motion_checker(w.scene, w.grounded, {});
  engine::State s = w.grounded.initial_state();
  s.reset(w.atom("closed", {"Door1"}));
  auto v = checker->check(w.grounded, s, w.action("GoTo", {"Microwave"}));
  REQUIRE(v.status == MotionStatus::Feasible);
  REQUIRE(v.path);
  CHECK(v.path->kind == engine::MotionPath::Kind::Base);
  REQUIRE(v.path->waypoints.size() >= 2);
  const auto& first = v.path->waypoints.front();
  const auto& last = v.path->waypoints.back();
  CHECK(first[0] == Approx(1.0));
  CHECK(first[1] == Approx(1.0));
  CHECK(last[0] == Approx(9.2));
  CHECK(last[1] == Approx(3.7));
  // The base crosses the wall (x = 5.1) through the doorway, with room for its radius on both sides.
  bool through_door = false;
  for (std::size_t i = 0; i + 1 < v.path->waypoints.size(); ++i) {
    const auto& a = v.path->waypoints[i];
    const auto& b = v.path->waypoints[i + 1];
    if ((a[0] - 5.1) * (b[0] - 5.1) <= 0) {
      double t = (5.1 - a[0]) / (b[0] - a[0]);
      double y = a[1] + t * (b[1] - a[1]);
      through_door = y > 2.0 + 0.3 - 1e-6 && y < 3.0 - 0.3 + 1e-6;
    }
  }
  CHECK(through_door);
}

TEST_CASE("the robot's base pose follows near(x), so a reachable target depends on where it stands", "[motion]") {
  World w = walkplace();
  auto checker = engine::make_motion_checker(w.scene, w.grounded, {});
  auto pick = w.action("Pick", {"Bread", "Table"});
  REQUIRE(pick.valid());
  engine::State s = w.grounded.initial_state();
  // At its start pose the table is out of the arm's reach.
  auto far = checker->check(w.grounded, s, pick);
  CHECK(far.status == MotionStatus::Infeasible);
  CHECK_THAT(far.reason, Catch::Contains("Bread (in Table)") && Catch::Contains("the arm reaches 0.90 m") &&
                             Catch::Contains("the base stands at its start pose"));
  s.set(w.atom("near", {"Table"}));
  auto near = checker->check(w.grounded, s, pick);
  REQUIRE(near.status == MotionStatus::Feasible);
  REQUIRE(near.path->kind == engine::MotionPath::Kind::Arm);
  auto tip = domain::arm_points(w.scene.robot.arm, near.path->base, near.path->waypoints.back()).back();
  CHECK(std::hypot(tip.x - 1.6, tip.y - 4.0) <= 0.02 + 1e-9);
}

TEST_CASE("a budget that runs out gives unknown, not infeasible", "[motion]") {
  World w = walkplace();
  engine::MotionOptions o;
  o.max_checks = 5;
  auto checker = engine::make_motion_checker(w.scene, w.grounded, o);
  engine::State s = w.grounded.initial_state();
  s.reset(w.atom("closed", {"Door1"}));
  auto v = checker->check(w.grounded, s, w.action("GoTo", {"Microwave"}));
  CHECK(v.status == MotionStatus::Unknown);
  CHECK_THAT(v.reason, Catch::StartsWith("no base path from Kitchen to Hall (Microwave) found within the budget"));
  // The closed door is still proven infeasible within that budget: the proof does not sample.
  auto closed = checker->check(w.grounded, w.grounded.initial_state(), w.action("GoTo", {"Microwave"}));
  CHECK(closed.status == MotionStatus::Infeasible);
}

TEST_CASE("same seed, same verdicts and paths; checkers do not depend on what ran before", "[motion]") {
  World w = walkplace();
  engine::State s = w.grounded.initial_state();
  s.reset(w.atom("closed", {"Door1"}));
  auto a = engine::make_motion_checker(w.scene, w.grounded, {});
  auto b = engine::make_motion_checker(w.scene, w.grounded, {});
  auto go = w.action("GoTo", {"Microwave"});
  auto va = a->check(w.grounded, s, go);
  // b answers another query first, then the same one.
  b->check(w.grounded, s, w.action("GoTo", {"Table"}));
  auto vb = b->check(w.grounded, s, go);
  REQUIRE(va.status == MotionStatus::Feasible);
  REQUIRE(vb.status == MotionStatus::Feasible);
  CHECK(va.path->waypoints == vb.path->waypoints);
  CHECK(va.reason == vb.reason);
}

TEST_CASE("verdicts are cached by the geometry-relevant atoms and the action", "[motion]") {
  World w = walkplace();
  auto checker = engine::make_motion_checker(w.scene, w.grounded, {});
  auto go = w.action("GoTo", {"Microwave"});
  engine::State s = w.grounded.initial_state();
  auto first = checker->check(w.grounded, s, go);
  CHECK_FALSE(first.cached);
  auto again = checker->check(w.grounded, s, go);
  CHECK(again.cached);
  CHECK(again.status == first.status);
  CHECK(again.reason == first.reason);
  // holding the bread changes nothing geometric for a base query: still a hit.
  engine::State holding = s;
  holding.set(w.atom("holding", {"Bread"}));
  holding.reset(w.atom("handempty", {}));
  CHECK(checker->check(w.grounded, holding, go).cached);
  // Opening the door does: a miss, and a different verdict.
  engine::State open = s;
  open.reset(w.atom("closed", {"Door1"}));
  auto v = checker->check(w.grounded, open, go);
  CHECK_FALSE(v.cached);
  CHECK(v.status == MotionStatus::Feasible);
  auto st = checker->stats();
  CHECK(st.queries == 4);
  CHECK(st.cache_hits == 2);
  CHECK(st.hit_rate() == Approx(0.5));
  CHECK(st.infeasible == 1);
  CHECK(st.feasible == 1);
  // Operations the scene does not bind need no motion and are not counted.
  auto tog = w.action("ToggleOff", {"Microwave"});
  if (tog.valid()) {
    auto none = checker->check(w.grounded, s, w.action("Close", {"Door1"}));
    CHECK(none.motion);  // Close is an arm operation in this scene
  }
}

TEST_CASE("the action filter drops infeasible actions and keeps unknown ones by default", "[motion]") {
  World w = walkplace();
  auto checker = engine::make_motion_checker(w.scene, w.grounded, {});
  auto filter = engine::make_action_filter(*checker, w.grounded);
  engine::State s = w.grounded.initial_state();
  CHECK_FALSE(filter(s, w.action("GoTo", {"Microwave"})));
  CHECK(filter(s, w.action("GoTo", {"Door1"})));
  CHECK(filter(s, w.action("GoTo", {"Table"})));

  engine::MotionOptions tiny;
  tiny.max_checks = 5;
  auto starved = engine::make_motion_checker(w.scene, w.grounded, tiny);
  engine::State open = s;
  open.reset(w.atom("closed", {"Door1"}));
  auto allow = engine::make_action_filter(*starved, w.grounded, engine::UnknownPolicy::Allow);
  auto reject = engine::make_action_filter(*starved, w.grounded, engine::UnknownPolicy::Reject);
  CHECK(allow(open, w.action("GoTo", {"Microwave"})));
  CHECK_FALSE(reject(open, w.action("GoTo", {"Microwave"})));
}

TEST_CASE("a tabletop arm reaches baskets in range and reports the ones out of reach", "[motion]") {
  World w = load("tasks/domains/tabletop.t2r", "tasks/realworld/place2.task", "tasks/scenes/tabletop.json");
  engine::State s = w.grounded.initial_state();
  {
    auto checker = engine::make_motion_checker(w.scene, w.grounded, {});
    auto v = checker->check(w.grounded, s, w.action("Pick", {"Apple", "Table"}));
    REQUIRE(v.status == MotionStatus::Feasible);
    auto tip = domain::arm_points(w.scene.robot.arm, v.path->base, v.path->waypoints.back()).back();
    CHECK(std::hypot(tip.x - 0.05, tip.y - 0.4) <= 0.02 + 1e-9);
    auto put = w.action("Put", {"Lemon", "PinkBasket"});
    REQUIRE(put.valid());
    CHECK(checker->check(w.grounded, s, put).status == MotionStatus::Feasible);
  }
  for (auto& o : w.scene.objects) {
    if (o.name == "RedBasket") o.position = {1.2, 0.9};
  }
  auto checker = engine::make_motion_checker(w.scene, w.grounded, {});
  auto v = checker->check(w.grounded, s, w.action("Put", {"Apple", "RedBasket"}));
  CHECK(v.status == MotionStatus::Infeasible);
  CHECK(v.reason == "RedBasket at (1.20, 0.90) is 1.50 m from the arm's shoulder; the arm reaches 1.10 m");
}
