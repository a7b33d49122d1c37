#include <string>

#include <catch2/catch.hpp>

#include "t2r/engine/grounding.hpp"
#include "t2r/engine/search/search.hpp"
#include "t2r/translators/load.hpp"
#include "t2r_test/action_names.hpp"

using namespace t2r::engine;
using namespace t2r::engine::search;

using t2r_test::action_named;

namespace {

GroundedTask logistics(const std::string& problem) {
  const std::string dir = std::string(T2R_SOURCE_DIR) + "/tasks/pddl/logistics/";
  auto loaded = t2r::translators::load_problem(dir + "domain.pddl", dir + problem);
  REQUIRE(loaded);
  return ground(loaded->task).value();
}

}  // namespace

TEST_CASE("h_FF's conflicts count the relaxed plan's other uses of what an action deletes") {
  // p02: pkg1 at apt2 must reach loc1-1; plane1 and truck1 wait at apt1, truck2 at loc2-1. The relaxed plan is
  // fly(plane1, apt1, apt2), load-airplane, unload-airplane at apt1, load-truck(truck1) at apt1, drive(truck1, apt1,
  // loc1-1), unload-truck: at(plane1, apt1) is used by the flight and the unload, at(truck1, apt1) by the load and the
  // drive.
  GroundedTask g = logistics("p02-logistics-c2-s2-a1-p1.pddl");
  auto ff = make_heuristic(HeuristicKind::FF, g);
  const State s0 = g.initial_state();
  REQUIRE(ff->evaluate(s0) == 6);
  const ActionId fly = action_named(g, "fly-airplane(plane1, apt1, apt2)");
  CHECK(ff->conflicts(fly) == 1);                                                 // the unload at apt1 needs the plane
  CHECK(ff->conflicts(action_named(g, "drive-truck(truck1, apt1, loc1-1, city1)")) == 1);  // the load at apt1
  CHECK(ff->conflicts(action_named(g, "drive-truck(truck2, loc2-1, apt2, city2)")) == 0);  // not in the plan
  // With the plane at apt2 the plan must fly it back (h stays 6): loading costs the plan nothing, flying back first
  // takes the plane from the load.
  const State s1 = g.successor(s0, fly);
  REQUIRE(ff->evaluate(s1) == 6);
  CHECK(ff->conflicts(action_named(g, "load-airplane(pkg1, plane1, apt2)")) == 0);
  CHECK(ff->conflicts(action_named(g, "fly-airplane(plane1, apt2, apt1)")) == 1);
  // Heuristics without a relaxed plan report none.
  auto hmax = make_heuristic(HeuristicKind::HMax, g);
  hmax->evaluate(s1);
  CHECK(hmax->conflicts(fly) == 0);
}

TEST_CASE("greedy search takes the least conflicting successor first") {
  // On logistics most successors of a state keep h_FF (trucks and planes moving while the plan needs them where
  // they are); taking loads and unloads first is what keeps the search off those plateaus.
  GroundedTask g = logistics("p09-logistics-c8-s4-a3-p30.pddl");
  SearchOptions o;
  o.algorithm = SearchAlgorithm::GBFS;
  o.heuristic = HeuristicKind::FF;
  SearchResult ordered = find_plan(g, o);
  o.conflict_order = false;
  SearchResult unordered = find_plan(g, o);
  REQUIRE(ordered.solved());
  REQUIRE(unordered.solved());
  CHECK(g.reaches_goal(g.initial_state(), ordered.plan));
  CHECK(ordered.statistics.expanded * 3 < unordered.statistics.expanded);
}
