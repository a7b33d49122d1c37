#include <catch2/catch.hpp>

#include "t2r/engine/grounding.hpp"
#include "t2r/engine/search/search.hpp"
#include "t2r_test/action_names.hpp"
#include "t2r_test/models.hpp"
#include "t2r_test/search_models.hpp"

using namespace t2r::engine;
using namespace t2r::engine::search;

using t2r_test::action_named;

TEST_CASE("the landmark count of gripper counts each ball's carry and the trip to room B") {
  // Landmarks of gripper-2: both goals, at-robby(B), and per ball "carried by one of the grippers"; the start's
  // atoms are reached already.
  auto g = ground(t2r_test::gripper_task(2)).value();
  auto h = make_heuristic(HeuristicKind::LmCount, g);
  CHECK(h->name() == "lmcount");
  CHECK_FALSE(h->admissible());
  State s = g.initial_state();
  std::vector<ActionId> preferred;
  CHECK(h->evaluate(s, &preferred) == 5);
  // The picks achieve the carry landmarks, the move the robot's landmark: all four are preferred.
  CHECK(preferred.size() == 5);  // pick Ball1/Ball2 with Left/Right, move(A, B)

  s = g.successor(s, action_named(g, "pick(Ball1, A, Left)"));
  CHECK(h->evaluate(s) == 4);
  s = g.successor(s, action_named(g, "move(A, B)"));
  // at-robby(A) must hold again before Ball2 can be carried: counted again.
  CHECK(h->evaluate(s) == 4);
  s = g.successor(s, action_named(g, "drop(Ball1, B, Left)"));
  CHECK(h->evaluate(s) == 3);
  s = g.successor(s, action_named(g, "move(B, A)"));
  s = g.successor(s, action_named(g, "pick(Ball2, A, Right)"));
  s = g.successor(s, action_named(g, "move(A, B)"));
  CHECK(h->evaluate(s) == 1);
  s = g.successor(s, action_named(g, "drop(Ball2, B, Right)"));
  CHECK(g.is_goal(s));
  CHECK(h->evaluate(s) == 0);
}

TEST_CASE("re-planning with the landmark count starts from the given state") {
  // The environment moved the robot to B with Ball1 still in A.
  auto task = t2r_test::gripper_task(1);
  auto g = ground(task).value();
  const auto& d = task->domain();
  State s = g.make_state();
  s.set(g.find_atom({d.find_predicate("at-robby"), {task->find_object("B")}}));
  s.set(g.find_atom({d.find_predicate("free"), {task->find_object("Left")}}));
  s.set(g.find_atom({d.find_predicate("free"), {task->find_object("Right")}}));
  s.set(g.find_atom({d.find_predicate("at"), {task->find_object("Ball1"), task->find_object("A")}}));
  auto h = make_heuristic(HeuristicKind::LmCount, g);
  // at(Ball1, B), "carried by a gripper" and at-robby(A); the robot is in B, so at-robby(B) is not counted.
  CHECK(h->evaluate(s) == 3);
  SearchOptions o;
  o.algorithm = SearchAlgorithm::GBFS;
  o.heuristic = HeuristicKind::FF;
  o.more_heuristics = {HeuristicKind::LmCount};
  SearchResult r = plan_from(g, s, o);
  REQUIRE(r.solved());
  CHECK(r.cost == 4);
  CHECK(g.reaches_goal(s, r.plan));
}
