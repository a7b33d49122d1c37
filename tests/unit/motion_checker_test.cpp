// Motion feasibility on the shipped Walk-Place and tabletop scenes: verdicts, reasons, budget, determinism, cache.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <string>

#include <fmt/format.h>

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

namespace {

World walkplace_from_hall() {
  return load("tasks/domains/walkplace.t2r", "tasks/realworld/walk_place_hall_door_closed.task",
              "tasks/scenes/walkplace.json");
}

bool stays_in_hall(const engine::MotionPath& path) {
  for (const auto& w : path.waypoints) {
    if (w[0] < 5.2 + 0.3 - 1e-6) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("Door1 opens from the hall: GoTo(Door1), Open(Door1), then back to the table", "[motion][door]") {
  World w = walkplace_from_hall();
  auto checker = engine::make_motion_checker(w.scene, w.grounded, {});
  engine::State s = w.grounded.initial_state();
  REQUIRE(s.test(w.atom("near", {"Microwave"})));
  REQUIRE(s.test(w.atom("closed", {"Door1"})));
  // Nothing in the kitchen can be reached through the closed door ...
  auto table = checker->check(w.grounded, s, w.action("GoTo", {"Table"}));
  CHECK(table.status == MotionStatus::Infeasible);
  CHECK(table.reason == "no collision-free base path from Hall to Kitchen (Table): Door1 is closed");
  // ... but the door's hall-side pose can: the base stays in the hall.
  auto go = w.action("GoTo", {"Door1"});
  auto to_door = checker->check(w.grounded, s, go);
  REQUIRE(to_door.status == MotionStatus::Feasible);
  CHECK(to_door.reason == "base path from Hall to Hall (Door1) (2 waypoints)");
  REQUIRE(to_door.path->kind == engine::MotionPath::Kind::Base);
  CHECK(to_door.path->waypoints.back()[0] == Approx(6.0));
  CHECK(to_door.path->waypoints.back()[1] == Approx(2.5));
  CHECK(stays_in_hall(*to_door.path));

  REQUIRE(w.grounded.is_applicable(go, s));
  s = w.grounded.successor(s, go);
  auto open = w.action("Open", {"Door1"});
  auto opened = checker->check(w.grounded, s, open);
  INFO(opened.reason);
  REQUIRE(opened.status == MotionStatus::Feasible);
  CHECK(opened.path->kind == engine::MotionPath::Kind::Arm);

  REQUIRE(w.grounded.is_applicable(open, s));
  s = w.grounded.successor(s, open);
  auto back = checker->check(w.grounded, s, w.action("GoTo", {"Table"}));
  INFO(back.reason);
  REQUIRE(back.status == MotionStatus::Feasible);
  CHECK(back.path->waypoints.back()[0] == Approx(1.75));
  CHECK(back.path->waypoints.back()[1] == Approx(3.2));
}

TEST_CASE("GoTo(Door1) takes the interaction pose on the robot's side of the door", "[motion][door]") {
  World w = walkplace();
  auto checker = engine::make_motion_checker(w.scene, w.grounded, {});
  engine::State s = w.grounded.initial_state();  // at the start pose in the kitchen, Door1 closed
  auto v = checker->check(w.grounded, s, w.action("GoTo", {"Door1"}));
  REQUIRE(v.status == MotionStatus::Feasible);
  CHECK(v.reason == "base path from Kitchen to Kitchen (Door1) (2 waypoints)");
  CHECK(v.path->waypoints.back()[0] == Approx(4.2));
  // With the door open both poses are reachable; the nearer one is taken.
  s.reset(w.atom("closed", {"Door1"}));
  auto open = checker->check(w.grounded, s, w.action("GoTo", {"Door1"}));
  REQUIRE(open.status == MotionStatus::Feasible);
  CHECK(open.path->waypoints.back()[0] == Approx(4.2));
}

TEST_CASE("near(Door1) does not say on which side the robot stands, so leaving a closed door needs both sides",
          "[motion][door]") {
  World w = walkplace();
  auto checker = engine::make_motion_checker(w.scene, w.grounded, {});
  engine::State s = w.grounded.initial_state();
  s.set(w.atom("near", {"Door1"}));
  REQUIRE(s.test(w.atom("closed", {"Door1"})));
  auto table = checker->check(w.grounded, s, w.action("GoTo", {"Table"}));
  CHECK(table.status == MotionStatus::Infeasible);
  CHECK(table.reason ==
        "no collision-free base path from Hall to Kitchen (Table): Door1 is closed (the base may stand at Door1's pose "
        "in Hall at (6.00, 2.50), one of its 2 interaction poses)");
  auto microwave = checker->check(w.grounded, s, w.action("GoTo", {"Microwave"}));
  CHECK(microwave.status == MotionStatus::Infeasible);
  CHECK_THAT(microwave.reason, Catch::StartsWith("no collision-free base path from Kitchen to Hall (Microwave)") &&
                                   Catch::Contains("Door1's pose in Kitchen at (4.20, 2.50)"));
  // Opening it works from either side; then both rooms are reachable from both poses.
  auto open = w.action("Open", {"Door1"});
  REQUIRE(checker->check(w.grounded, s, open).status == MotionStatus::Feasible);
  s = w.grounded.successor(s, open);
  CHECK(checker->check(w.grounded, s, w.action("GoTo", {"Table"})).status == MotionStatus::Feasible);
  CHECK(checker->check(w.grounded, s, w.action("GoTo", {"Microwave"})).status == MotionStatus::Feasible);
}

TEST_CASE("from the hall the arm reaches for the door's hall-side reach point, not for its position",
          "[motion][door]") {
  World w = walkplace_from_hall();
  domain::Scene hall_only = w.scene;
  for (auto& o : hall_only.objects) {
    if (o.name == "Door1") o.interactions.erase(o.interactions.begin());
  }
  engine::State s = w.grounded.initial_state();
  s.reset(w.atom("near", {"Microwave"}));
  s.set(w.atom("near", {"Door1"}));
  auto open = w.action("Open", {"Door1"});
  {
    auto checker = engine::make_motion_checker(hall_only, w.grounded, {});
    auto v = checker->check(w.grounded, s, open);
    REQUIRE(v.status == MotionStatus::Feasible);
    CHECK(v.path->base == domain::Pose2{6.0, 2.5, 3.1416});
    auto tip = domain::arm_points(hall_only.robot.arm, v.path->base, v.path->waypoints.back()).back();
    CHECK(std::hypot(tip.x - 5.25, tip.y - 2.5) <= 0.02 + 1e-9);
  }
  // Without the reach point the arm would reach for the kitchen-side handle, through the closed leaf.
  for (auto& o : hall_only.objects) {
    if (o.name == "Door1") o.interactions.front().reach.reset();
  }
  auto checker = engine::make_motion_checker(hall_only, w.grounded, {});
  auto v = checker->check(w.grounded, s, open);
  CHECK(v.status == MotionStatus::Infeasible);
  CHECK(v.reason ==
        "Door1 at (4.95, 2.50) is 0.95 m from the arm's shoulder; the arm reaches 0.90 m (the base stands at Door1)");
}

TEST_CASE("GoTo to a place none of whose interaction poses is reachable names every pose", "[motion][door]") {
  World w = walkplace();
  for (auto& o : w.scene.objects) {
    if (o.name == "Door1") {
      o.interactions[0].pose = {1.75, 4.1, 0};  // on the kitchen table
      o.interactions[1].pose = {7.2, 0.5, 0};   // on the sofa
    }
  }
  auto checker = engine::make_motion_checker(w.scene, w.grounded, {});
  auto v = checker->check(w.grounded, w.grounded.initial_state(), w.action("GoTo", {"Door1"}));
  CHECK(v.status == MotionStatus::Infeasible);
  CHECK(v.reason ==
        "none of the 2 interaction poses of Door1 can be reached: the interaction pose of Door1 at (1.75, 4.10) "
        "collides with KitchenTable; the interaction pose of Door1 at (7.20, 0.50) collides with Sofa");
}

// The budget holds inside one long motion of the largest scene the reader allows. A Scene made in code is not held to
// the reader's range (E511), so the checker refuses to compute with numbers beyond it (Boost.Geometry would overflow
// on them), and nothing OMPL or Boost.Geometry throws leaves a query.
TEST_CASE("huge scenes give unknown within the budget, never an exception or a hang", "[motion][limits]") {
  using Clock = std::chrono::steady_clock;
  for (double e : {1e6, 1e7, 1e8, 1e12, 1e15, 5e40, 1e300}) {
    INFO("room of +-" << e);
    World w = walkplace();
    w.scene.rooms[0].polygon = {{-e, -e}, {5, -e}, {5, e}, {-e, e}};
    engine::State s = w.grounded.initial_state();
    s.reset(w.atom("closed", {"Door1"}));
    const auto began = Clock::now();
    auto checker = engine::make_motion_checker(w.scene, w.grounded, {});
    for (const char* target : {"Table", "Microwave", "Door1"}) {
      INFO("GoTo(" << target << ")");
      engine::MotionVerdict v;
      REQUIRE_NOTHROW(v = checker->check(w.grounded, s, w.action("GoTo", {target})));
      CHECK(v.status != MotionStatus::Infeasible);  // the door is open: every place can be reached
      CHECK_FALSE(v.reason.empty());
      if (e > 1e6)
        CHECK_THAT(v.reason,
                   Catch::EndsWith(fmt::format("not searched: room 'Kitchen' has the number {:g}, outside the "
                                               "±1000000 a scene may hold",
                                               -e)));
      else
        CHECK_THAT(v.reason, Catch::Contains("found within the budget (50 ms, "));
    }
    // Three queries of 50 ms each, and as much again for shortcuts; the margin is for loaded and sanitized runs.
    CHECK(std::chrono::duration<double>(Clock::now() - began).count() < 20);
  }
}

TEST_CASE("a start angle as large as a scene allows is a heading like any other", "[motion][limits]") {
  World w = walkplace();
  w.scene.robot.start.theta = -1e6;
  auto checker = engine::make_motion_checker(w.scene, w.grounded, {});
  engine::State s = w.grounded.initial_state();
  s.reset(w.atom("closed", {"Door1"}));
  auto v = checker->check(w.grounded, s, w.action("GoTo", {"Table"}));
  CHECK(v.status == MotionStatus::Feasible);
}

TEST_CASE("an arm whose joint space is too large to check at 1 cm is not searched", "[motion][limits]") {
  World w = load("tasks/domains/tabletop.t2r", "tasks/realworld/place1.task", "tasks/scenes/tabletop.json");
  auto& arm = w.scene.robot.arm;
  for (auto& l : arm.links) l = 1e6;
  for (auto& lim : arm.limits) lim = {-1e6, 1e6};
  auto checker = engine::make_motion_checker(w.scene, w.grounded, {});
  auto v = checker->check(w.grounded, w.grounded.initial_state(), w.action("Pick", {"Apple", "Table"}));
  CHECK(v.status == MotionStatus::Unknown);
  CHECK_THAT(v.reason, Catch::StartsWith("arm path to Apple (in Table) at (0.05, 0.40) not searched: crossing the "
                                         "space (3.46e+06 rad) with a check every 3.33e-09 rad takes 1.04e+15 "
                                         "validity checks, more than the 1e+09 a motion may take"));
}
