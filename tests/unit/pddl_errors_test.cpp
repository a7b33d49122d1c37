#include <algorithm>

#include <catch2/catch.hpp>

#include "t2r/translators/pddl.hpp"
#include "t2r_test/pddl_helpers.hpp"

using namespace t2r::domain;
using t2r::translators::parse_pddl_domain;
using t2r::translators::parse_pddl_problem;
using t2r_test::diagnostic_lines;
using t2r_test::first_diagnostic;

namespace {

Diagnostics domain_errors(const std::string& text) {
  auto d = parse_pddl_domain(make_source("d.pddl", text));
  CHECK(!d.ok());
  return d.diagnostics();
}

const char* small_domain = R"((define (domain kitchen)
  (:requirements :strips :typing)
  (:types apple pear - fruit knife)
  (:constants table - object)
  (:predicates (clean ?f - fruit) (holding ?x - object) (sliced ?f - fruit))
  (:action slice
    :parameters (?f - fruit ?k - knife)
    :precondition (and (holding ?k) (clean ?f))
    :effect (sliced ?f)))
)";

Diagnostics problem_errors(const std::string& text) {
  auto d = parse_pddl_domain(make_source("d.pddl", small_domain));
  REQUIRE(d.ok());
  auto t = parse_pddl_problem(make_source("p.pddl", text), d.value());
  CHECK(!t.ok());
  return t.diagnostics();
}

}  // namespace

TEST_CASE("PDDL syntax errors: truncated files and unbalanced parentheses") {
  auto ds = domain_errors("(define (domain d)\n  (:predicates (p ?x)\n");
  REQUIRE(ds.size() == 1);
  CHECK(first_diagnostic(ds) == "d.pddl:2:3: E151: '(' is not closed: the file ends before its ')'");
  REQUIRE(ds.items()[0].notes.size() == 1);
  CHECK(ds.items()[0].notes[0].message ==
        "2 parentheses are still open at the end of the file; the outermost opens here");
  CHECK(render(ds).find(" 2 |   (:predicates (p ?x)\n   |   ^") != std::string::npos);

  ds = domain_errors("(define (domain d))\n)");
  CHECK(first_diagnostic(ds) == "d.pddl:2:1: E152: unexpected ')': no '(' is open here");

  ds = domain_errors("");
  CHECK(first_diagnostic(ds) == "d.pddl:1:1: E153: expected '(define (domain NAME) ...)', but the file has no PDDL");

  ds = domain_errors("(define (domain d) (:predicates (p \"x\")))");
  CHECK(first_diagnostic(ds) == "d.pddl:1:36: E150: unexpected character '\"' in PDDL");

  ds = domain_errors(std::string(300, '(') + std::string(300, ')'));
  CHECK(first_diagnostic(ds) == "d.pddl:1:257: E550: expressions nest deeper than 256 levels");
}

TEST_CASE("PDDL structure errors") {
  auto ds = domain_errors("(define (problem p) (:domain d))");
  CHECK(first_diagnostic(ds) == "d.pddl:1:9: E153: this is a problem file, but a domain was expected");
  CHECK(ds.items().size() == 1);  // its sections are not reported as unknown domain sections too
  ds = problem_errors("(define (domain d) (:predicates (p)) (:action a :parameters () :effect (p)))");
  CHECK(first_diagnostic(ds) == "p.pddl:1:9: E153: this is a domain file, but a problem was expected");
  CHECK(ds.items().size() == 1);
  ds = domain_errors("(define (domain d) (:predicate (p)))");
  CHECK(first_diagnostic(ds) == "d.pddl:1:21: E153: unknown domain section ':predicate'");
  REQUIRE(!ds.items()[0].notes.empty());
  CHECK(ds.items()[0].notes[0].message == "did you mean ':predicates'?");
  ds = domain_errors("(define (domain d) (:predicates (p x)))");
  CHECK(first_diagnostic(ds) == "d.pddl:1:36: E153: expected a variable such as '?x', found 'x'");
  ds = domain_errors("(define (domain d) (:predicates (p)) (:action a :parameters () :precondition (p) :effekt (p)))");
  CHECK(first_diagnostic(ds) == "d.pddl:1:82: E153: unknown action part ':effekt'");
}

TEST_CASE("PDDL requirements: unknown and unsupported") {
  auto ds = domain_errors("(define (domain d) (:requirements :strips :typeing :fluents))");
  auto lines = diagnostic_lines(ds);
  REQUIRE(lines.size() == 2);
  CHECK(lines[0] == "d.pddl:1:43: E154: unknown requirement ':typeing'");
  CHECK(ds.items()[0].notes[0].message == "did you mean ':typing'?");
  CHECK(lines[1].rfind("d.pddl:1:52: E155: requirement ':fluents' is not supported (supported: :strips", 0) == 0);
}

TEST_CASE("PDDL unsupported constructs are named") {
  auto ds = domain_errors(R"((define (domain d) (:predicates (p ?x) (q ?x))
  (:action a :parameters (?x) :precondition (p ?x) :effect (or (p ?x) (q ?x)))
  (:durative-action b :parameters (?x) :duration (= ?duration 1) :condition () :effect ()))
)");
  auto lines = diagnostic_lines(ds);
  REQUIRE(lines.size() == 2);
  CHECK(lines[0] == "d.pddl:3:4: E155: ':durative-action' is not supported (only :action and :derived)");
  CHECK(lines[1] == "d.pddl:2:61: E155: 'or' in an effect is not supported");
  ds = domain_errors("(define (domain d) (:types a - (either b c)))");
  CHECK(first_diagnostic(ds) ==
        "d.pddl:1:32: E155: 'either' is not supported in :types (a type's parents are written one by one)");
}

TEST_CASE("PDDL name errors: every one reported, with suggestions") {
  auto ds = domain_errors(R"((define (domain d)
  (:requirements :strips :typing)
  (:types fruit knife)
  (:predicates (clean ?f - fruit) (clean ?g - fruit) (holding ?k - knife))
  (:action slice
    :parameters (?f - fruti ?k - knife)
    :precondition (and (holdin ?k) (clean ?f ?k) (clean ?z))
    :effect (clean ?k))
  (:action slice :parameters () :effect ()))
)");
  auto lines = diagnostic_lines(ds);
  REQUIRE(lines.size() == 7);
  CHECK(lines[0] == "d.pddl:4:36: E201: duplicate predicate 'clean'");
  CHECK(lines[1] == "d.pddl:9:12: E201: duplicate operation 'slice'");
  CHECK(lines[2] == "d.pddl:6:23: E203: unknown type 'fruti'");
  CHECK(ds.items()[2].notes[0].message == "did you mean 'fruit'?");
  CHECK(lines[3] == "d.pddl:7:25: E204: unknown predicate 'holdin'");
  CHECK(ds.items()[3].notes[0].message == "did you mean 'holding'?");
  CHECK(lines[4] == "d.pddl:7:36: E205: predicate 'clean' takes 1 argument(s), 2 given");
  CHECK(lines[5] == "d.pddl:7:57: E207: undefined variable '?z'");
  CHECK(lines[6] == "d.pddl:8:20: E206: argument 1 of 'clean' must be fruit, but '?k' is knife");
}

TEST_CASE("PDDL type hierarchy errors") {
  auto ds = domain_errors("(define (domain d) (:types a - b b - a))");
  CHECK(first_diagnostic(ds).find("E202: group '") != std::string::npos);
  CHECK(first_diagnostic(ds).find("' contains itself") != std::string::npos);
}

TEST_CASE("a PDDL type is named by a word: a variable or a '-' after '-' is refused wherever types are given") {
  // Found by fuzz_pddl: `cookware - ?pickable` declared a type '?pickable' that the writer then wrote where no reader
  // takes it (`?pickable - object` in :types).
  auto ds = domain_errors("(define (domain d) (:requirements :typing)\n  (:types cookware - ?pickable))");
  CHECK(first_diagnostic(ds) == "d.pddl:2:22: E153: expected a type name, found '?pickable'");
  ds = domain_errors("(define (domain d) (:requirements :typing) (:types a - -))");
  CHECK(first_diagnostic(ds) == "d.pddl:1:56: E153: expected a type name, found '-'");
  ds = domain_errors("(define (domain d) (:requirements :typing) (:types a)\n  (:predicates (p ?x - (either a ?b))))");
  CHECK(first_diagnostic(ds) == "d.pddl:2:34: E153: expected a type name, found '?b'");
  auto t = problem_errors("(define (problem p) (:domain kitchen) (:objects a1 - ?apple) (:init) (:goal (and)))");
  CHECK(first_diagnostic(t) == "p.pddl:1:54: E153: expected a type name, found '?apple'");
}

TEST_CASE("a PDDL type declared twice belongs to each parent it is given, object only without another") {
  // IPC's storage: `area - object`, later `area - surface`.
  auto d = parse_pddl_domain(make_source("d.pddl", "(define (domain d) (:types a s - object b - s a - s))"));
  REQUIRE(d.ok());
  REQUIRE(d.diagnostics().size() == 1);
  const auto& w = *d.diagnostics().begin();
  CHECK(location_string(w.range) + ": " + w.code + ": " + w.message ==
        "d.pddl:1:47: W153: type 'a' is declared again; it belongs to each parent it is given");
  CHECK(w.notes[0].message == "first declared here");
  CHECK(location_string(w.notes[0].range) == "d.pddl:1:28");
  const auto& dom = *d.value();
  const auto a = dom.find_type("a"), s = dom.find_type("s");
  CHECK(dom.type(a).parents == std::vector<t2r::domain::TypeId>{s});
  // A cycle through a second declaration is still one.
  auto ds = domain_errors("(define (domain d) (:types a b - object a - b b - a))");
  CHECK(std::any_of(ds.begin(), ds.end(), [](const auto& x) { return x.code == "E202"; }));
}

TEST_CASE("PDDL problem errors: unknown types, objects and predicates, arity and types") {
  auto ds = problem_errors(R"((define (problem p) (:domain kitchen)
  (:objects a1 - apple k1 - knif a1 - pear)
  (:init (clean a1) (holding k2) (clen a1) (clean table) (sliced))
  (:goal (and (sliced a2) (not (clean a1)))))
)");
  auto lines = diagnostic_lines(ds);
  REQUIRE(lines.size() == 7);
  CHECK(lines[0] == "p.pddl:2:29: E203: unknown type 'knif'");
  CHECK(ds.items()[0].notes[0].message == "did you mean 'knife'?");
  CHECK(lines[1] == "p.pddl:2:34: E201: duplicate object 'a1'");
  CHECK(lines[2] == "p.pddl:3:30: E210: undeclared object 'k2' in the initial state");
  CHECK(lines[3] == "p.pddl:3:35: E204: unknown predicate 'clen'");
  CHECK(ds.items()[3].notes[0].message == "did you mean 'clean'?");
  CHECK(lines[4] == "p.pddl:3:51: E206: argument 1 of 'clean' must be fruit, but 'table' is object");
  CHECK(lines[5] == "p.pddl:3:58: E205: predicate 'sliced' takes 1 argument(s), 0 given");
  CHECK(lines[6] == "p.pddl:4:23: E210: undeclared object 'a2' in the goal");
  CHECK(ds.items()[6].notes[0].message == "did you mean 'a1'?");
}

TEST_CASE("PDDL problem: domain name mismatch is a warning, a goal must come down to one conjunction") {
  auto d = parse_pddl_domain(make_source("d.pddl", small_domain));
  REQUIRE(d.ok());
  auto t = parse_pddl_problem(make_source("p.pddl",
                                          "(define (problem p) (:domain other) (:objects a - apple)\n"
                                          "  (:init) (:goal (clean a)))"),
                              d.value());
  REQUIRE(t.ok());
  CHECK(first_diagnostic(t.diagnostics()) ==
        "p.pddl:1:30: W150: the problem is for domain 'other', but the domain is 'kitchen'");
  auto ds = problem_errors(
      "(define (problem p) (:domain kitchen) (:objects a b - apple)\n (:init) (:goal (or (clean a) (clean b))))");
  CHECK(first_diagnostic(ds) ==
        "p.pddl:2:17: E155: a goal with alternatives is not supported: expanded over the objects and with the static "
        "facts decided, 2 alternatives remain");
  ds = problem_errors("(define (problem p) (:domain kitchen) (:objects a - apple) (:init)");
  CHECK(first_diagnostic(ds) == "p.pddl:1:1: E151: '(' is not closed: the file ends before its ')'");
  ds = problem_errors("(define (problem p) (:domain kitchen) (:objects a - apple) (:init))");
  CHECK(first_diagnostic(ds) == "p.pddl:1:1: E153: the problem has no ':goal'");
}
