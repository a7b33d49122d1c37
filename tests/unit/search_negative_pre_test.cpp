// Negative preconditions and goals in the relaxed task behind the heuristics: each atom used negatively gets a
// complement "not p" that deletes of p add, so a knife that must not be dirty asks for a wash.
#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "t2r/engine/grounding.hpp"
#include "t2r/engine/search/search.hpp"
#include "t2r_test/action_names.hpp"
#include "t2r_test/models.hpp"

using namespace t2r::domain;
using namespace t2r::engine;
using namespace t2r::engine::search;

using t2r_test::action_named;
using t2r_test::atom;
using t2r_test::v;

namespace {

// chop(x, k): requires not dirty(k); chopped(x), dirty(k).  wash(k): requires dirty(k); not dirty(k).
DomainPtr wash_domain() {
  DomainBuilder b("wash");
  TypeId food = b.add_type("Food");
  TypeId knife = b.add_type("Knife");
  PredicateId dirty = b.add_predicate({"dirty", {{"k", knife}}});
  PredicateId chopped = b.add_predicate({"chopped", {{"x", food}}});
  b.add_schema({"chop",
                {{"x", food}, {"k", knife}},
                {{atom(dirty, {v(1)}, true)}},
                {Effect{{}, {}, {atom(chopped, {v(0)}), atom(dirty, {v(1)})}}}});
  b.add_schema({"wash", {{"k", knife}}, {{atom(dirty, {v(0)})}}, {Effect{{}, {}, {atom(dirty, {v(0)}, true)}}}});
  return std::move(b).build().value();
}

// One knife K, the `foods` to chop; with `clean_goal` the knife must end clean (a negative goal).
TaskPtr wash_task(const std::vector<std::string>& foods, bool knife_dirty, bool clean_goal) {
  DomainPtr d = wash_domain();
  TaskBuilder b(d, "wash");
  ObjectId k = b.add_object("K", d->find_type("Knife"));
  if (knife_dirty) b.add_init({d->find_predicate("dirty"), {k}});
  for (const auto& x : foods) {
    ObjectId o = b.add_object(x, d->find_type("Food"));
    b.add_goal({false, {d->find_predicate("chopped"), {o}}});
  }
  if (clean_goal) b.add_goal({true, {d->find_predicate("dirty"), {k}}});
  return std::move(b).build().value();
}

Cost h_of(HeuristicKind kind, const GroundedTask& g, const State& s) { return make_heuristic(kind, g)->evaluate(s); }

// Every state reachable from the initial one.
std::vector<State> reachable_states(const GroundedTask& g) {
  std::vector<State> out{g.initial_state()};
  std::set<std::vector<std::uint64_t>> seen{out[0].words()};
  for (std::size_t i = 0; i < out.size(); ++i) {
    for (ActionId a : g.applicable_actions(out[i])) {
      State t = g.successor(out[i], a);
      if (seen.insert(t.words()).second) out.push_back(t);
    }
  }
  return out;
}

}  // namespace

TEST_CASE("h_max, LM-cut and h_FF count the wash that a negative precondition needs") {
  // The knife starts dirty: wash(K), chop(A, K). Without complements every heuristic saw only the chop.
  auto g = ground(wash_task({"A"}, true, false)).value();
  const State s = g.initial_state();
  CHECK(h_of(HeuristicKind::HMax, g, s) == 2);
  CHECK(h_of(HeuristicKind::LmCut, g, s) == 2);
  auto ff = make_heuristic(HeuristicKind::FF, g);
  std::vector<ActionId> preferred;
  CHECK(ff->evaluate(s, &preferred) == 2);
  CHECK(preferred == std::vector<ActionId>{action_named(g, "wash(K)")});
}

TEST_CASE("a complement holds in every state where its atom is false") {
  // A clean knife: "not dirty(K)" is true in the start state, so the chop alone is counted (not a wash, not a dead
  // end).
  auto g = ground(wash_task({"A"}, false, false)).value();
  for (HeuristicKind kind : {HeuristicKind::HMax, HeuristicKind::LmCut, HeuristicKind::FF, HeuristicKind::LmCount})
    CHECK(h_of(kind, g, g.initial_state()) == 1);
}

TEST_CASE("a negative goal is a goal on the complement atom") {
  // After the chop only the wash is left; the goal not dirty(K) used to be dropped (h = 0 off the goal).
  auto g = ground(wash_task({"A"}, false, true)).value();
  const State s = g.successor(g.initial_state(), action_named(g, "chop(A, K)"));
  REQUIRE_FALSE(g.is_goal(s));
  for (HeuristicKind kind : {HeuristicKind::HMax, HeuristicKind::LmCut, HeuristicKind::FF, HeuristicKind::LmCount})
    CHECK(h_of(kind, g, s) == 1);
}

TEST_CASE("the landmark count prefers the wash that reaches a negative goal") {
  auto g = ground(wash_task({"A"}, false, true)).value();
  const State s = g.successor(g.initial_state(), action_named(g, "chop(A, K)"));
  auto h = make_heuristic(HeuristicKind::LmCount, g);
  std::vector<ActionId> preferred;
  CHECK(h->evaluate(s, &preferred) == 1);
  CHECK(preferred == std::vector<ActionId>{action_named(g, "wash(K)")});
}

TEST_CASE("with complements h_max and LM-cut stay admissible and A* with LM-cut finds the optimum") {
  // Three foods, a dirty knife that must end clean: wash before each chop and after the last, 7 steps.
  auto g = ground(wash_task({"A", "B", "C"}, true, true)).value();
  // Each chop and the first wash are landmarks of their own; a relaxed plan needs one wash.
  CHECK(h_of(HeuristicKind::LmCut, g, g.initial_state()) == 4);
  CHECK(h_of(HeuristicKind::FF, g, g.initial_state()) == 4);
  CHECK(h_of(HeuristicKind::HMax, g, g.initial_state()) == 2);
  SearchOptions blind;
  blind.heuristic = HeuristicKind::Blind;
  for (const State& s : reachable_states(g)) {
    const SearchResult opt = plan_from(g, s, blind);
    REQUIRE(opt.solved());
    CHECK(h_of(HeuristicKind::HMax, g, s) <= opt.cost);
    CHECK(h_of(HeuristicKind::LmCut, g, s) <= opt.cost);
  }
  SearchOptions lmcut;
  lmcut.heuristic = HeuristicKind::LmCut;
  for (bool symmetry : {false, true}) {
    lmcut.symmetry = symmetry;
    const SearchResult r = find_plan(g, lmcut);
    REQUIRE(r.solved());
    CHECK(r.optimal);
    CHECK(r.cost == 7);
    CHECK(g.reaches_goal(g.initial_state(), r.plan));
  }
}
