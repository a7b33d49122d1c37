#include <catch2/catch.hpp>

#include "t2r/engine/grounding.hpp"
#include "t2r/engine/search/search.hpp"
#include "t2r_test/models.hpp"
#include "t2r_test/search_models.hpp"

using namespace t2r::engine;
using namespace t2r::engine::search;

TEST_CASE("a relaxed-reachable but unsolvable task is proved by exhausting the search space") {
  auto g = ground(t2r_test::fork_task()).value();
  for (auto alg : {SearchAlgorithm::AStar, SearchAlgorithm::GBFS, SearchAlgorithm::WeightedAStar}) {
    for (auto h : {HeuristicKind::Blind, HeuristicKind::HMax, HeuristicKind::LmCut, HeuristicKind::FF}) {
      INFO(to_string(alg) << " " << to_string(h));
      SearchOptions o;
      o.algorithm = alg;
      o.heuristic = h;
      SearchResult r = find_plan(g, o);
      CHECK(r.status == SearchStatus::Unsolvable);
      CHECK(r.reason == UnsolvableReason::SearchSpaceExhausted);
      CHECK(r.plan.empty());
      CHECK(r.message() == "task is unsolvable (proved: search space exhausted)");
    }
  }
}

TEST_CASE("a goal that is unreachable even without deletes is reported as such") {
  auto task = t2r_test::gripper_task(2);
  auto g = ground(task).value();
  // The robot is nowhere: no move, pick or drop is ever possible.
  State s = g.make_state();
  s.set(g.find_atom({task->domain().find_predicate("at"), {task->find_object("Ball1"), task->find_object("A")}}));
  for (auto alg : {SearchAlgorithm::AStar, SearchAlgorithm::GBFS}) {
    for (auto h : {HeuristicKind::Blind, HeuristicKind::LmCut, HeuristicKind::FF}) {
      SearchOptions o;
      o.algorithm = alg;
      o.heuristic = h;
      SearchResult r = plan_from(g, s, o);
      CHECK(r.status == SearchStatus::Unsolvable);
      CHECK(r.reason == UnsolvableReason::GoalRelaxedUnreachable);
      CHECK(r.statistics.expanded == 0);
      CHECK(r.message() == "task is unsolvable (proved: goal relaxed-unreachable)");
    }
  }
  // A goal atom with no AtomId at all (impossible at grounding time).
  auto d = t2r_test::gripper_domain();
  t2r::domain::TaskBuilder b(d, "t");
  auto a = b.add_object("A", d->find_type("Room"));
  auto ball = b.add_object("Ball1", d->find_type("Ball"));
  b.add_object("B", d->find_type("Room"));
  b.add_init({d->find_predicate("at"), {ball, a}});
  b.add_goal({false, {d->find_predicate("at"), {ball, b.find_object("B")}}});
  auto g2 = ground(std::move(b).build().value()).value();
  SearchResult r = find_plan(g2, {});
  CHECK(r.status == SearchStatus::Unsolvable);
  CHECK(r.reason == UnsolvableReason::GoalRelaxedUnreachable);
}

TEST_CASE("limits end the search with their own status") {
  auto g = ground(t2r_test::gripper_task(14)).value();
  SECTION("node limit") {
    SearchOptions o;
    o.heuristic = HeuristicKind::Blind;
    o.node_limit = 100;
    SearchResult r = find_plan(g, o);
    CHECK(r.status == SearchStatus::NodeLimit);
    CHECK(r.statistics.expanded == 100);
    CHECK(r.plan.empty());
    CHECK(r.message(o) == "no plan found within the node limit of 100 expansions");
  }
  SECTION("time limit") {
    SearchOptions o;
    o.heuristic = HeuristicKind::Blind;
    o.time_limit_seconds = 0.05;
    SearchResult r = find_plan(g, o);
    CHECK(r.status == SearchStatus::TimeLimit);
    CHECK(r.statistics.search_seconds >= 0.05);
    CHECK(r.statistics.search_seconds < 2.0);
    CHECK(r.message(o) == "no plan found within the time limit of 0.05s");
  }
  SECTION("memory limit") {
    SearchOptions o;
    o.heuristic = HeuristicKind::Blind;
    o.memory_limit_mb = 2;
    SearchResult r = find_plan(g, o);
    CHECK(r.status == SearchStatus::MemoryLimit);
    CHECK(r.statistics.state_memory_bytes >= 2u * 1024 * 1024);
    CHECK(r.statistics.state_memory_bytes < 64u * 1024 * 1024);
    CHECK(r.message(o) == "no plan found within the memory limit of 2 MB");
  }
  SECTION("greedy search honours the node limit too") {
    SearchOptions o;
    o.algorithm = SearchAlgorithm::GBFS;
    o.heuristic = HeuristicKind::Blind;
    o.node_limit = 7;
    SearchResult r = find_plan(g, o);
    CHECK(r.status == SearchStatus::NodeLimit);
    CHECK(r.statistics.expanded == 7);
  }
}

TEST_CASE("the action filter makes refused actions inapplicable") {
  auto task = t2r_test::gripper_task(2);
  auto g = ground(task).value();
  const auto left = task->find_object("Left");
  SearchOptions o;
  o.heuristic = HeuristicKind::LmCut;
  std::size_t calls = 0;
  o.action_filter = [&](const State& s, ActionId a) {
    ++calls;
    CHECK(g.is_applicable(a, s));
    const auto& args = g.action(a).args;
    return std::find(args.begin(), args.end(), left) == args.end();
  };
  SearchResult r = find_plan(g, o);
  REQUIRE(r.solved());
  CHECK(r.cost == 7);  // one gripper: two round trips
  CHECK(r.statistics.filtered > 0);
  CHECK(calls >= r.statistics.filtered);
  for (ActionId a : r.plan) {
    const auto& args = g.action(a).args;
    CHECK(std::find(args.begin(), args.end(), left) == args.end());
  }
  // Refusing every move leaves the task unsolvable by exhaustion.
  o.action_filter = [&](const State&, ActionId a) { return g.action_name(a).rfind("move", 0) != 0; };
  SearchResult none = find_plan(g, o);
  CHECK(none.status == SearchStatus::Unsolvable);
  CHECK(none.reason == UnsolvableReason::SearchSpaceExhausted);
}

TEST_CASE("search names parse case-insensitively") {
  CHECK(parse_search_algorithm("AStar") == SearchAlgorithm::AStar);
  CHECK(parse_search_algorithm("gbfs") == SearchAlgorithm::GBFS);
  CHECK(parse_search_algorithm("wastar") == SearchAlgorithm::WeightedAStar);
  CHECK_FALSE(parse_search_algorithm("bfs").has_value());
  CHECK(parse_heuristic_kind("LM-cut") == HeuristicKind::LmCut);
  CHECK(parse_heuristic_kind("hmax") == HeuristicKind::HMax);
  CHECK(parse_heuristic_kind("ff") == HeuristicKind::FF);
  CHECK(parse_heuristic_kind("blind") == HeuristicKind::Blind);
  CHECK_FALSE(parse_heuristic_kind("hadd").has_value());
}
