#include <string>

#include <fmt/format.h>
#include <catch2/catch.hpp>

#include "t2r/engine/grounding.hpp"
#include "t2r/engine/search/search.hpp"
#include "t2r/translators/load.hpp"
#include "t2r_test/action_names.hpp"
#include "t2r_test/models.hpp"
#include "t2r_test/temp_dir.hpp"

using namespace t2r::engine;
using namespace t2r::engine::search;

using t2r_test::action_named;
using t2r_test::action_names;
using t2r_test::actions_named;

namespace {

// Four places in a line: a step to the next one costs 1, a jump anywhere costs `jump_cost`.
GroundedTask line_task(int jump_cost) {
  static const t2r_test::TempDir dir("shorten");
  const std::string domain = dir.write(fmt::format("line-{}.pddl", jump_cost), fmt::format(R"((define (domain line)
  (:requirements :strips :typing :action-costs)
  (:types place)
  (:predicates (at ?p - place) (adj ?a ?b - place))
  (:functions (total-cost) - number)
  (:action step :parameters (?a ?b - place) :precondition (and (at ?a) (adj ?a ?b))
    :effect (and (not (at ?a)) (at ?b) (increase (total-cost) 1)))
  (:action jump :parameters (?a ?b - place) :precondition (at ?a)
    :effect (and (not (at ?a)) (at ?b) (increase (total-cost) {}))))
)",
                                                                                           jump_cost));
  const std::string problem = dir.write("line-p.pddl", R"((define (problem line4) (:domain line)
  (:objects p0 p1 p2 p3 - place)
  (:init (at p0) (adj p0 p1) (adj p1 p2) (adj p2 p3) (= (total-cost) 0))
  (:goal (at p3))
  (:metric minimize (total-cost)))
)");
  auto loaded = t2r::translators::load_problem(domain, problem);
  REQUIRE(loaded);
  return ground(loaded->task).value();
}

}  // namespace

TEST_CASE("shortening cuts loops and takes one-action shortcuts, ending where the plan ends") {
  auto g = ground(t2r_test::gripper_task(2)).value();
  SECTION("a loop") {
    auto plan = actions_named(g, {"pick(Ball1, A, Left)", "drop(Ball1, A, Left)", "move(A, B)", "move(B, A)",
                                  "pick(Ball1, A, Left)", "move(A, B)", "drop(Ball1, B, Left)"});
    CHECK(action_names(g, shorten_plan(g, g.initial_state(), plan)) ==
          std::vector<std::string>{"pick(Ball1, A, Left)", "move(A, B)", "drop(Ball1, B, Left)"});
  }
  SECTION("a detour one action skips") {
    // Picking Ball1 and putting it back down only to pick Ball2: one pick reaches the same state.
    auto plan = actions_named(g, {"pick(Ball1, A, Left)", "pick(Ball2, A, Right)", "drop(Ball1, A, Left)"});
    CHECK(action_names(g, shorten_plan(g, g.initial_state(), plan)) ==
          std::vector<std::string>{"pick(Ball2, A, Right)"});
  }
  SECTION("an action the filter refuses is not used") {
    auto plan = actions_named(g, {"pick(Ball1, A, Left)", "pick(Ball2, A, Right)", "drop(Ball1, A, Left)"});
    const ActionId refused = action_named(g, "pick(Ball2, A, Right)");
    auto shorter = shorten_plan(g, g.initial_state(), plan,
                                [&](const State& s, ActionId a) { return !(a == refused && s == g.initial_state()); });
    CHECK(shorter == plan);
  }
  SECTION("a plan that does not execute is returned as it is") {
    auto plan = actions_named(g, {"move(A, B)", "pick(Ball1, A, Left)"});
    CHECK(shorten_plan(g, g.initial_state(), plan) == plan);
  }
}

TEST_CASE("shortening drops actions the rest of the plan does not need") {
  // Only Ball1 has to reach room B; picking Ball2 on the way is no loop and no one-action detour, just not needed.
  auto d = t2r_test::gripper_domain();
  t2r::domain::TaskBuilder b(d, "one-ball-goal");
  auto a = b.add_object("A", d->find_type("Room"));
  auto room_b = b.add_object("B", d->find_type("Room"));
  b.add_object("Left", d->find_type("Gripper"));
  b.add_object("Right", d->find_type("Gripper"));
  b.add_init({d->find_predicate("at-robby"), {a}});
  b.add_init({d->find_predicate("free"), {b.find_object("Left")}});
  b.add_init({d->find_predicate("free"), {b.find_object("Right")}});
  for (const char* ball : {"Ball1", "Ball2"})
    b.add_init({d->find_predicate("at"), {b.add_object(ball, d->find_type("Ball")), a}});
  b.add_goal({false, {d->find_predicate("at"), {b.find_object("Ball1"), room_b}}});
  auto g = ground(std::move(b).build().value()).value();
  auto plan = actions_named(g, {"pick(Ball2, A, Right)", "pick(Ball1, A, Left)", "move(A, B)", "drop(Ball1, B, Left)"});
  REQUIRE(g.reaches_goal(g.initial_state(), plan));
  CHECK(action_names(g, shorten_plan(g, g.initial_state(), plan)) ==
        std::vector<std::string>{"pick(Ball1, A, Left)", "move(A, B)", "drop(Ball1, B, Left)"});
  // A filter that refuses picking Ball1 while the right gripper is free keeps the plan as it is.
  const ActionId pick1 = action_named(g, "pick(Ball1, A, Left)");
  const auto right_free = g.find_atom({d->find_predicate("free"), {g.task().find_object("Right")}});
  auto kept = shorten_plan(g, g.initial_state(), plan,
                           [&](const State& s, ActionId act) { return !(act == pick1 && s.test(right_free)); });
  CHECK(kept == plan);
}

TEST_CASE("shortening never makes a plan costlier") {
  const std::vector<std::string> steps = {"step(p0, p1)", "step(p1, p2)", "step(p2, p3)"};
  {
    auto g = line_task(10);  // the jump costs more than the three steps it would replace
    auto plan = actions_named(g, steps);
    CHECK(shorten_plan(g, g.initial_state(), plan) == plan);
  }
  {
    auto g = line_task(2);
    auto plan = actions_named(g, steps);
    auto shorter = shorten_plan(g, g.initial_state(), plan);
    CHECK(action_names(g, shorter) == std::vector<std::string>{"jump(p0, p3)"});
    CHECK(plan_cost(g, shorter) == 2);
    CHECK(g.reaches_goal(g.initial_state(), shorter));
  }
}
