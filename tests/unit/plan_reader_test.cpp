#include <catch2/catch.hpp>

#include "t2r/translators/plan.hpp"
#include "t2r_test/pddl_helpers.hpp"

using namespace t2r::domain;
using t2r::translators::PlanFormat;
using t2r::translators::PlanText;
using t2r::translators::read_plan_text;
using t2r_test::diagnostic_lines;
using t2r_test::first_diagnostic;

namespace {

PlanText read_ok(const std::string& text, PlanFormat f = PlanFormat::Auto) {
  auto p = read_plan_text(make_source("plan", text), f);
  INFO(render(p.diagnostics()));
  REQUIRE(p.ok());
  return p.value();
}

Diagnostics read_bad(const std::string& text, PlanFormat f = PlanFormat::Auto) {
  auto p = read_plan_text(make_source("plan", text), f);
  CHECK(!p.ok());
  return p.diagnostics();
}

std::string steps(const PlanText& p) {
  std::string s;
  for (const auto& st : p.steps) {
    s += st.operation + "(";
    for (std::size_t i = 0; i < st.args.size(); ++i) s += (i ? "," : "") + st.args[i];
    s += ") ";
  }
  return s;
}

}  // namespace

TEST_CASE("PDDL plans: comments, step numbers, durations") {
  auto p = read_ok(
      "; plan\n(pick ball1 rooma left)\n0.000: (move rooma roomb) [1.000]\n  2: (drop ball1 roomb left) ; x\n"
      "; cost = 3 (unit cost)\n");
  CHECK(steps(p) == "pick(ball1,rooma,left) move(rooma,roomb) drop(ball1,roomb,left) ");
  REQUIRE(p.steps.size() == 3);
  CHECK(location_string(p.steps[1].op_range) == "plan:3:9");
  CHECK(location_string(p.steps[2].arg_ranges[1]) == "plan:4:18");
  CHECK(p.steps[2].range.end - p.steps[2].range.begin == 23);
  CHECK(steps(read_ok("(noop)")) == "noop() ");
  CHECK(steps(t2r_test::pddl_fixture("blocksworld-p01.plan")->text().empty()
                  ? PlanText{}
                  : read_ok(t2r_test::pddl_fixture("blocksworld-p01.plan")->text())) ==
        "unstack(c,a) put-down(c) pick-up(b) stack(b,c) pick-up(a) stack(a,b) ");
}

TEST_CASE("Paper-notation plans: lines, separators, numbering") {
  auto p =
      read_ok("1. Open(Fridge)\n2) Pick(Lettuce, Fridge)\n3: Close(Fridge), GoTo(SinkBasin); Put(Lettuce,SinkBasin)\n");
  CHECK(steps(p) == "Open(Fridge) Pick(Lettuce,Fridge) Close(Fridge) GoTo(SinkBasin) Put(Lettuce,SinkBasin) ");
  CHECK(location_string(p.steps[1].arg_ranges[1]) == "plan:2:18");
  CHECK(location_string(p.steps[4].op_range) == "plan:3:36");
  CHECK(steps(read_ok("; comment\nToggleOn ( Faucet )\nWait()")) == "ToggleOn(Faucet) Wait() ");
}

TEST_CASE("JSON plans: strings in either notation and objects") {
  auto p = read_ok(R"J( ["Pick(Apple, Table)", "(put apple fridge)",
   {"action": "Open", "args": ["Fridge"], "note": {"x": [1, true, null]}}, "Slice(A\u0070ple)"] )J");
  CHECK(steps(p) == "Pick(Apple,Table) put(apple,fridge) Open(Fridge) Slice(Apple) ");
  CHECK(location_string(p.steps[0].arg_ranges[1]) == "plan:1:16");
  CHECK(location_string(p.steps[2].op_range) == "plan:2:16");
  CHECK(location_string(p.steps[3].op_range) == "plan:2:76");  // escaped: the whole string
  CHECK(read_ok("[]").steps.empty());
  CHECK(read_ok("  [ ]\n", PlanFormat::Json).steps.empty());
}

TEST_CASE("A text without steps is a plan of zero steps, in every format (VAL validates it)") {
  for (PlanFormat f : {PlanFormat::Auto, PlanFormat::Pddl, PlanFormat::Paper}) {
    for (const char* text : {"", "\n\n  \n", "; nothing\n\n", "; a comment\n;another\n"}) {
      INFO(text);
      auto p = read_plan_text(make_source("plan", text), f);
      REQUIRE(p.ok());
      CHECK(p->steps.empty());
      CHECK(p.diagnostics().empty());
    }
  }
  CHECK(read_ok("[]", PlanFormat::Json).steps.empty());
  CHECK(read_ok(" [ ] \n").steps.empty());
  // Text that is not a step is still an error, also when nothing else is there.
  CHECK(first_diagnostic(read_bad("()\n")) == "plan:1:1: E302: empty plan step '()': expected an operation name");
  CHECK(first_diagnostic(read_bad("", PlanFormat::Json)) == "plan:1:1: E308: expected a JSON array of plan steps");
}

TEST_CASE("Plan reading errors are pinned") {
  auto ds = read_bad("(pick a b)\n(move a\npick b)\n()\n");
  auto lines = diagnostic_lines(ds);
  REQUIRE(lines.size() == 3);
  CHECK(lines[0] == "plan:2:1: E302: plan step is not closed: expected ')' before the end of the line");
  CHECK(lines[1] == "plan:3:1: E302: expected '(' to start a plan step, found 'p'");
  CHECK(lines[2] == "plan:4:1: E302: empty plan step '()': expected an operation name");
  ds = read_bad("Pick(Apple Table)\nOpen Fridge\n");
  lines = diagnostic_lines(ds);
  REQUIRE(lines.size() == 2);
  CHECK(lines[0] == "plan:1:12: E302: expected ',' or ')' in 'Pick(...)', found 'T'");
  CHECK(lines[1] == "plan:2:6: E302: expected '(' after operation 'Open', found 'F'");
  CHECK(first_diagnostic(read_bad("(pick a) [3")) == "plan:1:10: E302: duration is not closed: expected ']'");
}

TEST_CASE("JSON plan errors are pinned") {
  CHECK(first_diagnostic(read_bad("[\"Pick(A)\", 3]")) ==
        "plan:1:13: E308: a plan step must be a string such as \"Pick(Apple, Table)\" or an object {\"action\": ..., "
        "\"args\": [...]}");
  CHECK(first_diagnostic(read_bad("[\"Pick(A)\"")) ==
        "plan:1:11: E308: expected ',' or ']' in the JSON array of plan steps");
  CHECK(first_diagnostic(read_bad("[\"Pick(A)]")) == "plan:1:2: E308: JSON string is not closed");
  CHECK(first_diagnostic(read_bad("[{\"args\": []}]")) == "plan:1:2: E308: plan step object has no \"action\"");
  CHECK(first_diagnostic(read_bad("[\"\"]")) == "plan:1:2: E302: this string holds no plan step");
  CHECK(first_diagnostic(read_bad("[] x")) == "plan:1:4: E308: unexpected text after the JSON array of plan steps");
  CHECK(first_diagnostic(read_bad("{}", PlanFormat::Json)) == "plan:1:1: E308: expected a JSON array of plan steps");
  std::string deep = "[{\"action\": \"a\", \"x\": " + std::string(100, '[') + std::string(100, ']') + "}]";
  CHECK(first_diagnostic(read_bad(deep)).find("E550: JSON nests deeper than 64 levels") != std::string::npos);
}

TEST_CASE("Plan reading stops after 100 errors and is linear on large inputs") {
  std::string junk;
  for (int i = 0; i < 1000; ++i) junk += "(\n";
  auto ds = read_bad(junk, PlanFormat::Pddl);
  REQUIRE(ds.size() == 101);
  CHECK(ds.items().back().code == "E551");
  std::string big;
  for (int i = 0; i < 200000; ++i) big += "(move rooma roomb)\n";
  auto p = read_ok(big);
  CHECK(p.steps.size() == 200000);
  std::string one_line(2'000'000, 'x');
  CHECK(first_diagnostic(read_bad(one_line)) ==
        "plan:1:2000001: E302: expected '(' after operation '" + one_line + "', found end of input");
}
