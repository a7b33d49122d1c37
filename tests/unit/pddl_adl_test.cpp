// ADL conditions (or, imply, exists, forall, negated compounds) in preconditions, effect conditions and goals: the
// reader's negation normal form, the grounder's alternatives, optimal plans on the shipped instances under
// tasks/pddl/adl/ (costs worked out by hand in each problem's comment), the validator's explanations, round trips.
#include <string>

#include <catch2/catch.hpp>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/engine/grounding.hpp"
#include "t2r/engine/plan_verifier.hpp"
#include "t2r/engine/search/search.hpp"
#include "t2r/engine/validator.hpp"
#include "t2r/translators/load.hpp"
#include "t2r/translators/pddl.hpp"
#include "t2r/translators/plan.hpp"
#include "t2r_test/pddl_tasks.hpp"

using namespace t2r;
using domain::Formula;
using engine::search::HeuristicKind;
using engine::search::SearchAlgorithm;
using engine::search::SearchOptions;
using engine::search::SearchStatus;

namespace {

using t2r_test::plan_verdict;

domain::TaskPtr shipped(const std::string& family, const std::string& problem) {
  return t2r_test::shipped_pddl("adl", family, problem);
}

domain::DomainPtr domain_from(const std::string& text) {
  auto d = translators::parse_pddl_domain(domain::make_source("d.pddl", text));
  INFO(domain::render(d.diagnostics()));
  REQUIRE(d.ok());
  return d.value();
}

domain::Expected<domain::TaskPtr> problem_from(const domain::DomainPtr& d, const std::string& text) {
  return translators::parse_pddl_problem(domain::make_source("p.pddl", text), d);
}

std::string first_error(const domain::Diagnostics& ds) {
  for (const auto& d : ds)
    if (d.severity == domain::Severity::Error) return d.code + ": " + d.message;
  return "";
}

// Two fluent ways to be allowed through: one ground action per alternative.
const char* k_pass = R"((define (domain pass)
  (:requirements :strips :typing :disjunctive-preconditions)
  (:types gate)
  (:predicates (badge) (escort) (through ?g - gate) (get-badge-allowed))
  (:action get-badge :parameters () :precondition (get-badge-allowed) :effect (badge))
  (:action call-escort :parameters () :precondition () :effect (escort))
  (:action pass :parameters (?g - gate) :precondition (or (badge) (escort))
    :effect (and (through ?g) (not (badge)) (not (escort))))))";

}  // namespace

TEST_CASE("ADL conditions are read into negation normal form") {
  auto d = domain_from(R"((define (domain n) (:requirements :adl :typing) (:types t)
    (:predicates (p ?x - t) (q ?x - t) (r))
    (:action a :parameters (?x - t)
      :precondition (and (p ?x) (not (and (q ?x) (r))) (imply (r) (forall (?y - t) (not (exists (?z - t) (q ?z))))))
      :effect (r))))");
  const auto& pre = d->schema(d->find_schema("a")).precondition;
  REQUIRE(pre.literals.size() == 1);  // (p ?x): the plain literal stays a literal
  REQUIRE(pre.formulas.size() == 2);
  // (not (and (q ?x) (r))) -> (or (not (q ?x)) (not (r)))
  const Formula& f0 = pre.formulas[0];
  CHECK(f0.kind == Formula::Kind::Or);
  REQUIRE(f0.parts.size() == 2);
  CHECK(f0.parts[0].literal.negated);
  CHECK(f0.parts[1].literal.negated);
  // (imply (r) (forall ?y (not (exists ?z (q ?z))))) -> (or (not (r)) (forall ?y (forall ?z (not (q ?z)))))
  const Formula& f1 = pre.formulas[1];
  CHECK(f1.kind == Formula::Kind::Or);
  REQUIRE(f1.parts.size() == 2);
  CHECK(f1.parts[0].literal.negated);
  const Formula& all_y = f1.parts[1];
  CHECK(all_y.kind == Formula::Kind::Forall);
  REQUIRE(all_y.parts.size() == 1);
  const Formula& all_z = all_y.parts[0];
  CHECK(all_z.kind == Formula::Kind::Forall);  // a negated exists
  REQUIRE(all_z.vars.size() == 1);
  CHECK(all_z.parts[0].literal.negated);
  // ?x is variable 0, ?y is 1, ?z is 2: numbered after every variable in scope.
  CHECK(all_z.parts[0].literal.args[0].index == 2);
}

TEST_CASE("A* finds the hand-computed optimal cost on each shipped ADL instance") {
  struct Case {
    const char* family;
    const char* problem;
    int cost;
  };
  for (const Case& c :
       {Case{"doors", "p01", 5}, Case{"doors", "p02", 2}, Case{"signal", "p01", 3}, Case{"launch", "p01", 5},
        Case{"launch", "p02", 5}, Case{"orders", "p01", 3}, Case{"orders", "p02", 5}}) {
    auto task = shipped(c.family, c.problem);
    auto g = engine::ground(task).value();
    for (HeuristicKind h : {HeuristicKind::Blind, HeuristicKind::HMax, HeuristicKind::LmCut}) {
      INFO(c.family << "-" << c.problem << " with " << engine::search::to_string(h));
      SearchOptions o;
      o.heuristic = h;
      auto r = engine::search::find_plan(g, o);
      REQUIRE(r.status == SearchStatus::Solved);
      CHECK(r.cost == c.cost);
      CHECK(r.optimal);
      std::vector<engine::ActionCall> calls;
      for (auto a : r.plan) calls.push_back({g.action(a).schema, g.action(a).args});
      CHECK(engine::validate_plan(g, g.initial_state(), calls).valid());
    }
  }
}

TEST_CASE("a disjunction of fluent alternatives grounds to one action per alternative, under one name") {
  auto d = domain_from(k_pass);
  auto t = problem_from(d, R"((define (problem p) (:domain pass) (:objects g1 - gate) (:init (get-badge-allowed))
    (:goal (through g1))))");
  REQUIRE(t.ok());
  auto g = engine::ground(t.value()).value();
  const auto pass = d->find_schema("pass");
  const auto g1 = t.value()->find_object("g1");
  const auto first = g.find_action(pass, {g1});
  REQUIRE(first.valid());
  REQUIRE(first.index() + 1 < g.num_actions());  // its variants follow it
  const auto& a = g.action(first);
  const auto& b = g.action(engine::ActionId{static_cast<std::uint32_t>(first.index() + 1)});
  CHECK(b.schema == pass);
  CHECK(b.args == a.args);
  CHECK(a.pre_pos != b.pre_pos);
  // Either way through is one step: the optimal plan calls the escort (or gets the badge), then passes.
  SearchOptions o;
  auto r = engine::search::find_plan(g, o);
  REQUIRE(r.status == SearchStatus::Solved);
  CHECK(r.cost == 2);
  // The validator takes whichever variant applies in the state it is in.
  CHECK(plan_verdict(t.value(), "(call-escort)\n(pass g1)\n") == "Plan valid: 2 steps, cost 2, the goal holds.");
  CHECK(plan_verdict(t.value(), "(get-badge)\n(pass g1)\n") == "Plan valid: 2 steps, cost 2, the goal holds.");
  CHECK(plan_verdict(t.value(), "(pass g1)\n") ==
        "Plan failed to execute: step 1, pass(g1), is not executable: (badge() or escort()) does not hold.");
}

TEST_CASE("the validator explains a failed ADL precondition by the alternative, object and binding that fail") {
  CHECK(plan_verdict(shipped("launch", "p01"), "(load p1 pad)\n(launch)\n") ==
        "Plan failed to execute: step 2, launch(), is not executable: in(p2) (for ?p = p2, and for 1 other object) "
        "does not hold (it needs: set in(p2) to true).");
  // locked(r2, r3) is static: only the key can make the move possible.
  CHECK(plan_verdict(shipped("doors", "p01"), "(move r1 r2)\n(move r2 r3)\n") ==
        "Plan failed to execute: step 2, move(r2, r3), is not executable: has-key() does not hold (it needs: set "
        "has-key() to true).");
  CHECK(plan_verdict(shipped("signal", "p01"), "(signal l2)\n") ==
        "Plan failed to execute: step 1, signal(l2), is not executable: robot-at(?r, l2) for some ?r - robot (false "
        "for each of the 2) does not hold.");
  // (imply (includes o1 p2) (made p2)): includes is static and true, so made(p2) is what is missing.
  CHECK(plan_verdict(shipped("orders", "p01"), "(make p1)\n(ship o1)\n") ==
        "Plan failed to execute: step 2, ship(o1), is not executable: made(p2) (for ?p = p2) does not hold (it "
        "needs: set made(p2) to true).");
}

TEST_CASE("a goal with quantifiers becomes the conjunction it stands for over the task's objects") {
  auto t = shipped("launch", "p02");
  std::vector<std::string> goal;
  for (const auto& l : t->goal()) goal.push_back(t->to_string(l));
  CHECK(goal == std::vector<std::string>{"rocket-at(pad)", "in(p1)", "in(p2)", "in(p3)"});
  // Static facts decide an implication: only the orders that include p3 must be shipped.
  auto d = shipped("orders", "p01")->domain_ptr();
  auto only = problem_from(d, R"((define (problem q) (:domain adl-orders) (:objects o1 o2 - order p1 p2 p3 - product)
    (:init (includes o1 p1) (includes o2 p3))
    (:goal (forall (?o - order) (imply (includes ?o p3) (shipped ?o))))))");
  REQUIRE(only.ok());
  REQUIRE(only.value()->goal().size() == 1);
  CHECK(only.value()->to_string(only.value()->goal()[0]) == "shipped(o2)");
}

TEST_CASE("a goal that stays a disjunction is refused by name") {
  auto d = shipped("signal", "p01")->domain_ptr();
  auto t = problem_from(d, R"((define (problem q) (:domain adl-signal) (:objects a b - robot l1 l2 - place)
    (:init (robot-at a l1) (robot-at b l2) (link l1 l2) (link l2 l1))
    (:goal (exists (?r - robot) (robot-at ?r l2)))))");
  CHECK_FALSE(t.ok());
  CHECK(first_error(t.diagnostics()) ==
        "E155: a goal with alternatives is not supported: expanded over the objects and with the static facts "
        "decided, 2 alternatives remain");
}

TEST_CASE("ADL domains write back to PDDL that reads as the same model") {
  for (const char* family : {"doors", "signal", "launch", "orders"}) {
    INFO(family);
    auto d = shipped(family, "p01")->domain_ptr();
    const std::string text = translators::write_pddl_domain(*d);
    auto back = translators::parse_pddl_domain(domain::make_source("again.pddl", text));
    INFO(text << domain::render(back.diagnostics()));
    REQUIRE(back.ok());
    for (std::size_t s = 0; s < d->schemas().size(); ++s)
      CHECK(back.value()->schemas()[s].precondition == d->schemas()[s].precondition);
    CHECK(translators::write_pddl_domain(*back.value()) == text);
  }
}

TEST_CASE("a condition with too many alternatives is refused when grounding, naming the action") {
  // (or (a ?x) (b ?x)) for each of 9 objects under a forall: 2^9 = 512 alternatives.
  auto d = domain_from(R"((define (domain big) (:requirements :adl :typing) (:types t)
    (:predicates (a ?x - t) (b ?x - t) (done))
    (:action finish :parameters () :precondition (forall (?x - t) (or (a ?x) (b ?x))) :effect (done))
    (:action make-a :parameters (?x - t) :precondition () :effect (a ?x))
    (:action make-b :parameters (?x - t) :precondition () :effect (b ?x))))");
  auto t = problem_from(d, R"((define (problem p) (:domain big) (:objects o1 o2 o3 o4 o5 o6 o7 o8 o9 - t) (:init)
    (:goal (done))))");
  REQUIRE(t.ok());
  auto g = engine::ground(t.value());
  CHECK_FALSE(g.ok());
  CHECK(first_error(g.diagnostics()) ==
        "E506: a condition of finish() has more than 256 alternatives once its quantifiers are expanded over the "
        "objects of task 'p'");
}
