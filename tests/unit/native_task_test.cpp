// The native task language: objects, init, goal, directive, interferences, and every error.
#include <catch2/catch.hpp>

#include "t2r/translators/native_parser.hpp"
#include "t2r_test/native_fixtures.hpp"

using namespace t2r::domain;
using t2r_test::Finding;
using t2r_test::findings;
using t2r_test::notes_of;
using t2r_test::parse_task_text;

namespace {

std::vector<Finding> errors(const std::string& text) {
  return findings(parse_task_text(text, t2r_test::kitchen()).diagnostics());
}

}  // namespace

TEST_CASE("the wash_lettuce task parses with inferred and explicit categories") {
  auto d = t2r_test::kitchen();
  auto r = parse_task_text(t2r_test::wash_lettuce_task, d);
  INFO(render(r.diagnostics()));
  REQUIRE(r.ok());
  const Task& t = *r.value();
  CHECK(t.name() == "wash_lettuce");
  CHECK(t.directive() == "Put washed lettuce in the refrigerator.");
  CHECK(t.object_names() ==
        std::vector<std::string>{"Robot1", "MainFridge", "Lettuce", "SinkBasin", "Apple_2", "Knife1"});
  CHECK(t.object(t.find_object("Apple_2")).type == d->find_type("Apple"));
  CHECK(t.object(t.find_object("knife1")).type == d->find_type("Knife"));
  REQUIRE(t.init().size() == 3);
  CHECK(t.to_string(t.init()[0]) == "in(Lettuce, MainFridge)");
  CHECK(t.to_string(t.init()[1]) == "handempty()");
  REQUIRE(t.goal().size() == 3);
  CHECK(t.to_string(t.goal()[2]) == "not open(MainFridge)");
  REQUIRE(t.interferences().size() == 2);
  const Interference& a = t.interferences()[0];
  CHECK(a.name == "dirty_again");
  CHECK(a.trigger == Interference::Trigger::AtStep);
  CHECK(a.step == 5);
  CHECK(a.sentence == "Someone made the Lettuce dirty again.");
  CHECK(a.label == Interference::Label::Obstructive);
  CHECK(a.unseen);
  REQUIRE(a.edits.size() == 2);
  CHECK(a.edits[0].negated);
  const Interference& b = t.interferences()[1];
  CHECK(b.trigger == Interference::Trigger::WhenHolds);
  CHECK(b.condition.size() == 2);
  CHECK(b.label == Interference::Label::Unlabelled);
  CHECK_FALSE(b.unseen);
  auto lc = t.locations().goal[1].file->line_col(t.locations().goal[1].begin);
  CHECK(lc.line == 11);
  CHECK(lc.column == 28);
}

TEST_CASE("sections are optional, items may share the keyword's line, 'and' separates goals") {
  auto r = parse_task_text("task t\nobjects Apple, Bowl_3\ngoal holding(Apple) and in(Apple, Bowl_3)\n",
                           t2r_test::kitchen());
  INFO(render(r.diagnostics()));
  REQUIRE(r.ok());
  CHECK(r.value()->goal().size() == 2);
  CHECK(r.value()->init().empty());
  CHECK(r.value()->directive().empty());
}

TEST_CASE("objects whose category cannot be inferred are E221 with advice") {
  auto r = parse_task_text("task t\nobjects\n  Knife1\n  Fruit\n", t2r_test::kitchen());
  CHECK(findings(r.diagnostics()) ==
        std::vector<Finding>{
            {"E221", "3:3", "cannot tell the category of object 'Knife1': domain 'kitchen' has no category 'Knife1'"},
            {"E221", "4:3", "cannot tell the category of object 'Fruit': 'Fruit' is a group, not a category"}});
  CHECK(notes_of(r.diagnostics().items()[0]) ==
        "did you mean 'Knife'?\nwrite 'Knife1: Category' to give its category\n");
  CHECK(errors("task t\nobjects A: Knif\n") == std::vector<Finding>{{"E203", "2:12", "unknown category 'Knif'"}});
}

TEST_CASE("task name errors: domain mismatch, duplicates, unknown objects and predicates") {
  CHECK(errors("task t\ndomain garden\n") ==
        std::vector<Finding>{{"E222", "2:8", "task 't' is for domain 'garden', but the domain given is 'kitchen'"}});
  auto dup = parse_task_text("task t\nobjects Apple, apple, MainFridge: Fridge\n", t2r_test::kitchen());
  CHECK(findings(dup.diagnostics()) == std::vector<Finding>{{"E201", "2:16", "duplicate object 'apple'"},
                                                            {"E201", "2:23", "duplicate object 'MainFridge'"}});
  CHECK(notes_of(dup.diagnostics().items()[1]) == "'MainFridge' is a constant of domain 'kitchen'\n");
  auto obj = parse_task_text("task t\nobjects Lettuce\ninit in(Letuce, MainFridge)\n", t2r_test::kitchen());
  CHECK(findings(obj.diagnostics()) == std::vector<Finding>{{"E210", "3:9", "unknown object 'Letuce'"}});
  CHECK(notes_of(obj.diagnostics().items()[0]) == "did you mean 'Lettuce'?\n");
  auto pred = parse_task_text("task t\ngoal hadempty\n", t2r_test::kitchen());
  CHECK(findings(pred.diagnostics()) == std::vector<Finding>{{"E204", "2:6", "unknown predicate 'hadempty'"}});
  CHECK(notes_of(pred.diagnostics().items()[0]) == "did you mean 'handempty'?\n");
}

TEST_CASE("task literal errors: arity, types, negations and equalities where atoms belong") {
  CHECK(errors("task t\nobjects Apple\ninit holding(Apple, MainFridge)\n") ==
        std::vector<Finding>{{"E205", "3:6", "predicate 'holding' takes 1 argument(s), 2 given"}});
  CHECK(errors("task t\nobjects Apple\ngoal in(MainFridge, Apple)\n") ==
        std::vector<Finding>{{"E206", "3:9", "argument 1 of 'in' must be Pickable, but 'MainFridge' is Fridge"},
                             {"E206", "3:21", "argument 2 of 'in' must be Receptacle, but 'Apple' is Apple"}});
  CHECK(errors("task t\ninit not handempty\ngoal Robot1 = Robot1\n") ==
        std::vector<Finding>{
            {"E224", "2:6",
             "the initial state lists the atoms that are true; negations and equalities cannot appear in 'init' "
             "(everything not listed is false)"},
            {"E224", "3:6", "a task's literals are atoms: equalities between objects cannot appear here"}});
}

TEST_CASE("interference errors") {
  CHECK(errors("task t\ninterference i\n  effects handempty\n") ==
        std::vector<Finding>{{"E225", "2:14", "interference 'i' has no trigger: add 'at step N' or 'when LITERALS'"}});
  auto two = parse_task_text("task t\ninterference i\n  at step 1\n  when handempty\n  effects handempty\n",
                             t2r_test::kitchen());
  CHECK(findings(two.diagnostics()) ==
        std::vector<Finding>{{"E225", "4:3", "interference 'i' has two triggers: use 'at step N' or 'when ...'"}});
  CHECK(notes_of(two.diagnostics().items()[0]) == "the other trigger is here\n");
  CHECK(errors("task t\ninterference i\n  at step 1\n") ==
        std::vector<Finding>{{"E212", "2:14", "interference 'i' changes nothing"}});
  CHECK(errors("task t\ninterference i\n  at step 1\n  effects handempty\ninterference I\n  at step 2\n"
               "  effects handempty\n") == std::vector<Finding>{{"E201", "5:14", "duplicate interference 'I'"}});
  auto label = parse_task_text("task t\ninterference i\n  at step 1\n  type obstructiv\n  effects handempty\n",
                               t2r_test::kitchen());
  CHECK(findings(label.diagnostics()) ==
        std::vector<Finding>{{"E122", "4:8",
                              "unknown interference type 'obstructiv': expected 'none-impactful', 'facilitative' or "
                              "'obstructive'"}});
  CHECK(notes_of(label.diagnostics().items()[0]) == "did you mean 'obstructive'?\n");
  CHECK(errors("task t\ninterference i\n  at 3\n") ==
        std::vector<Finding>{{"E122", "3:6", "expected 'step' after 'at' (at step N), found number 3"}});
  CHECK(errors("task t\ninterference i\n  sometimes\n") ==
        std::vector<Finding>{{"E122", "3:3",
                              "expected 'at step N', 'when', 'says', 'type', 'unseen' or 'effects' in the "
                              "interference, found 'sometimes'"}});
}

TEST_CASE("task syntax errors") {
  CHECK(errors("objects Apple\n") == std::vector<Finding>{{"E125", "1:1", "a task file starts with 'task NAME'"}});
  CHECK(errors("task t\ndirective \"Put it away.\n") ==
        std::vector<Finding>{{"E121", "2:11", "unterminated string: a string must end with '\"' on the same line"},
                             {"E123", "3:1", "unexpected end of file: expected a quoted sentence after 'directive'"}});
  auto again = parse_task_text("task t\ngoal handempty\ngoal handempty\n", t2r_test::kitchen());
  CHECK(findings(again.diagnostics()) == std::vector<Finding>{{"E126", "3:1", "a second 'goal' section"}});
  CHECK(errors("task t\nnonsense\nobjects Apple Bowl\ninit handempty\n") ==
        std::vector<Finding>{
            {"E122", "2:1",
             "expected a section ('domain', 'directive', 'objects', 'init', 'goal' or 'interference'), found "
             "'nonsense'"},
            {"E122", "3:15", "unexpected 'Bowl' after the object; expected the end of the line"}});
  CHECK(errors("task t\ngoal in(Apple,\n") ==
        std::vector<Finding>{{"E123", "3:1", "unexpected end of file: expected an argument"}});
}

TEST_CASE("a predicate named like a keyword is a literal when written with parentheses") {
  auto d = t2r_test::parse_domain_text("domain d\npredicate goal\npredicate init(x)\n").value();
  auto r = parse_task_text("task t\nobjects A: object\ninit\n  init(A)\n  goal()\ngoal\n  goal()\n", d);
  INFO(render(r.diagnostics()));
  REQUIRE(r.ok());
  CHECK(r.value()->init().size() == 2);
  CHECK(r.value()->goal().size() == 1);
}
