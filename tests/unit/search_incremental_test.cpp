// Incremental LM-cut: successors evaluated from the landmarks of their parent stay admissible, landmarks kept under a
// key are used only for the state they were found for, and A* finds the same optimal costs with and without it.
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "t2r/engine/grounding.hpp"
#include "t2r/engine/search/search.hpp"
#include "t2r/translators/load.hpp"
#include "t2r_test/search_models.hpp"
#include "t2r_test/shipped_tasks.hpp"
#include "t2r_test/temp_dir.hpp"

using namespace t2r::engine;
using namespace t2r::engine::search;

namespace {

// The optimal cost from `s` (blind A*, no pruning), or infinity when no plan exists.
Cost optimal_cost(const GroundedTask& g, const State& s) {
  SearchOptions o;
  o.heuristic = HeuristicKind::Blind;
  o.stubborn_sets = false;
  SearchResult r = plan_from(g, s, o);
  return r.solved() ? r.cost : Heuristic::infinity;
}

struct PlainAndIncremental {
  SearchResult plain, incremental;
};

// A* with LM-cut under `o`, once from scratch for every state and once incremental.
PlainAndIncremental both_lmcuts(const GroundedTask& g, SearchOptions o) {
  o.heuristic = HeuristicKind::LmCut;
  o.incremental_heuristic = false;
  SearchResult plain = find_plan(g, o);
  o.incremental_heuristic = true;
  return {std::move(plain), find_plan(g, o)};
}

struct Named {
  std::string name;
  GroundedTask task;
};

// A truck and three packages on a triangle of roads, with costs beyond one packed landmark word (255): a cut of
// drives costs 700 (three words), of unloads 5,000 (too much to pack: those states are not kept).
GroundedTask costly_task() {
  static const t2r_test::TempDir dir("incremental");
  const std::string domain = dir.write("costly-domain.pddl", R"((define (domain costly)
  (:requirements :strips :typing :action-costs)
  (:types place pkg)
  (:predicates (truck-at ?p - place) (at ?o - pkg ?p - place) (in ?o - pkg) (road ?a ?b - place))
  (:functions (total-cost) - number)
  (:action drive :parameters (?a ?b - place) :precondition (and (truck-at ?a) (road ?a ?b))
    :effect (and (not (truck-at ?a)) (truck-at ?b) (increase (total-cost) 700)))
  (:action load :parameters (?o - pkg ?p - place) :precondition (and (truck-at ?p) (at ?o ?p))
    :effect (and (not (at ?o ?p)) (in ?o) (increase (total-cost) 300)))
  (:action unload :parameters (?o - pkg ?p - place) :precondition (and (truck-at ?p) (in ?o))
    :effect (and (not (in ?o)) (at ?o ?p) (increase (total-cost) 5000)))))");
  const std::string problem = dir.write("costly-p01.pddl", R"((define (problem costly-1) (:domain costly)
  (:objects a b c - place p1 p2 p3 - pkg)
  (:init (truck-at a) (at p1 a) (at p2 b) (at p3 c) (road a b) (road b a) (road b c) (road c b) (road c a) (road a c)
         (= (total-cost) 0))
  (:goal (and (at p1 c) (at p2 a) (at p3 b)))
  (:metric minimize (total-cost))))");
  auto loaded = t2r::translators::load_problem(domain, problem);
  REQUIRE(loaded);
  auto grounded = ground(loaded->task);
  REQUIRE(grounded);
  return std::move(grounded).value();
}

std::vector<Named> small_tasks() {
  std::vector<Named> out;
  out.push_back({"gripper-n004", t2r_test::ground_shipped("gripper", "gripper-n004.pddl")});
  out.push_back({"blocksworld random-n006", t2r_test::ground_shipped("blocksworld", "random-n006.pddl")});
  out.push_back({"logistics p04", t2r_test::ground_shipped("logistics", "p04-logistics-c2-s3-a1-p3.pddl")});
  // Conditional effects: closing the fridge cools every food inside.
  out.push_back({"fridge (conditional effects)", ground(t2r_test::fridge_task({"Apple", "Milk"}, {}, false)).value()});
  out.push_back({"costly (action costs 300-5000)", costly_task()});
  return out;
}

}  // namespace

TEST_CASE("incremental LM-cut never exceeds the optimal cost of a successor, along chains of kept landmarks") {
  for (auto& [name, g] : small_tasks()) {
    auto h = make_heuristic(HeuristicKind::LmCut, g);
    auto fresh = make_heuristic(HeuristicKind::LmCut, g);
    REQUIRE(h->incremental());
    std::mt19937 rng(7);
    State s = g.initial_state();
    std::uint32_t key = 0, next_key = 1;
    std::size_t checked = 0;
    for (int step = 0; step < 12; ++step) {
      h->begin_successors(s, key);
      auto actions = g.applicable_actions(s);
      REQUIRE(!actions.empty());
      std::vector<std::pair<State, std::uint32_t>> children;
      for (ActionId a : actions) {
        State child = g.successor(s, a);
        const std::uint32_t child_key = next_key++;
        const Cost v = h->evaluate_successor(child, a, child_key);
        const Cost opt = optimal_cost(g, child);
        const Cost plain = fresh->evaluate(child);
        INFO(name << ", step " << step << ", action " << g.action_name(a));
        CHECK(v <= opt);
        CHECK((v == Heuristic::infinity) == (plain == Heuristic::infinity));  // dead ends do not depend on costs
        CHECK(v >= 0);
        if (v == Heuristic::infinity) continue;
        ++checked;
        children.emplace_back(std::move(child), child_key);
      }
      REQUIRE(!children.empty());
      // Go on from a successor: its own successors start from the landmarks kept for it.
      auto& [next, next_state_key] = children[rng() % children.size()];
      s = next;
      key = next_state_key;
      if (g.is_goal(s)) break;
    }
    INFO(name);
    CHECK(checked > 10);
    CHECK(h->memory_bytes() > 0);
  }
}

TEST_CASE("landmarks kept under a key are not used for another state given that key") {
  GroundedTask g = t2r_test::ground_shipped("blocksworld", "random-n006.pddl");
  const State s0 = g.initial_state();
  const auto first = g.applicable_actions(s0);
  REQUIRE(first.size() >= 2);
  const State c1 = g.successor(s0, first[0]);
  const State c2 = g.successor(s0, first[1]);
  // The reference: c2's successors evaluated by a heuristic that never saw c2 before (its landmarks from scratch).
  auto reference = make_heuristic(HeuristicKind::LmCut, g);
  reference->begin_successors(c2, 1000);
  // `h` keeps c1's landmarks under key 5, then is told that c2 has key 5.
  auto h = make_heuristic(HeuristicKind::LmCut, g);
  h->begin_successors(s0, 0);
  h->evaluate_successor(c1, first[0], 5);
  h->begin_successors(c2, 5);
  for (ActionId a : g.applicable_actions(c2)) {
    const State gc = g.successor(c2, a);
    INFO(g.action_name(a));
    CHECK(h->evaluate_successor(gc, a, 100) == reference->evaluate_successor(gc, a, 100));
  }
}

TEST_CASE("A* with incremental LM-cut finds the costs of plain LM-cut, with and without symmetry") {
  struct Case {
    const char* family;
    const char* problem;
  };
  for (Case c : {Case{"blocksworld", "random-n008.pddl"}, Case{"logistics", "p05-logistics-c3-s2-a1-p4.pddl"},
                 Case{"logistics", "p06-logistics-c3-s3-a1-p5.pddl"}, Case{"gripper", "gripper-n006.pddl"},
                 Case{"kitchen", "chill-n004.pddl"}}) {
    GroundedTask g = t2r_test::ground_shipped(c.family, c.problem);
    for (bool symmetry : {false, true}) {
      INFO(c.family << " " << c.problem << (symmetry ? " with symmetry" : ""));
      SearchOptions o;
      o.symmetry = symmetry;
      auto [plain, incremental] = both_lmcuts(g, o);
      REQUIRE(plain.solved());
      REQUIRE(incremental.solved());
      CHECK(incremental.optimal);
      CHECK(incremental.cost == plain.cost);
      CHECK(g.reaches_goal(g.initial_state(), incremental.plan));
      // The kept landmarks count as the search's memory.
      CHECK(incremental.statistics.state_memory_bytes > plain.statistics.state_memory_bytes);
      // The start state is evaluated again when expanded (nothing was kept for it), and without symmetry only the
      // states expanded a second time after reopening besides.
      CHECK(plain.statistics.reevaluated == 0);
      CHECK(incremental.statistics.reevaluated >= 1);
      CHECK(incremental.statistics.reevaluated <= incremental.statistics.expanded);
      if (!symmetry) CHECK(incremental.statistics.reevaluated <= 1 + incremental.statistics.reopened);
    }
  }
}

TEST_CASE("A* with incremental LM-cut stays optimal with action costs too large to pack") {
  GroundedTask g = costly_task();
  auto [plain, incremental] = both_lmcuts(g, {});
  REQUIRE(plain.solved());
  REQUIRE(incremental.solved());
  CHECK(incremental.cost == plain.cost);
  CHECK(incremental.cost == optimal_cost(g, g.initial_state()));
  // Three loads and three unloads at least, and drives: a -> c with p1, c -> b with p3, b -> a with p2 is one way.
  CHECK(incremental.cost >= 3 * 300 + 3 * 5000 + 3 * 700);
  CHECK(g.reaches_goal(g.initial_state(), incremental.plan));
}

TEST_CASE("the kept landmarks give way to the states under a memory limit") {
  // Gripper 10 without symmetry: plain LM-cut ends with about 5.4 MB of states; the landmarks of incremental LM-cut
  // would take about 9 MB more. At 8 MB the store gives way (dropped at the limit, then capped), at 1 MB both fail.
  GroundedTask g = t2r_test::ground_shipped("gripper", "gripper-n010.pddl");
  SearchOptions o;
  o.memory_limit_mb = 8;
  auto [plain, incremental] = both_lmcuts(g, o);
  REQUIRE(plain.solved());
  REQUIRE(plain.statistics.state_memory_bytes < 6 * 1024 * 1024);
  REQUIRE(incremental.solved());
  CHECK(incremental.cost == plain.cost);
  CHECK(incremental.cost == 29);
  CHECK(incremental.statistics.state_memory_bytes <= o.memory_limit_mb * 1024 * 1024);
  o.heuristic = HeuristicKind::LmCut;
  o.memory_limit_mb = 1;
  for (bool inc : {false, true}) {
    o.incremental_heuristic = inc;
    INFO("incremental " << inc);
    CHECK(find_plan(g, o).status == SearchStatus::MemoryLimit);
  }
}
