#include <catch2/catch.hpp>

#include <algorithm>

#include "t2r/engine/grounding.hpp"
#include "t2r/engine/search/search.hpp"
#include "t2r/engine/search/symmetry.hpp"
#include "t2r_test/models.hpp"
#include "t2r_test/search_models.hpp"

using namespace t2r::engine;
using namespace t2r::engine::search;

namespace {

SearchResult astar_with(const GroundedTask& g, const State& start, HeuristicKind h, bool symmetry) {
  SearchOptions o;
  o.heuristic = h;
  o.symmetry = symmetry;
  return plan_from(g, start, o);
}

std::vector<std::string> class_names(const GroundedTask& g, const ObjectSymmetries& sym) {
  std::vector<std::string> out;
  for (const auto& cls : sym.classes()) {
    std::string s;
    for (ObjectId o : cls) s += (s.empty() ? "" : " ") + g.task().object(o).name;
    out.push_back(s);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST_CASE("gripper's balls and grippers are the interchangeable objects") {
  auto g = ground(t2r_test::gripper_task(4)).value();
  ObjectSymmetries sym = ObjectSymmetries::find(g, g.initial_state());
  CHECK(class_names(g, sym) == std::vector<std::string>{"Ball1 Ball2 Ball3 Ball4", "Left Right"});
  CHECK(sym.num_symmetric_objects() == 6);

  SECTION("a state that tells a ball apart splits its class") {
    State s = g.initial_state();
    auto at = g.task().domain().find_predicate("at");
    auto& t = g.task();
    s.reset(g.find_atom({at, {t.find_object("Ball1"), t.find_object("A")}}));
    s.set(g.find_atom({at, {t.find_object("Ball1"), t.find_object("B")}}));
    CHECK(class_names(g, ObjectSymmetries::find(g, s)) == std::vector<std::string>{"Ball2 Ball3 Ball4", "Left Right"});
  }
  SECTION("states of one orbit get the same representative") {
    auto& t = g.task();
    auto carry = t.domain().find_predicate("carry");
    auto at = t.domain().find_predicate("at");
    auto free = t.domain().find_predicate("free");
    // Ball1 in the left gripper vs Ball3 in the right one: one orbit.
    auto holding = [&](const char* ball, const char* gripper, const char* other) {
      State s = g.initial_state();
      s.reset(g.find_atom({at, {t.find_object(ball), t.find_object("A")}}));
      s.reset(g.find_atom({free, {t.find_object(gripper)}}));
      s.set(g.find_atom({carry, {t.find_object(ball), t.find_object(gripper)}}));
      CHECK(s.test(g.find_atom({free, {t.find_object(other)}})));
      return s;
    };
    State x = holding("Ball1", "Left", "Right"), y = holding("Ball3", "Right", "Left");
    State cx = g.make_state(), cy = g.make_state();
    std::vector<ObjectId> perm;
    sym.canonicalize(x, cx, &perm);
    sym.canonicalize(y, cy);
    CHECK(cx == cy);
    CHECK(cx.count() == x.count());
    // The permutation maps the state onto its representative, atom by atom.
    for (AtomId a : x.true_atoms()) {
      auto atom = g.atom(a);
      for (auto& o : atom.args) o = perm[o.index()];
      CHECK(cx.test(g.find_atom(atom)));
    }
  }
}

TEST_CASE("objects the goal or the start tell apart are not interchangeable") {
  using t2r_test::blocksworld_task;
  auto sussman = ground(blocksworld_task("sussman", {"A", "B", "C"}, {{"A", "C"}, {"B"}}, {{"C", "B", "A"}})).value();
  CHECK(ObjectSymmetries::find(sussman, sussman.initial_state()).empty());
  // Apple on the table, Egg and Milk already inside: only Egg and Milk are alike.
  auto fridge = ground(t2r_test::fridge_task({"Apple"}, {"Egg", "Milk"}, false)).value();
  CHECK(class_names(fridge, ObjectSymmetries::find(fridge, fridge.initial_state())) ==
        std::vector<std::string>{"Egg Milk"});
}

TEST_CASE("A* with symmetry finds the same optimal cost with far fewer states, and real plans") {
  struct Case {
    const char* name;
    t2r::domain::TaskPtr task;
    Cost optimal;
  };
  std::vector<Case> cases = {
      {"gripper-2", t2r_test::gripper_task(2), 5},
      {"gripper-6", t2r_test::gripper_task(6), 17},
      {"gripper-10", t2r_test::gripper_task(10), 29},
      {"fridge-3-table (conditional effects)", t2r_test::fridge_task({"Apple", "Egg", "Milk"}, {}, false), 8},
      {"fridge-mixed", t2r_test::fridge_task({"Apple"}, {"Egg", "Milk"}, false), 4},
      {"sussman (no symmetry)",
       t2r_test::blocksworld_task("sussman", {"A", "B", "C"}, {{"A", "C"}, {"B"}}, {{"C", "B", "A"}}), 6},
  };
  for (const auto& c : cases) {
    auto g = ground(c.task).value();
    for (HeuristicKind h : {HeuristicKind::Blind, HeuristicKind::LmCut}) {
      INFO(c.name << " with " << to_string(h));
      SearchResult plain = astar_with(g, g.initial_state(), h, false);
      SearchResult sym = astar_with(g, g.initial_state(), h, true);
      REQUIRE(plain.solved());
      REQUIRE(sym.solved());
      CHECK(plain.cost == c.optimal);
      CHECK(sym.cost == c.optimal);
      CHECK(sym.optimal);
      CHECK(g.reaches_goal(g.initial_state(), sym.plan));
      CHECK(sym.statistics.registered_states <= plain.statistics.registered_states);
    }
  }
  // Gripper with 10 balls: blind search registers tens of thousands of states, orbit search a few hundred.
  auto g = ground(t2r_test::gripper_task(10)).value();
  SearchResult plain = astar_with(g, g.initial_state(), HeuristicKind::Blind, false);
  SearchResult sym = astar_with(g, g.initial_state(), HeuristicKind::Blind, true);
  CHECK(plain.statistics.registered_states > 50000);
  CHECK(sym.statistics.registered_states < 1000);
  CHECK(sym.statistics.symmetry_classes == 2);
  CHECK(sym.statistics.symmetric_objects == 12);
}

TEST_CASE("re-planning with symmetry starts from the given state") {
  auto g = ground(t2r_test::gripper_task(6)).value();
  auto& t = g.task();
  auto at = t.domain().find_predicate("at");
  // Two balls already delivered: 4 left to carry, 3*4-1 = 11 steps, plus walking back to room A first.
  State s = g.initial_state();
  for (const char* ball : {"Ball2", "Ball5"}) {
    s.reset(g.find_atom({at, {t.find_object(ball), t.find_object("A")}}));
    s.set(g.find_atom({at, {t.find_object(ball), t.find_object("B")}}));
  }
  SearchResult plain = astar_with(g, s, HeuristicKind::Blind, false);
  SearchResult sym = astar_with(g, s, HeuristicKind::Blind, true);
  REQUIRE(sym.solved());
  CHECK(sym.cost == plain.cost);
  CHECK(sym.cost == 11);
  CHECK(g.reaches_goal(s, sym.plan));
}

TEST_CASE("symmetry is not used with an action filter") {
  auto g = ground(t2r_test::gripper_task(4)).value();
  SearchOptions o;
  o.heuristic = HeuristicKind::Blind;
  o.symmetry = true;
  o.action_filter = [](const State&, ActionId) { return true; };
  SearchResult r = find_plan(g, o);
  REQUIRE(r.solved());
  CHECK(r.cost == 11);
  CHECK(r.statistics.symmetry_classes == 0);
}
