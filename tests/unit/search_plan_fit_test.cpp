#include <string>

#include <catch2/catch.hpp>

#include "t2r/engine/grounding.hpp"
#include "t2r/engine/search/search.hpp"
#include "t2r_test/action_names.hpp"
#include "t2r_test/shipped_tasks.hpp"

using namespace t2r::engine;
using namespace t2r::engine::search;

using t2r_test::action_named;

using t2r_test::ground_shipped;

TEST_CASE("h_FF's plan fit tells what an action breaks of its relaxed plan and what it enables") {
  // p02: pkg1 at apt2 must reach loc1-1; plane1 and truck1 wait at apt1, truck2 at loc2-1. The relaxed plan is
  // fly(plane1, apt1, apt2), load-airplane, unload-airplane at apt1, load-truck(truck1) at apt1, drive(truck1, apt1,
  // loc1-1), unload-truck: at(plane1, apt1) is used by the flight and the unload, at(truck1, apt1) by the load and the
  // drive, and no action of the plan adds either.
  GroundedTask g = ground_shipped("logistics", "p02-logistics-c2-s2-a1-p1.pddl");
  auto ff = make_heuristic(HeuristicKind::FF, g);
  const State s0 = g.initial_state();
  REQUIRE(ff->evaluate(s0) == 6);
  auto fit = [&](const char* name) { return ff->plan_fit(action_named(g, name)); };
  const ActionId fly = action_named(g, "fly-airplane(plane1, apt1, apt2)");
  // The flight takes the plane from the unload at apt1 and brings it to the load at apt2 (its one missing
  // precondition).
  PlanFit f = ff->plan_fit(fly);
  CHECK(f.breaks == 1);
  CHECK(f.enables == 1);
  CHECK(f.uses == 1);
  // Driving truck1 away takes it from the load at apt1; the unload at loc1-1 still lacks the package.
  f = fit("drive-truck(truck1, apt1, loc1-1, city1)");
  CHECK(f.breaks == 1);
  CHECK(f.enables == 0);
  CHECK(f.uses == 1);
  // truck2 is not in the plan: nothing breaks, nothing is enabled.
  f = fit("drive-truck(truck2, loc2-1, apt2, city2)");
  CHECK(f.breaks + f.enables + f.uses == 0);
  CHECK(ff->plan_fit(fly).worse_than(f));
  CHECK(fit("drive-truck(truck1, apt1, loc1-1, city1)").worse_than(ff->plan_fit(fly)));

  // With the plane at apt2 the plan must fly it back (h stays 6): the load deletes only what it needs itself and
  // fits best; flying back first takes the plane from the load.
  const State s1 = g.successor(s0, fly);
  REQUIRE(ff->evaluate(s1) == 6);
  const PlanFit load = fit("load-airplane(pkg1, plane1, apt2)");
  CHECK(load.breaks + load.enables + load.uses == 0);
  const PlanFit back = fit("fly-airplane(plane1, apt2, apt1)");
  CHECK(back.breaks == 1);
  CHECK(back.uses == 1);
  CHECK(back.worse_than(load));

  // An atom the plan needs but also adds again is used, not broken: in gripper, picking the second ball with the
  // right hand deletes free(right), which the other balls' picks need and the drop of this ball gives back.
  GroundedTask gr = ground_shipped("gripper", "gripper-n004.pddl");
  auto ffg = make_heuristic(HeuristicKind::FF, gr);
  const State held = gr.successor(gr.initial_state(), action_named(gr, "pick(ball1, rooma, left)"));
  REQUIRE(ffg->evaluate(held) != Heuristic::infinity);
  const PlanFit pick = ffg->plan_fit(action_named(gr, "pick(ball2, rooma, right)"));
  const PlanFit move = ffg->plan_fit(action_named(gr, "move(rooma, roomb)"));
  CHECK(pick.breaks == 0);
  CHECK(pick.uses > 0);
  // at-robby(rooma): the other picks need it and nothing in the plan moves back; the drop of ball1 in room B.
  CHECK(move.breaks == 1);
  CHECK(move.enables == 1);
  CHECK(move.worse_than(pick));

  // Heuristics without a relaxed plan report none.
  auto hmax = make_heuristic(HeuristicKind::HMax, g);
  hmax->evaluate(s1);
  const PlanFit none = hmax->plan_fit(fly);
  CHECK(none.breaks + none.enables + none.uses == 0);
}

TEST_CASE("greedy search takes the successor that fits the relaxed plan best first") {
  // On logistics most successors of a state keep h_FF or raise it (trucks and planes moving while the plan needs
  // them where they are); taking first what breaks nothing of the plan, then what brings a vehicle where it unloads,
  // is what keeps the search off those plateaus.
  GroundedTask g = ground_shipped("logistics", "p09-logistics-c8-s4-a3-p30.pddl");
  SearchOptions o;
  o.algorithm = SearchAlgorithm::GBFS;
  o.heuristic = HeuristicKind::FF;
  SearchResult ordered = find_plan(g, o);
  o.plan_fit_order = false;
  SearchResult unordered = find_plan(g, o);
  REQUIRE(ordered.solved());
  REQUIRE(unordered.solved());
  CHECK(g.reaches_goal(g.initial_state(), ordered.plan));
  CHECK(ordered.statistics.expanded * 10 < unordered.statistics.expanded);
}
