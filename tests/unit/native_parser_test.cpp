// The native domain language: what parses, into which model, and every error with its code, position and message.
#include <catch2/catch.hpp>

#include "t2r/translators/native_parser.hpp"
#include "t2r_test/native_fixtures.hpp"

using namespace t2r::domain;
using t2r_test::Finding;
using t2r_test::findings;
using t2r_test::notes_of;
using t2r_test::parse_domain_text;

namespace {

std::vector<std::string> names_of(const Domain& d, const std::vector<TypeId>& ts) {
  std::vector<std::string> v;
  for (TypeId t : ts) v.push_back(d.type(t).name);
  return v;
}

std::vector<Finding> errors(const std::string& text) { return findings(parse_domain_text(text).diagnostics()); }

}  // namespace

TEST_CASE("the kitchen fixture parses into groups, declarations, predicates and schemas") {
  auto r = parse_domain_text(t2r_test::kitchen_native);
  INFO(render(r.diagnostics()));
  REQUIRE(r.ok());
  CHECK(r.diagnostics().empty());
  const Domain& d = *r.value();
  CHECK(d.name() == "kitchen");
  TypeId bowl = d.find_type("Bowl");
  REQUIRE(bowl.valid());
  CHECK(names_of(d, d.type(bowl).parents) == std::vector<std::string>{"Tableware", "Receptacle"});
  CHECK(names_of(d, d.type(d.find_type("Pickable")).children) ==
        std::vector<std::string>{"Fruit", "Tableware", "Utensil"});
  CHECK(d.is_subtype(d.find_type("apple"), d.find_type("Pickable")));
  CHECK(d.type(d.find_type("Robot")).parents == std::vector<TypeId>{Domain::object_type()});
  REQUIRE(d.constants().size() == 2);
  CHECK(d.constants()[1].name == "MainFridge");
  REQUIRE(d.declarations().size() == 3);
  CHECK(d.type(d.declarations()[1].group).name == "Fruit");
  CHECK(d.declarations()[1].operations == std::vector<SchemaId>{d.find_schema("Slice")});
  CHECK(d.operation_declared_for(d.find_schema("Pick"), d.find_type("Knife")));
  CHECK_FALSE(d.operation_declared_for(d.find_schema("Slice"), d.find_type("Knife")));
  CHECK(d.predicate(d.find_predicate("handempty")).params.empty());

  const Schema& pick = d.schema(d.find_schema("Pick"));
  CHECK(pick.cost == 2);
  REQUIRE(pick.precondition.literals.size() == 3);
  REQUIRE(pick.effects.size() == 2);
  CHECK_FALSE(pick.effects[0].conditional());
  CHECK(pick.effects[0].literals.size() == 3);
  CHECK(pick.effects[0].literals[1].negated);
  CHECK(pick.effects[1].when.literals.size() == 1);
  CHECK(pick.effects[1].literals[0].negated);

  const Schema& put = d.schema(d.find_schema("Put"));
  REQUIRE(put.precondition.literals.size() == 3);  // `and`, ',' and a continuation line
  CHECK(put.precondition.literals[2].kind == Literal::Kind::Equality);
  CHECK(put.precondition.literals[2].negated);
  REQUIRE(put.effects.size() == 1);  // a trailing ',' joins the next line into the same effect
  CHECK(put.effects[0].literals.size() == 3);

  const Schema& close = d.schema(d.find_schema("Close"));
  REQUIRE(close.effects.size() == 2);
  const Effect& cold = close.effects[1];
  REQUIRE(cold.forall.size() == 1);
  CHECK(cold.forall[0].name == "x");
  REQUIRE(cold.when.literals.size() == 2);
  CHECK(cold.when.literals[0].args == std::vector<Term>{Term::variable(1), Term::variable(0)});
  CHECK(cold.when.literals[1].args == std::vector<Term>{Term::variable(0), Term::constant(ObjectId{1})});
  CHECK(d.has_conditional_effects());
  CHECK(d.has_equality());
  CHECK(d.has_negative_preconditions());
}

TEST_CASE("the model remembers where each element was declared") {
  auto d = parse_domain_text(t2r_test::kitchen_native).value();
  const auto& loc = d->locations();
  auto where = [](const SourceRange& r) {
    auto lc = r.file->line_col(r.begin);
    return std::to_string(lc.line) + ":" + std::to_string(lc.column);
  };
  CHECK(where(loc.types[d->find_type("Fruit").index()]) == "4:1");
  CHECK(where(loc.types[d->find_type("Apple").index()]) == "4:15");
  CHECK(where(loc.predicates[d->find_predicate("in").index()]) == "20:11");
  CHECK(where(loc.schemas[d->find_schema("Pick").index()]) == "28:11");
  CHECK(where(loc.declarations[1]) == "15:1");
  CHECK(where(loc.constants[1]) == "12:10");
}

TEST_CASE("declarations may name operations defined later; zero-arity predicates take optional parentheses") {
  auto r = parse_domain_text(
      "domain d\nG = {A}\nG(Op)\npredicate p\npredicate goal\noperation Op(x: G)\n  requires p(), goal()\n"
      "  effects not p\n");
  INFO(render(r.diagnostics()));
  REQUIRE(r.ok());
  const Schema& s = r.value()->schema(SchemaId{0});
  CHECK(s.precondition.literals.size() == 2);
  CHECK(s.effects[0].literals[0].negated);
}

TEST_CASE("untyped parameters are of type object; an operation may have no clauses") {
  auto r =
      parse_domain_text("domain d\npredicate at(x, y)\noperation noop()\noperation m(a, b)\n  requires at(a, b)\n");
  INFO(render(r.diagnostics()));
  REQUIRE(r.ok());
  CHECK(r.value()->predicate(PredicateId{0}).params[0].type == Domain::object_type());
  CHECK(r.value()->schemas().size() == 2);
}

TEST_CASE("syntax errors: code, position and message") {
  CHECK(errors("domain k\nFruit = {Apple; Pear}\n") ==
        std::vector<Finding>{{"E120", "2:15", "unexpected character ';'"},
                             {"E122", "2:17", "expected ',' or '}' in the group, found 'Pear'"}});
  CHECK(errors("domain k\nFruit = {Apple,") ==
        std::vector<Finding>{{"E123", "2:16", "unexpected end of file: expected a category or group name"}});
  CHECK(errors("domain k\npredicate holding(x: )\n") ==
        std::vector<Finding>{{"E122", "2:22", "expected a type after ':', found ')'"}});
  CHECK(errors("domain k\noperation Op()\n  cost 99999999999\n") ==
        std::vector<Finding>{{"E124", "3:8", "number '99999999999' is too large (at most 4294967295)"}});
  CHECK(errors("domain k\nholding x\n") ==
        std::vector<Finding>{{"E122", "2:1",
                              "expected a statement ('Group = {...}', 'Group(Operation, ...)', 'category', 'constant', "
                              "'predicate' or 'operation'), found 'holding'"}});
  CHECK(errors("domain k\npredicate p(x) q\n") ==
        std::vector<Finding>{{"E122", "2:16", "unexpected 'q' after the predicate; expected the end of the line"}});
  CHECK(errors("domain k\npredicate p\noperation Op()\n  requires p,\n  effects p\n") ==
        std::vector<Finding>{{"E122", "5:3", "expected a literal after the separator, found 'effects'"}});
  // An indented line continues the clause above it...
  CHECK(errors("domain k\npredicate p\noperation Op()\n  requires p\n  oops p\n") ==
        std::vector<Finding>{{"E122", "5:8", "unexpected 'p' after the precondition; expected the end of the line"}});
  // ...and before the first clause it must be one.
  CHECK(errors("domain k\npredicate p\noperation Op()\n  oops p\n") ==
        std::vector<Finding>{
            {"E122", "4:3",
             "expected 'requires', 'effects' or 'cost' (or a statement in the first column), found 'oops'"}});
  CHECK(errors("domain k\npredicate p\noperation Op()\n  effects when p p\n") ==
        std::vector<Finding>{{"E122", "4:18", "expected ':' before the effect's literals, found 'p'"}});
  CHECK(
      errors("domain k\npredicate p\noperation Op()\n  effects forall x G: p\n") ==
      std::vector<Finding>{{"E122", "4:20", "expected ':' and a type after the variable (forall x: Type), found 'G'"}});
  CHECK(errors("domain k\npredicate p\noperation Op()\n  requires not not p\n") ==
        std::vector<Finding>{
            {"E122", "4:16", "expected a literal after 'not', found 'not' (write the literal without 'not not')"}});
  CHECK(errors("domain k\nrequires p\n") ==
        std::vector<Finding>{
            {"E126", "2:1", "'requires' is a clause of an operation; write it below 'operation NAME(...)'"}});
}

TEST_CASE("a missing header is E125, with a hint for PDDL") {
  auto r = parse_domain_text("Fruit = {Apple}\n");
  CHECK(findings(r.diagnostics()) == std::vector<Finding>{{"E125", "1:1", "a domain file starts with 'domain NAME'"}});
  auto p = parse_domain_text("(define (domain d))");
  REQUIRE(p.diagnostics().size() == 1);
  CHECK(p.diagnostics().items()[0].code == "E125");
  CHECK(notes_of(p.diagnostics().items()[0]) ==
        "this looks like PDDL; PDDL domains are read by the PDDL parser (t2r detects them by '(define')\n");
  CHECK(findings(parse_domain_text("").diagnostics()) ==
        std::vector<Finding>{{"E125", "1:1", "a domain file starts with 'domain NAME'"}});
}

TEST_CASE("repeated clauses and headers are E126") {
  auto r = parse_domain_text("domain k\npredicate p\noperation Op()\n  requires p\n  requires p\ndomain k\n");
  CHECK(findings(r.diagnostics()) ==
        std::vector<Finding>{{"E126", "5:3", "operation 'Op' has a second 'requires' clause"},
                             {"E126", "6:1", "a domain file has one 'domain' line"}});
  CHECK(notes_of(r.diagnostics().items()[0]) == "the first 'requires' clause is here\n");
}

TEST_CASE("all syntax errors of a file are reported, each statement recovering on its own") {
  auto r = parse_domain_text("domain k\nFruit = {Apple\npredicate p(x:\npredicate q(\nFruit(Slice\n");
  CHECK(findings(r.diagnostics()) ==
        std::vector<Finding>{
            {"E122", "2:15", "expected ',' or '}' in the group before the end of the line (a list closes on its line)"},
            {"E122", "3:15", "expected a type after ':' before the end of the line (a list closes on its line)"},
            {"E122", "4:13", "expected a parameter name before the end of the line (a list closes on its line)"},
            {"E123", "6:1", "unexpected end of file: expected ',' or ')' in the operation declaration"}});
}

TEST_CASE("reserved words cannot be names") {
  CHECK(errors("domain k\npredicate not(x)\n") ==
        std::vector<Finding>{{"E226", "2:11", "'not' is a reserved word and cannot be used as a name"}});
  CHECK(errors("domain k\nG = {A, when}\n") ==
        std::vector<Finding>{{"E226", "2:9", "'when' is a reserved word and cannot be used as a name"}});
}

TEST_CASE("name errors: duplicates, cycles, unknown groups, types and operations") {
  auto dup = parse_domain_text("domain k\nFruit = {Apple}\nfruit = {Pear}\n");
  CHECK(findings(dup.diagnostics()) == std::vector<Finding>{{"E201", "3:1", "duplicate type or group 'fruit'"}});
  REQUIRE(dup.diagnostics().items()[0].notes.size() == 1);
  CHECK(location_string(dup.diagnostics().items()[0].notes[0].range) == "k.t2r:2:1");

  CHECK(errors("domain k\npredicate p\npredicate P(x)\n") ==
        std::vector<Finding>{{"E201", "3:11", "duplicate predicate 'P'"}});
  CHECK(errors("domain k\noperation Op(x, X)\n") == std::vector<Finding>{{"E201", "2:17", "duplicate variable 'X'"}});
  CHECK(errors("domain k\npredicate p(x)\noperation Op(x)\n  effects forall x: object: p(x)\n") ==
        std::vector<Finding>{{"E201", "4:18", "duplicate variable 'x'"}});
  CHECK(errors("domain k\noperation A()\noperation a()\n") ==
        std::vector<Finding>{{"E201", "3:11", "duplicate operation 'a'"}});
  CHECK(errors("domain k\nconstant C: object, c: object\n") ==
        std::vector<Finding>{{"E201", "2:21", "duplicate constant 'c'"}});

  CHECK(errors("domain k\nA = {A}\n") == std::vector<Finding>{{"E202", "2:6", "group 'A' contains itself"}});
  CHECK(errors("domain k\nA = {B}\nB = {C}\nC = {A}\n") ==
        std::vector<Finding>{{"E202", "2:6", "group 'A' contains itself"}});

  auto unknown_group = parse_domain_text("domain k\nFruit = {Apple}\nFruits(Slice)\noperation Slice(x: Fruit)\n");
  CHECK(findings(unknown_group.diagnostics()) == std::vector<Finding>{{"E220", "3:1", "unknown group 'Fruits'"}});
  CHECK(notes_of(unknown_group.diagnostics().items()[0]) == "did you mean 'Fruit'?\n");

  auto unknown_op = parse_domain_text(
      "domain k\nFruit = {Apple}\nFruit(Slice, Peel)\noperation Slice(x: Fruit)\n"
      "operation Peal(x: Fruit)\n");
  CHECK(findings(unknown_op.diagnostics()) ==
        std::vector<Finding>{{"E208", "3:14", "operation 'Peel' is declared for 'Fruit' but never defined"}});
  CHECK(notes_of(unknown_op.diagnostics().items()[0]) ==
        "did you mean 'Peal'?\ndefine it with 'operation Peel(...)'\n");

  auto unknown_type = parse_domain_text("domain k\npredicate p(x: Fruits)\nFruit = {Apple}\n");
  CHECK(findings(unknown_type.diagnostics()) ==
        std::vector<Finding>{{"E203", "2:16", "unknown type or group 'Fruits'"}});
  CHECK(notes_of(unknown_type.diagnostics().items()[0]) ==
        "did you mean 'Fruit'?\ndeclare it with 'category Fruits' or list it in a group\n");

  CHECK(errors("domain k\nobject = {A}\nG = {object}\n") ==
        std::vector<Finding>{
            {"E223", "2:1", "'object' is the root type and cannot be declared as a group"},
            {"E223", "3:6", "'object' is the root type: every type belongs to it, so it cannot be listed in a group"}});
  CHECK(errors("domain k\nG = {A}\ncategory G\n") ==
        std::vector<Finding>{{"E201", "3:10", "duplicate type or group 'G'"}});
}

TEST_CASE("literal errors point at the literal or the argument") {
  const std::string head =
      "domain k\nFruit = {Apple}\nBox = {Crate}\nconstant Crate1: Crate\n"
      "predicate holding(x: Fruit)\npredicate in(x: Fruit, b: Box)\noperation Op(f: Fruit, b: Box)\n";
  auto with = [&](const std::string& clause) { return parse_domain_text(head + clause + "\n"); };

  auto pred = with("  requires holdin(f)");
  CHECK(findings(pred.diagnostics()) == std::vector<Finding>{{"E204", "8:12", "unknown predicate 'holdin'"}});
  CHECK(notes_of(pred.diagnostics().items()[0]) == "did you mean 'holding'?\n");

  auto arity = with("  requires in(f)");
  CHECK(findings(arity.diagnostics()) ==
        std::vector<Finding>{{"E205", "8:12", "predicate 'in' takes 2 argument(s), 1 given"}});
  CHECK(notes_of(arity.diagnostics().items()[0]) == "'in' is declared here\n");

  CHECK(findings(with("  requires in(b, f)").diagnostics()) ==
        std::vector<Finding>{{"E206", "8:15", "argument 1 of 'in' must be Fruit, but 'b' is Box"},
                             {"E206", "8:18", "argument 2 of 'in' must be Box, but 'f' is Fruit"}});
  CHECK(findings(with("  effects holding(Crate1)").diagnostics()) ==
        std::vector<Finding>{{"E206", "8:19", "argument 1 of 'holding' must be Fruit, but 'Crate1' is Crate"}});

  auto var = with("  requires holding(g)");
  CHECK(findings(var.diagnostics()) == std::vector<Finding>{{"E207", "8:20", "unknown variable or constant 'g'"}});
  CHECK(notes_of(var.diagnostics().items()[0]) == "did you mean 'f' or 'b'?\n");

  CHECK(findings(with("  effects f = b").diagnostics()) ==
        std::vector<Finding>{{"E209", "8:11", "an effect cannot be an equality: effects make atoms true or false"}});
  auto bare_var = with("  requires f");
  CHECK(findings(bare_var.diagnostics()) == std::vector<Finding>{{"E204", "8:12", "unknown predicate 'f'"}});
  CHECK(notes_of(bare_var.diagnostics().items()[0]) ==
        "'f' is a variable; a literal is 'predicate(args)' or 'a = b'\n");
}

TEST_CASE("all model errors of a file are reported together") {
  auto r = parse_domain_text(
      "domain k\nFruit = {Apple}\nFruits(Pick)\npredicate p(x: Fruit)\noperation Pick(x: Fruit)\n  requires q(x)\n"
      "  effects p(y)\n");
  CHECK(findings(r.diagnostics()) == std::vector<Finding>{{"E220", "3:1", "unknown group 'Fruits'"},
                                                          {"E204", "6:12", "unknown predicate 'q'"},
                                                          {"E207", "7:13", "unknown variable or constant 'y'"}});
}

TEST_CASE("diagnostics render clang-style with the source line and a caret") {
  auto r = parse_domain_text("domain k\nFruit = {Apple}\nFruits(Pick)\n");
  CHECK(render(r.diagnostics()) ==
        "k.t2r:3:1: error[E220]: unknown group 'Fruits'\n"
        " 3 | Fruits(Pick)\n"
        "   | ^~~~~~\n"
        "note: did you mean 'Fruit'?\n"
        "k.t2r:3:8: error[E208]: operation 'Pick' is declared for 'Fruits' but never defined\n"
        " 3 | Fruits(Pick)\n"
        "   |        ^~~~\n"
        "note: define it with 'operation Pick(...)'\n");
}

TEST_CASE("implied categories strip a trailing _<digits>") {
  using t2r::translators::implied_category;
  CHECK(implied_category("Apple_2") == "Apple");
  CHECK(implied_category("Apple") == "Apple");
  CHECK(implied_category("Knife1") == "Knife1");
  CHECK(implied_category("Sink_Basin") == "Sink_Basin");
  CHECK(implied_category("Apple_") == "Apple_");
  CHECK(implied_category("_2") == "_2");
}
