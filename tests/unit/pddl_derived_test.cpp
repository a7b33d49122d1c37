// Derived predicates (PDDL `:derived` axioms): reading (lifted existentials, the errors E204/E205/E213/E214 and
// W154), strata and recursion in the successor function, optimal plans on the shipped instances under
// tasks/pddl/derived/ (costs worked out by hand in each problem's comment), the validator's words, the plan-only
// grounding `t2r validate` uses, and the PDDL round trip.
#include <fstream>
#include <sstream>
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
using engine::search::HeuristicKind;
using engine::search::SearchAlgorithm;
using engine::search::SearchOptions;
using engine::search::SearchStatus;

namespace {

using t2r_test::plan_verdict;

domain::TaskPtr shipped(const std::string& family, const std::string& problem) {
  return t2r_test::shipped_pddl("derived", family, problem);
}

const std::string k_dir = std::string(T2R_SOURCE_DIR) + "/tasks/pddl/derived/";

domain::Expected<domain::DomainPtr> read_domain(const std::string& text) {
  return translators::parse_pddl_domain(domain::make_source("d.pddl", text));
}

std::vector<std::string> codes(const domain::Diagnostics& ds) {
  std::vector<std::string> out;
  for (const auto& d : ds) out.push_back(d.code);
  return out;
}

bool holds(const engine::GroundedTask& g, const engine::State& s, const std::string& pred,
           const std::vector<std::string>& args) {
  domain::GroundAtom a{g.domain().find_predicate(pred), {}};
  for (const auto& n : args) a.args.push_back(g.task().find_object(n));
  return g.holds(a, s);
}

engine::ActionId action(const engine::GroundedTask& g, const std::string& schema,
                        const std::vector<std::string>& args) {
  std::vector<domain::ObjectId> ids;
  for (const auto& n : args) ids.push_back(g.task().find_object(n));
  return g.find_action(g.domain().find_schema(schema), ids);
}

std::vector<engine::ActionCall> calls_of(const engine::GroundedTask& g, const std::vector<engine::ActionId>& plan) {
  std::vector<engine::ActionCall> calls;
  for (auto a : plan) calls.push_back({g.action(a).schema, g.action(a).args});
  return calls;
}

}  // namespace

TEST_CASE("an axiom's outermost exists becomes variables of the axiom, and its strata are ordered") {
  auto task = shipped("reach", "p01");
  const auto& d = task->domain();
  REQUIRE(d.axioms().size() == 2);
  CHECK(d.predicate(d.find_predicate("reachable")).derived);
  CHECK_FALSE(d.is_static(d.find_predicate("reachable")));
  const domain::Axiom& step = d.axioms()[1];
  CHECK(step.arity == 1);
  REQUIRE(step.params.size() == 3);  // ?r, then ?d and ?q lifted out of the exists
  CHECK(step.body.formulas.empty());
  CHECK(step.body.literals.size() == 3);

  auto lights = shipped("lights", "p01");
  const auto& ld = lights->domain();
  REQUIRE(ld.axioms().size() == 2);
  CHECK(ld.predicate(ld.axioms()[0].head).name == "lit");
  CHECK(ld.axioms()[0].stratum == 0);
  CHECK(ld.predicate(ld.axioms()[1].head).name == "dark");
  CHECK(ld.axioms()[1].stratum == 1);  // reads not lit: after it
}

TEST_CASE("derived atoms follow the basic ones in every state: strata and recursion") {
  auto lights = engine::ground(shipped("lights", "p01")).value();
  engine::State s = lights.initial_state();
  CHECK(holds(lights, s, "lit", {"r1"}));
  CHECK(holds(lights, s, "lit", {"r2"}));
  CHECK_FALSE(holds(lights, s, "lit", {"r3"}));
  CHECK(holds(lights, s, "dark", {"r3"}));
  CHECK_FALSE(holds(lights, s, "dark", {"r1"}));
  s = lights.successor(s, action(lights, "switch-off", {"s1"}));
  CHECK(holds(lights, s, "dark", {"r1"}));
  CHECK(holds(lights, s, "dark", {"r2"}));
  CHECK_FALSE(holds(lights, s, "lit", {"r1"}));

  auto reach = engine::ground(shipped("reach", "p01")).value();
  engine::State r = reach.initial_state();
  CHECK(holds(reach, r, "reachable", {"r0"}));
  CHECK_FALSE(holds(reach, r, "reachable", {"r1"}));
  r = reach.successor(r, action(reach, "open", {"d03", "r0", "r3"}));
  r = reach.successor(r, action(reach, "open", {"d23", "r3", "r2"}));
  CHECK(holds(reach, r, "reachable", {"r3"}));
  CHECK(holds(reach, r, "reachable", {"r2"}));  // two doors from the start: the recursion ran to its fixpoint
  CHECK_FALSE(holds(reach, r, "reachable", {"r1"}));
  r = reach.successor(r, action(reach, "close", {"d03"}));
  CHECK_FALSE(holds(reach, r, "reachable", {"r2"}));  // no longer derivable: derived atoms are recomputed
  CHECK_FALSE(holds(reach, r, "reachable", {"r3"}));
}

TEST_CASE("every search finds the hand-computed optimal cost on each shipped instance with derived predicates") {
  struct Case {
    const char* family;
    const char* problem;
    int cost;
  };
  for (const Case& c :
       {Case{"reach", "p01", 2}, Case{"reach", "p02", 5}, Case{"lights", "p01", 2}, Case{"lights", "p02", 3}}) {
    auto task = shipped(c.family, c.problem);
    auto g = engine::ground(task).value();
    for (HeuristicKind h : {HeuristicKind::Blind, HeuristicKind::HMax, HeuristicKind::LmCut}) {
      INFO(c.family << "-" << c.problem << " with A* and " << engine::search::to_string(h));
      SearchOptions o;
      o.heuristic = h;
      auto r = engine::search::find_plan(g, o);
      REQUIRE(r.status == SearchStatus::Solved);
      CHECK(r.cost == c.cost);
      CHECK(r.optimal);
      CHECK(engine::validate_plan(g, g.initial_state(), calls_of(g, r.plan)).valid());
    }
    for (HeuristicKind h : {HeuristicKind::FF, HeuristicKind::LmCount}) {
      INFO(c.family << "-" << c.problem << " with greedy search and " << engine::search::to_string(h));
      SearchOptions o;
      o.algorithm = SearchAlgorithm::GBFS;
      o.heuristic = h;
      auto r = engine::search::find_plan(g, o);
      REQUIRE(r.status == SearchStatus::Solved);
      CHECK(r.cost >= c.cost);
      CHECK(engine::validate_plan(g, g.initial_state(), calls_of(g, r.plan)).valid());
    }
  }
}

TEST_CASE("a plan-only grounding gives the verdicts of the full one with derived predicates") {
  auto task = shipped("reach", "p02");
  auto full = engine::ground(task).value();
  SearchOptions o;
  auto r = engine::search::find_plan(full, o);
  REQUIRE(r.status == SearchStatus::Solved);
  auto plan = calls_of(full, r.plan);
  for (std::size_t cut : {plan.size(), plan.size() - 1}) {  // the whole plan (valid), without its last step (not)
    std::vector<engine::ActionCall> part(plan.begin(), plan.begin() + static_cast<std::ptrdiff_t>(cut));
    engine::GroundingOptions only;
    only.only_actions.emplace();
    for (const auto& c : part) only.only_actions->push_back({c.schema, c.args});
    auto g = engine::ground(task, only).value();
    CHECK(engine::validate_plan(g, g.initial_state(), part).valid() ==
          engine::validate_plan(full, full.initial_state(), part).valid());
    CHECK(engine::validate_plan(g, g.initial_state(), part).valid() == (cut == plan.size()));
  }
}

TEST_CASE("the validator names a derived precondition or goal as derived and proposes no repair for it") {
  auto reach = shipped("reach", "p01");
  const std::string step = plan_verdict(reach, "(open d34 r3 r4)\n");
  CHECK(step.find("reachable(r3) (derived) does not hold") != std::string::npos);
  CHECK(step.find("it needs") == std::string::npos);
  auto lights = shipped("lights", "p01");
  CHECK(plan_verdict(lights, "(switch-on s2)\n") ==
        "Goal not satisfied after 1 step: dark(r1) (derived) does not hold.");
  CHECK(plan_verdict(lights, "(switch-off s1)\n(switch-on s2)\n").find("Plan valid") == 0);
}

TEST_CASE("a domain with derived predicates survives the PDDL round trip") {
  for (const char* family : {"reach", "lights"}) {
    auto task = shipped(family, "p02");
    const std::string written = translators::write_pddl_domain(task->domain());
    CHECK(written.find(":derived-predicates") != std::string::npos);
    auto again = read_domain(written);
    INFO(written << domain::render(again.diagnostics()));
    REQUIRE(again.ok());
    CHECK(again.value()->axioms().size() == task->domain().axioms().size());
    CHECK(translators::write_pddl_domain(*again.value()) == written);
    std::ifstream in(k_dir + family + "-p02.pddl");
    std::stringstream text;
    text << in.rdbuf();
    auto p = translators::parse_pddl_problem(domain::make_source("p02.pddl", text.str()), again.value());
    INFO(domain::render(p.diagnostics()));
    REQUIRE(p.ok());
    auto g = engine::ground(p.value()).value();
    auto r = engine::search::find_plan(g, SearchOptions{});
    REQUIRE(r.status == SearchStatus::Solved);
    CHECK(r.cost == (std::string(family) == "reach" ? 5 : 3));
  }
}

TEST_CASE("wrong derived predicates are refused by name") {
  // An action that changes a derived predicate.
  auto e213 = read_domain(R"((define (domain e) (:requirements :strips :derived-predicates) (:predicates (p) (q))
    (:derived (p) (q)) (:action a :parameters () :precondition () :effect (p))))");
  REQUIRE_FALSE(e213.ok());
  CHECK(codes(e213.diagnostics()) == std::vector<std::string>{"E213"});
  // q needs not r, r needs not p, p needs q: no stratification.
  auto e214 = read_domain(R"((define (domain e) (:requirements :strips :derived-predicates)
    (:predicates (p) (q) (r) (b)) (:derived (p) (q)) (:derived (q) (not (r))) (:derived (r) (and (b) (not (p))))
    (:action a :parameters () :precondition () :effect (b))))");
  REQUIRE_FALSE(e214.ok());
  REQUIRE(codes(e214.diagnostics()) == std::vector<std::string>{"E214"});
  CHECK(e214.diagnostics().items()[0].message.find("cannot be stratified") != std::string::npos);
  // A positive cycle is fine (a least fixpoint), and so is negation of a lower stratum.
  auto fine = read_domain(R"((define (domain e) (:requirements :strips :derived-predicates)
    (:predicates (p) (q) (r) (b)) (:derived (p) (q)) (:derived (q) (p)) (:derived (r) (and (b) (not (p))))
    (:action a :parameters () :precondition () :effect (b))))");
  INFO(domain::render(fine.diagnostics()));
  CHECK(fine.ok());
  // An undeclared head, a head of the wrong arity.
  auto heads = read_domain(R"((define (domain e) (:requirements :strips :derived-predicates) (:predicates (p ?x) (q))
    (:derived (z) (q)) (:derived (p) (q)) (:action a :parameters () :precondition () :effect (q))))");
  REQUIRE_FALSE(heads.ok());
  CHECK(codes(heads.diagnostics()) == std::vector<std::string>{"E204", "E205"});
  // A derived atom in the initial state is ignored with a warning: the axioms alone decide it.
  auto d = read_domain(R"((define (domain e) (:requirements :strips :derived-predicates) (:predicates (p) (q) (b))
    (:derived (p) (q)) (:action a :parameters () :precondition () :effect (b))))");
  REQUIRE(d.ok());
  auto t = translators::parse_pddl_problem(
      domain::make_source("p.pddl", "(define (problem x) (:domain e) (:init (p)) (:goal (b)))"), d.value());
  REQUIRE(t.ok());
  CHECK(codes(t.diagnostics()) == std::vector<std::string>{"W154"});
  auto g = engine::ground(t.value()).value();
  CHECK_FALSE(holds(g, g.initial_state(), "p", {}));
}
