#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>

#include "t2r/translators/native_parser.hpp"
#include "t2r/translators/pddl.hpp"
#include "t2r_test/model_equal.hpp"
#include "t2r_test/models.hpp"
#include "t2r_test/pddl_helpers.hpp"

using namespace t2r::domain;
using t2r::translators::parse_pddl_domain;
using t2r::translators::parse_pddl_problem;
using t2r::translators::write_pddl_domain;
using t2r::translators::write_pddl_problem;

namespace {

// Model -> PDDL -> model, and the PDDL text is a fixed point of the second round.
TaskPtr round_trip(const Task& task) {
  std::string dtext = write_pddl_domain(task.domain());
  std::string ptext = write_pddl_problem(task);
  INFO(dtext);
  INFO(ptext);
  auto d = parse_pddl_domain(make_source("out-domain.pddl", dtext));
  INFO(render(d.diagnostics()));
  REQUIRE(d.ok());
  CHECK(d.diagnostics().empty());
  CHECK(t2r_test::domain_difference(task.domain(), *d.value()) == "");
  auto t = parse_pddl_problem(make_source("out-problem.pddl", ptext), d.value());
  INFO(render(t.diagnostics()));
  REQUIRE(t.ok());
  CHECK(t.diagnostics().empty());
  CHECK(t2r_test::task_difference(task, *t.value()) == "");
  CHECK(write_pddl_domain(*d.value()) == dtext);
  CHECK(write_pddl_problem(*t.value()) == ptext);
  return t.value();
}

void fixture_round_trip(const std::string& domain_file, const std::string& problem_file) {
  auto d = parse_pddl_domain(t2r_test::pddl_fixture(domain_file));
  INFO(render(d.diagnostics()));
  REQUIRE(d.ok());
  auto t = parse_pddl_problem(t2r_test::pddl_fixture(problem_file), d.value());
  INFO(render(t.diagnostics()));
  REQUIRE(t.ok());
  round_trip(*t.value());
}

// A kitchen whose groups form a DAG: Apple is Fruit and Sliceable, Sliceable = {Apple, Bread}, Pickable contains
// groups. Slice takes a Sliceable, which no PDDL type tree node covers exactly.
TaskPtr dag_kitchen() {
  using t2r_test::atom;
  using t2r_test::v;
  DomainBuilder b("Kitchen");
  TypeId fruit = b.add_type("Fruit");
  TypeId food = b.add_type("Food");
  TypeId sliceable = b.add_type("Sliceable");
  TypeId pickable = b.add_type("Pickable");
  TypeId apple = b.add_type("Apple");
  TypeId bread = b.add_type("Bread");
  TypeId knife = b.add_type("Knife");
  TypeId place = b.add_type("Place");
  b.add_parent(apple, fruit);
  b.add_parent(apple, sliceable);
  b.add_parent(bread, food);
  b.add_parent(bread, sliceable);
  b.add_parent(fruit, pickable);
  b.add_parent(food, pickable);
  b.add_parent(knife, pickable);
  ObjectId counter = b.add_constant("CounterTop", place);
  PredicateId holding = b.add_predicate({"holding", {{"x", pickable}}});
  PredicateId sliced = b.add_predicate({"Sliced", {{"x", sliceable}}});
  PredicateId at = b.add_predicate({"at", {{"x", pickable}, {"p", place}}});
  PredicateId handempty = b.add_predicate({"handEmpty", {}});
  SchemaId pick = b.add_schema({"Pick",
                                {{"x", pickable}, {"p", place}},
                                {{atom(at, {v(0), v(1)}), atom(handempty, {})}},
                                {Effect{{}, {}, {atom(holding, {v(0)}), atom(handempty, {}, true)}}}});
  SchemaId slice =
      b.add_schema({"Slice",
                    {{"x", sliceable}, {"k", knife}},
                    {{atom(holding, {v(1)}), atom(sliced, {v(0)}, true), atom(at, {v(0), Term::constant(counter)})}},
                    {Effect{{}, {}, {atom(sliced, {v(0)})}},
                     Effect{{{"y", sliceable}}, {{atom(at, {v(2), Term::constant(counter)})}}, {atom(sliced, {v(2)})}}},
                    2});
  b.add_declaration({pickable, {pick}});
  b.add_declaration({sliceable, {slice}});
  auto d = std::move(b).build();
  REQUIRE(d.ok());
  TaskBuilder tb(d.value(), "slice-all");
  tb.set_directive("Slice the apple and the bread.");
  ObjectId a = tb.add_object("Apple_1", apple);
  ObjectId br = tb.add_object("Bread", bread);
  ObjectId k = tb.add_object("Knife", knife);
  tb.add_init({at, {a, counter}});
  tb.add_init({at, {br, counter}});
  tb.add_init({at, {k, counter}});
  tb.add_init({handempty, {}});
  tb.add_goal({false, {sliced, {a}}});
  tb.add_goal({true, {holding, {br}}});
  auto t = std::move(tb).build();
  REQUIRE(t.ok());
  return t.value();
}

}  // namespace

TEST_CASE("PDDL round trip of the gripper model built in code") { round_trip(*t2r_test::gripper_task(4)); }

TEST_CASE("PDDL round trips of the fixtures") {
  fixture_round_trip("blocksworld-domain.pddl", "blocksworld-p01.pddl");
  fixture_round_trip("gripper-domain.pddl", "gripper-p01.pddl");
  fixture_round_trip("briefcase-domain.pddl", "briefcase-p01.pddl");
  fixture_round_trip("either-domain.pddl", "either-p01.pddl");
  fixture_round_trip("untyped-domain.pddl", "untyped-p01.pddl");
}

TEST_CASE("PDDL round trip of a DAG of groups with operation declarations") {
  TaskPtr task = dag_kitchen();
  std::string text = write_pddl_domain(task->domain());
  // The tree VAL and Fast Downward see: each type under its first group; Sliceable becomes a static predicate.
  CHECK(text.find("    apple - fruit\n") != std::string::npos);
  CHECK(text.find("  ; t2r:also apple sliceable\n") != std::string::npos);
  CHECK(text.find("    ; t2r:signature sliced sliceable\n    (sliced ?x - object)\n") != std::string::npos);
  // Slice passes its ?x (written as object) to at(x: Pickable): the PDDL argument type is widened for VAL.
  CHECK(text.find("    ; t2r:signature at pickable place\n    (at ?x - object ?p - place)\n") != std::string::npos);
  CHECK(text.find("  ; t2r:type-predicate is-sliceable sliceable\n") != std::string::npos);
  CHECK(text.find(":parameters (?x - object ?k - knife)\n"
                  "    :precondition (and (is-sliceable ?x) (holding ?k) (not (sliced ?x)) (at ?x countertop))") !=
        std::string::npos);
  CHECK(text.find("(forall (?y - object) (when (and (is-sliceable ?y) (at ?y countertop)) (and (sliced ?y))))") !=
        std::string::npos);
  CHECK(text.find("  ; t2r:declare sliceable slice\n") != std::string::npos);
  CHECK(text.find("(increase (total-cost) 2)") != std::string::npos);
  std::string problem = write_pddl_problem(*task);
  CHECK(problem.find("    (is-sliceable apple_1)\n    (is-sliceable bread)") != std::string::npos);
  CHECK(problem.find("  ; t2r:directive Slice the apple and the bread.\n") != std::string::npos);
  CHECK(problem.find("(:metric minimize (total-cost))") != std::string::npos);
  round_trip(*task);
}

TEST_CASE("PDDL round trip of the shipped native kitchen domain") {
  std::ifstream in(std::string(T2R_SOURCE_DIR) + "/tasks/domains/kitchen.t2r");
  std::stringstream ss;
  ss << in.rdbuf();
  REQUIRE(!ss.str().empty());
  auto native = t2r::translators::parse_native_domain(make_source("kitchen.t2r", ss.str()));
  INFO(render(native.diagnostics()));
  REQUIRE(native.ok());
  std::string text = write_pddl_domain(*native.value());
  auto d = parse_pddl_domain(make_source("kitchen.pddl", text));
  INFO(render(d.diagnostics()));
  REQUIRE(d.ok());
  CHECK(t2r_test::domain_difference(*native.value(), *d.value()) == "");
  CHECK(write_pddl_domain(*d.value()) == text);
}
