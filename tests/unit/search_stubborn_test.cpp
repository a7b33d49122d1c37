#include <string>

#include <catch2/catch.hpp>

#include "t2r/engine/grounding.hpp"
#include "t2r/engine/search/search.hpp"
#include "t2r_test/models.hpp"
#include "t2r_test/search_models.hpp"
#include "t2r_test/shipped_tasks.hpp"

using namespace t2r::engine;
using namespace t2r::engine::search;

namespace {

GroundedTask load_logistics(const std::string& problem) { return t2r_test::ground_shipped("logistics", problem); }

SearchResult astar_with(const GroundedTask& g, HeuristicKind h, bool stubborn, const State& start,
                        bool symmetry = false) {
  SearchOptions o;
  o.heuristic = h;
  o.stubborn_sets = stubborn;
  o.symmetry = symmetry;
  return plan_from(g, start, o);
}

}  // namespace

TEST_CASE("stubborn sets keep A* optimal and leave out interleavings of independent vehicles") {
  // p04: two cities, one airplane, three packages; p05: three cities. No interchangeable objects, so no symmetry.
  for (const char* problem : {"p04-logistics-c2-s3-a1-p3.pddl", "p05-logistics-c3-s2-a1-p4.pddl"}) {
    GroundedTask g = load_logistics(problem);
    for (HeuristicKind h : {HeuristicKind::Blind, HeuristicKind::LmCut}) {
      INFO(problem << " with " << to_string(h));
      SearchResult plain = astar_with(g, h, false, g.initial_state());
      SearchResult pruned = astar_with(g, h, true, g.initial_state());
      REQUIRE(plain.solved());
      REQUIRE(pruned.solved());
      CHECK(pruned.optimal);
      CHECK(pruned.cost == plain.cost);
      CHECK(g.reaches_goal(g.initial_state(), pruned.plan));
      CHECK(plain.statistics.pruned == 0);
      CHECK(pruned.statistics.pruned > 0);
      CHECK(pruned.statistics.generated < plain.statistics.generated);
    }
  }
}

TEST_CASE("stubborn sets keep A* optimal from states along a plan") {
  // Re-planning starts: every state of an optimal plan, where the optimal cost-to-go is the rest of the plan.
  GroundedTask g = load_logistics("p05-logistics-c3-s2-a1-p4.pddl");
  SearchResult full = astar_with(g, HeuristicKind::LmCut, false, g.initial_state());
  REQUIRE(full.solved());
  State s = g.initial_state();
  for (std::size_t i = 0; i <= full.plan.size(); ++i) {
    INFO("after " << i << " step(s)");
    SearchResult r = astar_with(g, HeuristicKind::Blind, true, s);
    REQUIRE(r.solved());
    CHECK(r.cost == static_cast<Cost>(full.plan.size() - i));
    if (i < full.plan.size()) s = g.successor(s, full.plan[i]);
  }
}

TEST_CASE("stubborn sets with symmetry keep A* optimal and prune further") {
  // p06 has interchangeable objects; the sets are computed in each orbit's representative (orbit search with strong
  // stubborn sets is safe: Wehrle, Helmert and Shleyfman 2015).
  GroundedTask g = load_logistics("p06-logistics-c3-s3-a1-p5.pddl");
  SearchResult plain = astar_with(g, HeuristicKind::LmCut, false, g.initial_state());
  SearchResult symmetric = astar_with(g, HeuristicKind::LmCut, false, g.initial_state(), true);
  SearchResult both = astar_with(g, HeuristicKind::LmCut, true, g.initial_state(), true);
  REQUIRE(plain.solved());
  REQUIRE(symmetric.solved());
  REQUIRE(both.solved());
  CHECK(both.statistics.symmetric_objects > 0);
  CHECK(both.statistics.pruned > 0);
  CHECK(both.optimal);
  CHECK(both.cost == plain.cost);
  CHECK(symmetric.cost == plain.cost);
  CHECK(g.reaches_goal(g.initial_state(), both.plan));
  CHECK(both.statistics.expanded < symmetric.statistics.expanded);
  // From every state along the plan: the rest of an optimal plan is the optimal cost-to-go.
  State s = g.initial_state();
  for (std::size_t i = 0; i <= plain.plan.size(); ++i) {
    INFO("after " << i << " step(s)");
    SearchResult r = astar_with(g, HeuristicKind::LmCut, true, s, true);
    REQUIRE(r.solved());
    CHECK(r.cost == static_cast<Cost>(plain.plan.size() - i));
    CHECK(g.reaches_goal(s, r.plan));
    if (i < plain.plan.size()) s = g.successor(s, plain.plan[i]);
  }
}

TEST_CASE("stubborn sets stay out of the way where they cannot help") {
  SECTION("conditional effects: no pruning") {
    auto g = ground(t2r_test::fridge_task({"Apple", "Milk"}, {"Egg"}, false)).value();
    SearchResult r = astar_with(g, HeuristicKind::Blind, true, g.initial_state());
    REQUIRE(r.solved());
    CHECK(r.statistics.pruned == 0);
  }
  SECTION("blocksworld: every move interferes through the hand, nothing is pruned and the search is unchanged") {
    auto g = ground(t2r_test::blocksworld_task("bw5", {"A", "B", "C", "D", "E"}, {{"A", "B", "C"}, {"D", "E"}},
                                               {{"E", "D", "C", "B", "A"}}))
                 .value();
    SearchResult plain = astar_with(g, HeuristicKind::LmCut, false, g.initial_state());
    SearchResult pruned = astar_with(g, HeuristicKind::LmCut, true, g.initial_state());
    REQUIRE(pruned.solved());
    CHECK(pruned.cost == plain.cost);
    CHECK(pruned.statistics.expanded == plain.statistics.expanded);
  }
}
