#include <catch2/catch.hpp>

#include "t2r/engine/grounding.hpp"
#include "t2r_test/models.hpp"

using namespace t2r::engine;
using t2r::domain::ObjectId;

TEST_CASE("gripper grounds to the expected atoms and actions") {
  auto task = t2r_test::gripper_task(4);
  auto g = ground(task);
  REQUIRE(g.ok());
  // at-robby: 2, at: 4 balls x 2 rooms, free: 2, carry: 4 x 2
  CHECK(g->num_atoms() == 2 + 8 + 2 + 8);
  // move: 2 (from != to), pick: 4*2*2, drop: 4*2*2
  CHECK(g->num_actions() == 2 + 16 + 16);
  CHECK(g->initial_state().count() == 1 + 4 + 2);
  CHECK(g->goal_pos().size() == 4);
  CHECK_FALSE(g->is_goal(g->initial_state()));
}

TEST_CASE("the successor function applies deletes before adds") {
  auto task = t2r_test::gripper_task(2);
  auto g = ground(task).value();
  const auto& d = task->domain();
  SchemaId pick = d.find_schema("pick");
  ObjectId ball1 = task->find_object("Ball1"), a = task->find_object("A"), left = task->find_object("Left");
  ActionId act = g.find_action(pick, {ball1, a, left});
  REQUIRE(act.valid());
  State s = g.initial_state();
  REQUIRE(g.is_applicable(act, s));
  State t = g.successor(s, act);
  CHECK(g.holds({d.find_predicate("carry"), {ball1, left}}, t));
  CHECK_FALSE(g.holds({d.find_predicate("at"), {ball1, a}}, t));
  CHECK_FALSE(g.holds({d.find_predicate("free"), {left}}, t));
  CHECK_FALSE(g.is_applicable(act, t));
  CHECK(g.applicable_actions(s).size() == 1 + 2 * 2);  // move A->B, pick ball1/ball2 with either gripper
}

TEST_CASE("a plan reaches the goal only if every step applies and the goal holds at the end") {
  auto task = t2r_test::gripper_task(1);
  auto g = ground(task).value();
  const auto& d = task->domain();
  ObjectId ball = task->find_object("Ball1"), a = task->find_object("A"), b = task->find_object("B"),
           left = task->find_object("Left");
  const ActionId pick = g.find_action(d.find_schema("pick"), {ball, a, left});
  const ActionId move = g.find_action(d.find_schema("move"), {a, b});
  const ActionId drop = g.find_action(d.find_schema("drop"), {ball, b, left});
  REQUIRE((pick.valid() && move.valid() && drop.valid()));
  CHECK(g.reaches_goal(g.initial_state(), {pick, move, drop}));
  CHECK_FALSE(g.reaches_goal(g.initial_state(), {pick, move}));        // the goal does not hold yet
  CHECK_FALSE(g.reaches_goal(g.initial_state(), {move, pick, drop}));  // pick does not apply in room B
  CHECK_FALSE(g.reaches_goal(g.initial_state(), {}));
}

TEST_CASE("unreachable goals are reported as impossible") {
  auto d = t2r_test::gripper_domain();
  t2r::domain::TaskBuilder b(d, "t");
  ObjectId a = b.add_object("A", d->find_type("Room"));
  ObjectId ball = b.add_object("Ball1", d->find_type("Ball"));
  b.add_object("B", d->find_type("Room"));
  b.add_init({d->find_predicate("at"), {ball, a}});
  // no robot position and no gripper: nothing can move
  b.add_goal({false, {d->find_predicate("at"), {ball, b.find_object("B")}}});
  auto task = std::move(b).build().value();
  auto g = ground(task).value();
  CHECK(g.num_actions() == 0);
  REQUIRE(g.impossible_goals().size() == 1);
  CHECK_FALSE(g.is_goal(g.initial_state()));
}

TEST_CASE("may_change atoms become reachable") {
  auto d = t2r_test::gripper_domain();
  t2r::domain::TaskBuilder b(d, "t");
  ObjectId a = b.add_object("A", d->find_type("Room"));
  b.add_object("B", d->find_type("Room"));
  ObjectId left = b.add_object("Left", d->find_type("Gripper"));
  b.add_init({d->find_predicate("at-robby"), {a}});
  auto task = std::move(b).build().value();
  GroundingOptions opt;
  opt.may_change.push_back({d->find_predicate("free"), {left}});
  auto g = ground(task, opt).value();
  CHECK(g.find_atom({d->find_predicate("free"), {left}}).valid());
}
