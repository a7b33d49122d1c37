// Action costs read from static functions (`(increase (total-cost) (road-length ?from ?to))`), as in the IPC
// optimal tracks since 2008: parsing, the checks, the cost of each ground action, optimal search, round trips.
#include <string>

#include <catch2/catch.hpp>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/engine/grounding.hpp"
#include "t2r/engine/search/search.hpp"
#include "t2r/engine/validator.hpp"
#include "t2r/translators/pddl.hpp"

using namespace t2r;
using engine::search::HeuristicKind;
using engine::search::SearchAlgorithm;
using engine::search::SearchOptions;
using engine::search::SearchStatus;

namespace {

const char* k_domain = R"((define (domain roads)
  (:requirements :strips :typing :action-costs)
  (:types place)
  (:predicates (at ?p - place) (road ?a ?b - place))
  (:functions (total-cost) - number (road-length ?a ?b - place) - number)
  (:action drive :parameters (?from ?to - place)
    :precondition (and (at ?from) (road ?from ?to))
    :effect (and (not (at ?from)) (at ?to) (increase (total-cost) (road-length ?from ?to))))))";

// Two roads of two steps from a to d, through b1 or b2, which look alike but cost 11 and 6; and a road of three
// steps through c and e that costs 3. The cheapest plan is the longest, and b1 and b2 are not interchangeable.
const char* k_problem = R"((define (problem trip) (:domain roads)
  (:objects a b1 b2 c e d - place)
  (:init (at a) (road a b1) (road b1 d) (road a b2) (road b2 d) (road a c) (road c e) (road e d)
    (= (road-length a b1) 1) (= (road-length b1 d) 10) (= (road-length a b2) 3) (= (road-length b2 d) 3)
    (= (road-length a c) 1) (= (road-length c e) 1) (= (road-length e d) 1) (= (total-cost) 0))
  (:goal (at d))
  (:metric minimize (total-cost))))";

domain::DomainPtr roads_domain(const std::string& text = k_domain) {
  auto d = translators::parse_pddl_domain(domain::make_source("roads.pddl", text));
  INFO(domain::render(d.diagnostics()));
  REQUIRE(d.ok());
  return d.value();
}

domain::TaskPtr roads_task(const domain::DomainPtr& d, const std::string& text = k_problem) {
  auto t = translators::parse_pddl_problem(domain::make_source("trip.pddl", text), d);
  INFO(domain::render(t.diagnostics()));
  REQUIRE(t.ok());
  return t.value();
}

std::string first_error(const domain::Diagnostics& ds) {
  for (const auto& d : ds) {
    if (d.severity == domain::Severity::Error)
      return domain::location_string(d.range) + ": " + d.code + ": " + d.message;
  }
  return "";
}

std::string domain_error(const std::string& text) {
  auto d = translators::parse_pddl_domain(domain::make_source("d.pddl", text));
  CHECK_FALSE(d.ok());
  return first_error(d.diagnostics());
}

std::string problem_error(const std::string& init) {
  auto t = translators::parse_pddl_problem(
      domain::make_source("p.pddl", "(define (problem p) (:domain roads) (:objects a b - place)\n(:init (at a) " +
                                        init + ")\n(:goal (at b)))"),
      roads_domain());
  CHECK_FALSE(t.ok());
  return first_error(t.diagnostics());
}

}  // namespace

TEST_CASE("an action's cost is the value the task gives its cost function") {
  auto d = roads_domain();
  REQUIRE(d->functions().size() == 1);
  CHECK(d->functions()[0].name == "road-length");
  CHECK(d->functions()[0].params.size() == 2);
  const auto drive = d->find_schema("drive");
  CHECK(d->schema(drive).cost_function == d->find_function("road-length"));
  CHECK_FALSE(d->unit_cost());

  auto t = roads_task(d);
  const auto a = t->find_object("a"), b1 = t->find_object("b1"), d_ = t->find_object("d");
  CHECK(t->action_cost(drive, {a, b1}) == 1u);
  CHECK(t->action_cost(drive, {b1, d_}) == 10u);
  CHECK(t->action_cost(drive, {b1, a}) == std::nullopt);  // no value: the action cannot be applied

  auto g = engine::ground(t);
  REQUIRE(g.ok());
  CHECK(g.diagnostics().empty());
  for (const auto& ga : g.value().actions()) CHECK(ga.cost == *t->action_cost(ga.schema, ga.args));
}

TEST_CASE("A* finds the cheapest plan with costs from functions, not the shortest") {
  auto g = engine::ground(roads_task(roads_domain())).value();
  CHECK_FALSE(engine::search::is_unit_cost(g));
  for (bool symmetry : {false, true}) {
    for (HeuristicKind h : {HeuristicKind::Blind, HeuristicKind::HMax, HeuristicKind::LmCut}) {
      INFO(engine::search::to_string(h) << (symmetry ? " with symmetry" : ""));
      SearchOptions o;
      o.heuristic = h;
      o.symmetry = symmetry;
      auto r = engine::search::find_plan(g, o);
      REQUIRE(r.status == SearchStatus::Solved);
      CHECK(r.cost == 3);
      CHECK(r.plan.size() == 3);
      CHECK(r.optimal);
    }
  }
  SearchOptions greedy;
  greedy.algorithm = SearchAlgorithm::GBFS;
  greedy.heuristic = HeuristicKind::FF;
  auto r = engine::search::find_plan(g, greedy);
  REQUIRE(r.status == SearchStatus::Solved);
  std::vector<engine::ActionCall> calls;
  for (auto a : r.plan) calls.push_back({g.action(a).schema, g.action(a).args});
  auto v = engine::validate_plan(g, g.initial_state(), calls);
  CHECK(v.valid());
  CHECK(v.cost == static_cast<std::uint64_t>(r.cost));
}

TEST_CASE("an action whose cost has no value is left out, with a warning that names it") {
  std::string problem = k_problem;
  problem.replace(problem.find("(= (road-length e d) 1)"), std::string("(= (road-length e d) 1)").size(), "");
  auto g = engine::ground(roads_task(roads_domain(), problem));
  REQUIRE(g.ok());
  REQUIRE(g.diagnostics().size() == 1);
  const auto& w = *g.diagnostics().begin();
  CHECK(w.code == "W501");
  CHECK(w.message ==
        "task 'trip': drive(e, d) cannot be applied: its cost (road-length e d) has no value in the "
        "initial state");
  // A plan through the action says why it cannot be applied.
  const auto& task = g.value().task();
  const auto drive = task.domain().find_schema("drive");
  std::vector<engine::ActionCall> calls{{drive, {task.find_object("a"), task.find_object("c")}},
                                        {drive, {task.find_object("c"), task.find_object("e")}},
                                        {drive, {task.find_object("e"), task.find_object("d")}}};
  auto v = engine::validate_plan(g.value(), g.value().initial_state(), calls);
  CHECK(v.verdict == engine::PlanVerdict::StepFailed);
  CHECK(v.failure.step == 2);
  CHECK(v.failure.unsatisfied.empty());
  CHECK(v.failure.undefined_cost == "(road-length e d)");
  // b1 and b2 differ only in their road lengths: symmetry must not take them for interchangeable (that would
  // give 1 + 3 = 4).
  for (bool symmetry : {false, true}) {
    SearchOptions o;
    o.symmetry = symmetry;
    auto r = engine::search::find_plan(g.value(), o);
    REQUIRE(r.status == SearchStatus::Solved);
    CHECK(r.cost == 6);  // through b2
    CHECK(r.statistics.symmetry_classes == 0);
  }
}

TEST_CASE("costs from functions survive writing the task as PDDL and reading it back") {
  auto d = roads_domain();
  auto t = roads_task(d);
  const std::string domain_text = translators::write_pddl_domain(*d);
  CHECK(domain_text.find("(road-length ?a - place ?b - place) - number") != std::string::npos);
  CHECK(domain_text.find("(increase (total-cost) (road-length ?from ?to))") != std::string::npos);
  auto d2 = roads_domain(domain_text);
  const std::string problem_text = translators::write_pddl_problem(*t);
  CHECK(problem_text.find("(= (road-length b1 d) 10)") != std::string::npos);
  auto t2 = roads_task(d2, problem_text);
  CHECK(t2->function_values().size() == t->function_values().size());
  auto r = engine::search::find_plan(engine::ground(t2).value(), SearchOptions{});
  REQUIRE(r.status == SearchStatus::Solved);
  CHECK(r.cost == 3);
}

TEST_CASE("cost functions: bad input gets a located diagnostic") {
  const std::string head =
      "(define (domain roads) (:requirements :typing :action-costs) (:types place)\n"
      "(:predicates (at ?p - place)) (:functions (total-cost) - number (len ?a ?b - place) - number)\n";
  auto drive = [&](const std::string& cost) {
    return head + "(:action drive :parameters (?x ?y - place) :precondition (at ?x)\n :effect (and (at ?y) " + cost +
           ")))";
  };
  CHECK(domain_error(drive("(increase (total-cost) (lenn ?x ?y))")) == "d.pddl:4:47: E204: unknown function 'lenn'");
  CHECK(domain_error(drive("(increase (total-cost) (len ?x))")) ==
        "d.pddl:4:46: E205: function 'len' takes 2 argument(s), 1 given");
  CHECK(domain_error(drive("(increase (total-cost) (len ?x ?z))")) == "d.pddl:4:54: E207: undefined variable '?z'");
  CHECK(domain_error(drive("(increase (total-cost) (+ (len ?x ?y) 1))")) ==
        "d.pddl:4:46: E155: only a number or one function such as '(road-length ?a ?b)' is supported as a cost");
  CHECK(domain_error(drive("(increase (len ?x ?y) 1)")) ==
        "d.pddl:4:33: E155: function 'len' is changed by an action; functions may only give action costs");
  CHECK(domain_error(head + "(:functions (len ?c - place) - number))") ==
        "d.pddl:3:14: E201: duplicate function 'len'");

  CHECK(problem_error("(= (road-length a q) 1)") == "p.pddl:2:33: E210: undeclared object 'q' in a function value");
  CHECK(problem_error("(= (road-lenght a b) 1)") == "p.pddl:2:19: E204: unknown function 'road-lenght'");
  CHECK(problem_error("(= (road-length a b) 1.5)") ==
        "p.pddl:2:36: E153: expected a non-negative integer value of 'road-length' (action costs are whole numbers), "
        "found '1.5'");
  CHECK(problem_error("(= (road-length a b) -2)") ==
        "p.pddl:2:36: E153: expected a non-negative integer value of 'road-length' (action costs are whole numbers), "
        "found '-2'");
  CHECK(problem_error("(= (road-length a b) 1) (= (road-length a b) 2)") ==
        "p.pddl:2:39: E201: '(road-length a b)' is given two values, 1 and 2");
  CHECK(problem_error("(= (road-length a) 1)") ==
        "p.pddl:2:15: E205: function 'road-length' takes 2 argument(s), 1 given");
}
