#include <catch2/catch.hpp>

#include "t2r/translators/pddl.hpp"
#include "t2r_test/pddl_helpers.hpp"

using namespace t2r::domain;
using t2r::translators::parse_pddl_domain;
using t2r::translators::parse_pddl_problem;

TEST_CASE("PDDL blocksworld domain and problem are read") {
  auto d = parse_pddl_domain(t2r_test::pddl_fixture("blocksworld-domain.pddl"));
  REQUIRE(d.ok());
  INFO(render(d.diagnostics()));
  CHECK(d.diagnostics().empty());
  const Domain& dom = *d.value();
  CHECK(dom.name() == "BlocksWorld");
  CHECK(dom.predicates().size() == 5);
  REQUIRE(dom.schemas().size() == 4);
  const Schema& unstack = dom.schema(dom.find_schema("UNSTACK"));
  CHECK(unstack.params.size() == 2);
  CHECK(dom.type(unstack.params[0].type).name == "block");
  CHECK(unstack.precondition.literals.size() == 3);
  REQUIRE(unstack.effects.size() == 1);
  CHECK(unstack.effects[0].literals.size() == 5);
  CHECK(unstack.effects[0].literals[2].negated);
  CHECK(unstack.cost == 1);

  auto t = parse_pddl_problem(t2r_test::pddl_fixture("blocksworld-p01.pddl"), d.value());
  INFO(render(t.diagnostics()));
  REQUIRE(t.ok());
  CHECK(t.value()->name() == "BW-3");
  CHECK(t.value()->objects().size() == 3);
  CHECK(t.value()->init().size() == 6);
  CHECK(t.value()->goal().size() == 2);
  CHECK(t.value()->to_string(t.value()->goal()[0]) == "on(A, B)");
}

TEST_CASE("PDDL negative preconditions and equality") {
  auto d = parse_pddl_domain(t2r_test::pddl_fixture("gripper-domain.pddl"));
  REQUIRE(d.ok());
  const Domain& dom = *d.value();
  CHECK(dom.has_negative_preconditions() == false);  // only a negated equality
  CHECK(dom.has_equality());
  const Schema& move = dom.schema(dom.find_schema("move"));
  REQUIRE(move.precondition.literals.size() == 2);
  CHECK(move.precondition.literals[1].kind == Literal::Kind::Equality);
  CHECK(move.precondition.literals[1].negated);
  CHECK(move.params[1].name == "to");
}

TEST_CASE("PDDL conditional effects, constants and action costs") {
  auto d = parse_pddl_domain(t2r_test::pddl_fixture("briefcase-domain.pddl"));
  INFO(render(d.diagnostics()));
  REQUIRE(d.ok());
  const Domain& dom = *d.value();
  CHECK(dom.has_conditional_effects());
  REQUIRE(dom.constants().size() == 1);
  CHECK(dom.constants()[0].name == "home");
  const Schema& move = dom.schema(dom.find_schema("move-bc"));
  CHECK(move.cost == 3);
  REQUIRE(move.effects.size() == 2);
  CHECK(!move.effects[0].conditional());
  CHECK(move.effects[0].literals.size() == 2);
  const Effect& fe = move.effects[1];
  REQUIRE(fe.forall.size() == 1);
  CHECK(fe.forall[0].name == "p");
  REQUIRE(fe.when.literals.size() == 1);
  CHECK(fe.when.literals[0].args[0] == Term::variable(2));  // after ?from ?to
  CHECK(fe.literals.size() == 2);
  CHECK(dom.schema(dom.find_schema("put-in")).cost == 1);
  CHECK(dom.schema(dom.find_schema("take-out")).cost == 0);  // :action-costs without an increase costs nothing
  const Schema& leave = dom.schema(dom.find_schema("leave-home"));
  CHECK(leave.cost == 2);
  REQUIRE(leave.precondition.literals.size() == 1);
  CHECK(leave.precondition.literals[0].args[0] == Term::constant(ObjectId{0}));

  auto t = parse_pddl_problem(t2r_test::pddl_fixture("briefcase-p01.pddl"), d.value());
  INFO(render(t.diagnostics()));
  REQUIRE(t.ok());
  CHECK(t.value()->objects().size() == 4);  // the constant first
  CHECK(t.value()->objects()[0].name == "home");
  REQUIRE(t.value()->goal().size() == 2);
  CHECK(t.value()->goal()[1].negated);
}

TEST_CASE("PDDL either types become groups") {
  auto d = parse_pddl_domain(t2r_test::pddl_fixture("either-domain.pddl"));
  INFO(render(d.diagnostics()));
  REQUIRE(d.ok());
  const Domain& dom = *d.value();
  TypeId either = dom.find_type("either-truck-airplane");
  REQUIRE(either.valid());
  CHECK(dom.is_subtype(dom.find_type("truck"), either));
  CHECK(dom.is_subtype(dom.find_type("airplane"), either));
  CHECK(!dom.is_subtype(dom.find_type("package"), either));
  const Schema& refuel = dom.schema(dom.find_schema("refuel"));
  CHECK(refuel.params[0].type == either);
  TypeId three = dom.find_type("either-truck-airplane-package");
  REQUIRE(three.valid());
  CHECK(dom.predicate(dom.find_predicate("at")).params[0].type == three);

  auto t = parse_pddl_problem(t2r_test::pddl_fixture("either-p01.pddl"), d.value());
  INFO(render(t.diagnostics()));
  REQUIRE(t.ok());
  CHECK(t.value()->is_of_type(t.value()->find_object("a1"), either));
}

TEST_CASE("PDDL untyped domains put everything in object") {
  auto d = parse_pddl_domain(t2r_test::pddl_fixture("untyped-domain.pddl"));
  INFO(render(d.diagnostics()));
  REQUIRE(d.ok());
  const Domain& dom = *d.value();
  CHECK(dom.types().size() == 1);
  CHECK(dom.schema(dom.find_schema("pick")).params[2].type == Domain::object_type());
  auto t = parse_pddl_problem(t2r_test::pddl_fixture("untyped-p01.pddl"), d.value());
  INFO(render(t.diagnostics()));
  REQUIRE(t.ok());
  CHECK(t.value()->objects().size() == 4);
  CHECK(t.value()->object(ObjectId{0}).type == Domain::object_type());
}

TEST_CASE("PDDL names are case-insensitive but keep the author's spelling") {
  auto d = parse_pddl_domain(make_source("d.pddl", R"((DEFINE (DOMAIN Kitchen)
  (:REQUIREMENTS :STRIPS :TYPING)
  (:TYPES Apple - Fruit Fruit)
  (:PREDICATES (Clean ?X - FRUIT))
  (:ACTION Wash :PARAMETERS (?A - apple) :PRECONDITION (AND) :EFFECT (CLEAN ?a))))"));
  INFO(render(d.diagnostics()));
  REQUIRE(d.ok());
  CHECK(d.value()->find_type("fruit").valid());
  CHECK(d.value()->type(d.value()->find_type("apple")).name == "Apple");
  CHECK(d.value()->schema(SchemaId{0}).name == "Wash");
  CHECK(d.value()->predicate(PredicateId{0}).name == "Clean");
}

TEST_CASE("PDDL: a '?' starts a variable right after a name, as in the IPC's zenotravel (`(aircraft?a)`)") {
  auto d = parse_pddl_domain(make_source("zeno.pddl", R"((define (domain zeno)
    (:requirements :strips)
    (:predicates (aircraft ?x) (at ?x ?c) (city ?c))
    (:action fly :parameters (?a ?c1 ?c2)
      :precondition (and (aircraft?a) (city ?c1)(city?c2) (at?a?c1))
      :effect (and (at ?a ?c2) (not (at ?a ?c1))))))"));
  INFO(render(d.diagnostics()));
  REQUIRE(d.ok());
  CHECK(d.diagnostics().empty());
  const Domain& dom = *d.value();
  const Schema& fly = dom.schema(dom.find_schema("fly"));
  REQUIRE(fly.precondition.literals.size() == 4);
  CHECK(dom.predicate(fly.precondition.literals[0].predicate).name == "aircraft");
  CHECK(fly.precondition.literals[0].args[0].index == 0);
  const Literal& at = fly.precondition.literals[3];
  CHECK(dom.predicate(at.predicate).name == "at");
  REQUIRE(at.args.size() == 2);
  CHECK(at.args[0].index == 0);
  CHECK(at.args[1].index == 1);
  auto t = parse_pddl_problem(
      make_source("zeno-p.pddl", "(define (problem p) (:domain zeno) (:objects plane1 c1 c2) (:init (aircraft plane1) "
                                 "(city c1)(city c2) (at plane1 c1)) (:goal (at plane1 c2)))"),
      d.value());
  INFO(render(t.diagnostics()));
  REQUIRE(t.ok());
  CHECK(t.value()->init().size() == 4);
}
