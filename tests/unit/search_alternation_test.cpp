// Greedy search alternating between heuristics (LAMA's ff,lmcount): each heuristic's lists are split by novelty
// among the states of its own value.
#include <catch2/catch.hpp>

#include "t2r/engine/grounding.hpp"
#include "t2r/engine/search/search.hpp"
#include "t2r_test/shipped_tasks.hpp"

using namespace t2r::engine;
using namespace t2r::engine::search;

using t2r_test::ground_shipped;

namespace {

SearchOptions greedy(std::vector<HeuristicKind> more) {
  SearchOptions o;
  o.algorithm = SearchAlgorithm::GBFS;
  o.heuristic = HeuristicKind::FF;
  o.more_heuristics = std::move(more);
  o.node_limit = 60'000;
  return o;
}

}  // namespace

TEST_CASE("LAMA's pair of ff and lmcount solves kitchen_clean with 40 ingredients about as fast as ff alone") {
  // With the lists split by novelty among states of h_FF's value only, ff,lmcount expanded 967,680 states here
  // without a plan; with each heuristic's own value it needs 17,886, against 13,420 for h_FF alone.
  GroundedTask g = ground_shipped("kitchen_clean", "clean-n040.pddl");
  const SearchResult ff = find_plan(g, greedy({}));
  REQUIRE(ff.solved());
  const SearchResult both = find_plan(g, greedy({HeuristicKind::LmCount}));
  REQUIRE(both.solved());
  CHECK(g.reaches_goal(g.initial_state(), both.plan));
  CHECK(both.statistics.expanded < 2 * ff.statistics.expanded);
  CHECK(both.cost <= ff.cost + ff.cost / 10);
}
