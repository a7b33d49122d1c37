#include <unordered_map>

#include <catch2/catch.hpp>

#include "t2r/engine/grounding.hpp"
#include "t2r/engine/search/search.hpp"
#include "t2r_test/models.hpp"
#include "t2r_test/search_models.hpp"
#include "t2r_test/shipped_tasks.hpp"

using namespace t2r::engine;
using namespace t2r::engine::search;

namespace {

SearchResult run(const GroundedTask& g, SearchAlgorithm alg, HeuristicKind h, const State* start = nullptr) {
  SearchOptions o;
  o.algorithm = alg;
  o.heuristic = h;
  return start ? plan_from(g, *start, o) : find_plan(g, o);
}

struct Instance {
  const char* name;
  t2r::domain::TaskPtr task;
  Cost optimal;
};

std::vector<Instance> small_instances() {
  using t2r_test::blocksworld_task;
  return {
      {"gripper-2", t2r_test::gripper_task(2), 5},
      {"gripper-4", t2r_test::gripper_task(4), 11},
      {"gripper-6", t2r_test::gripper_task(6), 17},
      {"sussman", blocksworld_task("sussman", {"A", "B", "C"}, {{"A", "C"}, {"B"}}, {{"C", "B", "A"}}), 6},
      {"reverse-3", blocksworld_task("rev3", {"A", "B", "C"}, {{"C", "B", "A"}}, {{"A", "B", "C"}}), 6},
      {"reverse-4", blocksworld_task("rev4", {"A", "B", "C", "D"}, {{"D", "C", "B", "A"}}, {{"A", "B", "C", "D"}}), 8},
      {"stack-2", blocksworld_task("st2", {"A", "B"}, {{"A"}, {"B"}}, {{"B", "A"}}), 2},
      {"solved", blocksworld_task("done", {"A", "B"}, {{"B", "A"}}, {{"B", "A"}}), 0},
      {"fridge-2-table", t2r_test::fridge_task({"Apple", "Milk"}, {}, false), 6},
      {"fridge-inside-open", t2r_test::fridge_task({}, {"Apple", "Milk"}, true), 1},
      {"fridge-mixed", t2r_test::fridge_task({"Apple"}, {"Egg", "Milk"}, false), 4},
  };
}

}  // namespace

TEST_CASE("A* with every admissible heuristic finds the hand-checked optimal cost") {
  for (const auto& inst : small_instances()) {
    auto g = ground(inst.task).value();
    for (HeuristicKind h : {HeuristicKind::Blind, HeuristicKind::HMax, HeuristicKind::LmCut}) {
      INFO(inst.name << " with " << to_string(h));
      SearchResult r = run(g, SearchAlgorithm::AStar, h);
      REQUIRE(r.status == SearchStatus::Solved);
      CHECK(r.cost == inst.optimal);
      CHECK(r.plan.size() == static_cast<std::size_t>(inst.optimal));
      CHECK(r.optimal);
      CHECK(g.reaches_goal(g.initial_state(), r.plan));
      CHECK(r.statistics.initial_h <= inst.optimal);
      CHECK(r.statistics.expanded >= r.plan.size());
      CHECK(r.statistics.generated + 1 >= r.statistics.expanded);
    }
  }
}

TEST_CASE("gripper with an even number n of balls needs 3n-1 steps") {
  for (std::size_t n : {2, 4, 8, 10}) {
    auto g = ground(t2r_test::gripper_task(n)).value();
    SearchResult r = run(g, SearchAlgorithm::AStar, HeuristicKind::LmCut);
    INFO("n = " << n);
    REQUIRE(r.solved());
    CHECK(r.cost == static_cast<Cost>(3 * n - 1));
    CHECK(g.reaches_goal(g.initial_state(), r.plan));
  }
}

TEST_CASE("admissible heuristics never exceed the optimal cost along an optimal plan") {
  for (const auto& inst : small_instances()) {
    auto g = ground(inst.task).value();
    SearchResult opt = run(g, SearchAlgorithm::AStar, HeuristicKind::Blind);
    REQUIRE(opt.solved());
    auto hmax = make_heuristic(HeuristicKind::HMax, g);
    auto lmcut = make_heuristic(HeuristicKind::LmCut, g);
    State s = g.initial_state();
    Cost remaining = opt.cost;
    for (std::size_t i = 0; i <= opt.plan.size(); ++i) {
      INFO(inst.name << " step " << i);
      const Cost hm = hmax->evaluate(s);
      const Cost lc = lmcut->evaluate(s);
      CHECK(hm <= remaining);
      CHECK(lc <= remaining);
      CHECK(lc >= hm);  // LM-cut dominates h_max
      if (remaining == 0) {
        CHECK(hm == 0);
        CHECK(lc == 0);
      }
      if (i == opt.plan.size()) break;
      remaining -= g.action(opt.plan[i]).cost;
      s = g.successor(s, opt.plan[i]);
    }
  }
}

TEST_CASE("LM-cut counts one action once when several of its conditional effects are needed") {
  // Both foods are already in the open fridge: one Close cools both. Splitting the effects into separately paid
  // actions would give 2, an overestimate.
  auto g = ground(t2r_test::fridge_task({}, {"Apple", "Milk"}, true)).value();
  auto lmcut = make_heuristic(HeuristicKind::LmCut, g);
  CHECK(lmcut->evaluate(g.initial_state()) == 1);
  auto hmax = make_heuristic(HeuristicKind::HMax, g);
  CHECK(hmax->evaluate(g.initial_state()) == 1);
  // From the table: open, pick, put, close at least; h_max sees only the longest chain (open, put... ) = 3.
  auto g2 = ground(t2r_test::fridge_task({"Apple"}, {}, false)).value();
  CHECK(make_heuristic(HeuristicKind::HMax, g2)->evaluate(g2.initial_state()) == 3);
  CHECK(make_heuristic(HeuristicKind::LmCut, g2)->evaluate(g2.initial_state()) == 4);
}

namespace {
// No state of the plan repeats and no single action reaches a later state of the plan than the next one.
bool has_no_shortcut(const GroundedTask& g, const std::vector<ActionId>& plan) {
  std::vector<State> states{g.initial_state()};
  for (ActionId a : plan) states.push_back(g.successor(states.back(), a));
  std::unordered_map<State, std::size_t, StateHash> index;
  for (std::size_t i = 0; i < states.size(); ++i)
    if (!index.emplace(states[i], i).second) return false;
  for (std::size_t i = 0; i < states.size(); ++i) {
    for (ActionId a : g.applicable_actions(states[i])) {
      const auto it = index.find(g.successor(states[i], a));
      if (it != index.end() && it->second > i + 1) return false;
    }
  }
  return true;
}
}  // namespace

TEST_CASE("greedy search stores only the states it expands and returns plans without shortcuts") {
  // Lazy search queues (parent, action) pairs: of gripper's many successors only the expanded ones are stored.
  auto g = ground(t2r_test::gripper_task(30)).value();
  SearchOptions o;
  o.algorithm = SearchAlgorithm::GBFS;
  o.heuristic = HeuristicKind::FF;
  SearchResult r = find_plan(g, o);
  REQUIRE(r.solved());
  CHECK(r.statistics.registered_states <= r.statistics.evaluated);
  CHECK(r.statistics.generated > 10 * r.statistics.registered_states);
  // On logistics a state's first path is often a detour (trucks driving while they wait for a plane).
  for (const char* problem : {"p08-logistics-c5-s3-a2-p10.pddl", "p09-logistics-c8-s4-a3-p30.pddl"}) {
    auto gt = t2r_test::ground_shipped("logistics", problem);
    for (auto more : {std::vector<HeuristicKind>{}, std::vector<HeuristicKind>{HeuristicKind::LmCount}}) {
      o.more_heuristics = more;
      SearchResult p = find_plan(gt, o);
      INFO(problem << " with " << more.size() + 1 << " heuristic(s)");
      REQUIRE(p.solved());
      CHECK(gt.reaches_goal(gt.initial_state(), p.plan));
      CHECK(p.cost == plan_cost(gt, p.plan));
      CHECK(has_no_shortcut(gt, p.plan));
    }
  }
}

TEST_CASE("greedy search and weighted A* find valid plans") {
  std::vector<t2r::domain::TaskPtr> tasks = {
      t2r_test::gripper_task(30),
      t2r_test::blocksworld_task("bw6", {"A", "B", "C", "D", "E", "F"}, {{"A", "B", "C"}, {"D", "E", "F"}},
                                 {{"F", "E", "D", "C", "B", "A"}}),
      // Conditional effects: closing the fridge cools what is inside.
      t2r_test::fridge_task({"Apple", "Milk", "Egg"}, {"Butter"}, true),
  };
  // h_FF with and without preferred operators, the landmark count alone, and the two alternating.
  const std::vector<std::vector<HeuristicKind>> greedy_heuristics = {
      {HeuristicKind::FF}, {HeuristicKind::LmCount}, {HeuristicKind::FF, HeuristicKind::LmCount}};
  for (const auto& task : tasks) {
    auto g = ground(task).value();
    for (const auto& hs : greedy_heuristics) {
      for (bool pref : {true, false}) {
        INFO(task->name() << " with " << hs.size() << " heuristic(s), the first " << to_string(hs[0])
                          << ", preferred operators " << pref);
        SearchOptions o;
        o.algorithm = SearchAlgorithm::GBFS;
        o.heuristic = hs[0];
        o.more_heuristics.assign(hs.begin() + 1, hs.end());
        o.preferred_operators = pref;
        SearchResult r = find_plan(g, o);
        REQUIRE(r.solved());
        CHECK_FALSE(r.optimal);
        CHECK(g.reaches_goal(g.initial_state(), r.plan));
        CHECK(r.cost == plan_cost(g, r.plan));
      }
    }
    SearchOptions w;
    w.algorithm = SearchAlgorithm::WeightedAStar;
    w.heuristic = HeuristicKind::FF;
    w.weight = 3;
    SearchResult r = find_plan(g, w);
    REQUIRE(r.solved());
    CHECK(g.reaches_goal(g.initial_state(), r.plan));
  }
  // Weighted A* with an admissible heuristic stays within the weight of the optimum.
  auto g = ground(t2r_test::gripper_task(6)).value();
  SearchOptions w;
  w.algorithm = SearchAlgorithm::WeightedAStar;
  w.heuristic = HeuristicKind::LmCut;
  w.weight = 2;
  SearchResult r = find_plan(g, w);
  REQUIRE(r.solved());
  CHECK(r.cost <= 2 * 17);
  CHECK(r.cost >= 17);
}

TEST_CASE("re-planning from a state after a plan prefix and an environment change") {
  auto task = t2r_test::gripper_task(4);
  auto g = ground(task).value();
  SearchResult full = run(g, SearchAlgorithm::AStar, HeuristicKind::LmCut);
  REQUIRE(full.cost == 11);
  State s = g.initial_state();
  for (std::size_t i = 0; i < 3; ++i) s = g.successor(s, full.plan[i]);
  SearchResult rest = run(g, SearchAlgorithm::AStar, HeuristicKind::LmCut, &s);
  REQUIRE(rest.solved());
  CHECK(rest.cost == 8);
  CHECK(g.reaches_goal(s, rest.plan));

  // The environment puts one delivered ball back into room A: one more round trip is needed.
  const auto& d = task->domain();
  auto at = d.find_predicate("at");
  State s2 = g.make_state();
  s2.set(g.find_atom({d.find_predicate("at-robby"), {task->find_object("B")}}));
  s2.set(g.find_atom({d.find_predicate("free"), {task->find_object("Left")}}));
  s2.set(g.find_atom({d.find_predicate("free"), {task->find_object("Right")}}));
  s2.set(g.find_atom({at, {task->find_object("Ball1"), task->find_object("A")}}));
  for (const char* b : {"Ball2", "Ball3", "Ball4"})
    s2.set(g.find_atom({at, {task->find_object(b), task->find_object("B")}}));
  SearchResult again = run(g, SearchAlgorithm::AStar, HeuristicKind::LmCut, &s2);
  REQUIRE(again.solved());
  CHECK(again.cost == 4);  // move, pick, move, drop
  CHECK(g.action_name(again.plan[0]) == "move(B, A)");
}

TEST_CASE("a start state that is already a goal gives the empty plan") {
  auto task = t2r_test::blocksworld_task("done", {"A", "B"}, {{"B", "A"}}, {{"B", "A"}});
  auto g = ground(task).value();
  for (auto alg : {SearchAlgorithm::AStar, SearchAlgorithm::GBFS, SearchAlgorithm::WeightedAStar}) {
    SearchOptions o;
    o.algorithm = alg;
    o.heuristic = HeuristicKind::FF;
    SearchResult r = find_plan(g, o);
    REQUIRE(r.solved());
    CHECK(r.plan.empty());
    CHECK(r.cost == 0);
    CHECK(r.message() == "solution found");
  }
}
