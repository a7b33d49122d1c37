// The reply parser and verifier on a corpus of realistic replies (tests/fixtures/replies): the plan each must
// yield and its verdict, and small replies in every notation the parser accepts.
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "t2r/engine/grounding.hpp"
#include "t2r/engine/plan_verifier.hpp"
#include "t2r/translators/native_parser.hpp"
#include "t2r/translators/reply_parser.hpp"

namespace {

using namespace t2r;

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Kitchen {
  domain::DomainPtr domain;
  domain::TaskPtr task;
};

const Kitchen& wash_lettuce() {
  static Kitchen k = [] {
    std::string dir = std::string(T2R_SOURCE_DIR) + "/tasks/";
    auto d = translators::parse_native_domain(domain::make_source("kitchen.t2r", slurp(dir + "domains/kitchen.t2r")));
    REQUIRE(d.ok());
    auto t = translators::parse_native_task(
        domain::make_source("wash_lettuce.task", slurp(dir + "kitchen/wash_lettuce.task")), d.value());
    REQUIRE(t.ok());
    return Kitchen{d.value(), t.value()};
  }();
  return k;
}

std::string steps_text(const domain::Task& task, const translators::Plan& p) {
  std::string s;
  for (const auto& st : p.steps) {
    if (!s.empty()) s += ", ";
    s += task.domain().schema(st.schema).name + "(";
    for (std::size_t i = 0; i < st.args.size(); ++i) s += (i ? ", " : "") + task.object(st.args[i]).name;
    s += ")";
  }
  return s;
}

translators::Plan parse_ok(const std::string& text) {
  const auto& k = wash_lettuce();
  auto r = translators::parse_reply(domain::make_source("reply", text), *k.task);
  INFO(domain::render(r.diagnostics()));
  REQUIRE(r.ok());
  return r->plan;
}

std::string plan_of(const std::string& text) { return steps_text(*wash_lettuce().task, parse_ok(text)); }

const std::string after_change =
    "Pick(Lettuce, Fridge), GoTo(SinkBasin), Put(Lettuce, SinkBasin), ToggleOn(Faucet), ToggleOff(Faucet), "
    "Pick(Lettuce, SinkBasin), GoTo(Fridge), Put(Lettuce, Fridge), Close(Fridge)";

// The corpus' situation: the robot went to the fridge, then someone opened it.
engine::State state_after_change(const engine::GroundedTask& g) {
  const auto& t = g.task();
  const auto& d = t.domain();
  engine::State s = g.initial_state();
  s = g.successor(s, g.find_action(d.find_schema("GoTo"), {t.find_object("Fridge")}));
  s.reset(g.find_atom({d.find_predicate("closed"), {t.find_object("Fridge")}}));
  return s;
}

struct Verdict {
  bool parsed = false;
  domain::Diagnostics diagnostics;
  engine::Verification verification;
  std::string plan;
};

Verdict check(const std::string& fixture) {
  const auto& k = wash_lettuce();
  static engine::GroundedTask g = [&] {
    engine::GroundingOptions opt;
    opt.may_change = k.task->interference_atoms();
    opt.may_change.push_back({k.domain->find_predicate("closed"), {k.task->find_object("Fridge")}});
    return engine::ground(k.task, opt).value();
  }();
  std::string path = std::string(T2R_SOURCE_DIR) + "/tests/fixtures/replies/" + fixture;
  auto file = domain::make_source(fixture, slurp(path));
  Verdict v;
  auto r = translators::parse_reply(file, *k.task);
  v.diagnostics = r.diagnostics();
  if (!r) return v;
  v.parsed = true;
  std::vector<engine::ActionCall> calls;
  std::vector<domain::SourceRange> ranges;
  for (const auto& st : r->plan.steps) {
    calls.push_back({st.schema, st.args});
    ranges.push_back(st.range);
  }
  v.plan = steps_text(*k.task, r->plan);
  v.verification = engine::verify_plan(g, state_after_change(g), calls, {}, &ranges);
  return v;
}

const domain::Diagnostic* find_code(const domain::Diagnostics& ds, const std::string& code) {
  for (const auto& d : ds) {
    if (d.code == code) return &d;
  }
  return nullptr;
}

}  // namespace

TEST_CASE("reply corpus: valid replies in four model styles yield the same verified plan", "[reply]") {
  for (const char* f :
       {"gpt_markdown.txt", "terse.txt", "json_fenced.txt", "llama_chatty.txt", "natural_language.txt"}) {
    INFO(f);
    Verdict v = check(f);
    INFO(domain::render(v.diagnostics));
    REQUIRE(v.parsed);
    CHECK(v.plan == after_change);
    CHECK(v.verification.valid());
    CHECK(v.verification.text == "Plan valid: 9 steps, cost 9, the goal holds.");
  }
}

TEST_CASE("reply corpus: the final plan wins over the per-step plans", "[reply]") {
  const auto& k = wash_lettuce();
  std::string text = slurp(std::string(T2R_SOURCE_DIR) + "/tests/fixtures/replies/llama_chatty.txt");
  auto r = translators::extract_reply_plan(domain::make_source("llama", text), *k.task);
  REQUIRE(r.ok());
  CHECK(r->source == translators::ReplyPlanSource::FinalPlanLine);
  REQUIRE(r->intermediate.size() == 2);
  CHECK(r->intermediate[0].steps.size() == 10);
  CHECK(r->intermediate[1].steps.size() == 9);
  auto j = translators::parse_reply(
      domain::make_source("json", slurp(std::string(T2R_SOURCE_DIR) + "/tests/fixtures/replies/json_fenced.txt")),
      *k.task);
  REQUIRE(j.ok());
  CHECK(j->text.source == translators::ReplyPlanSource::Json);
  CHECK(j->intermediate.size() == 1);
}

TEST_CASE("reply corpus: a hallucinated object is reported with its position, never replaced", "[reply]") {
  Verdict v = check("hallucinated_object.txt");
  CHECK_FALSE(v.parsed);
  const domain::Diagnostic* d = find_code(v.diagnostics, "E304");
  REQUIRE(d != nullptr);
  CHECK(d->message == "unknown object 'Colander': the task has no such object");
  CHECK(domain::location_string(d->range) == "hallucinated_object.txt:5:66");
  std::size_t count = 0;
  for (const auto& x : v.diagnostics) count += x.code == "E304";
  CHECK(count == 2);  // both uses in the final plan, none from the per-step plan
}

TEST_CASE("reply corpus: an undefined operation is E303", "[reply]") {
  Verdict v = check("undefined_operation.txt");
  CHECK_FALSE(v.parsed);
  const domain::Diagnostic* d = find_code(v.diagnostics, "E303");
  REQUIRE(d != nullptr);
  CHECK(d->message == "unknown operation 'Wash'");
  CHECK(domain::location_string(d->range) == "undefined_operation.txt:5:36");
}

TEST_CASE("reply corpus: an unexecutable order is rejected at its step (E401)", "[reply]") {
  Verdict v = check("unexecutable_order.txt");
  REQUIRE(v.parsed);
  CHECK(v.verification.verdict == engine::VerifyVerdict::StepFailed);
  const domain::Diagnostic* d = find_code(v.verification.diagnostics, "E401");
  REQUIRE(d != nullptr);
  CHECK(d->message ==
        "Plan failed to execute: step 2, Put(Lettuce, SinkBasin), is not executable: near(SinkBasin) does not hold "
        "(it needs: set near(SinkBasin) to true).");
  CHECK(domain::location_string(d->range) == "unexecutable_order.txt:5:36");
}

TEST_CASE("reply corpus: a plan missing the goal is E402 naming the unmet literals", "[reply]") {
  Verdict v = check("goal_missed.txt");
  REQUIRE(v.parsed);
  CHECK(v.verification.verdict == engine::VerifyVerdict::GoalNotSatisfied);
  REQUIRE(find_code(v.verification.diagnostics, "E402") != nullptr);
  CHECK(v.verification.text == "Goal not satisfied after 5 steps: clean(Lettuce) does not hold.");
}

TEST_CASE("reply corpus: a reply without a final plan is E310", "[reply]") {
  Verdict v = check("no_final_plan.txt");
  CHECK_FALSE(v.parsed);
  const domain::Diagnostic* d = find_code(v.diagnostics, "E310");
  REQUIRE(d != nullptr);
  CHECK(d->message ==
        "no plan found in the reply: expected a line 'Final Plan: ...', a JSON array of actions or a list of actions");
  CHECK(domain::location_string(d->range) == "no_final_plan.txt:1:1");
}

TEST_CASE("reply parser: notations, casing and separators", "[reply]") {
  CHECK(plan_of("Final Plan: GoTo(Fridge), Open(Fridge)") == "GoTo(Fridge), Open(Fridge)");
  CHECK(plan_of("final plan: goto(fridge); open(fridge)") == "GoTo(Fridge), Open(Fridge)");
  CHECK(plan_of("Final Plan: [GoTo(Fridge) -> Open(Fridge)]") == "GoTo(Fridge), Open(Fridge)");
  CHECK(plan_of("**Final Plan:** `goto fridge`, `toggle_on faucet`") == "GoTo(Fridge), ToggleOn(Faucet)");
  CHECK(plan_of("Final Plan: Toggle On(Faucet), toggle-off(faucet)") == "ToggleOn(Faucet), ToggleOff(Faucet)");
  CHECK(plan_of("Final Plan: 1. GoTo(Fridge) 2. Open(Fridge) 3. Pick(Lettuce, Fridge)") ==
        "GoTo(Fridge), Open(Fridge), Pick(Lettuce, Fridge)");
  CHECK(plan_of("Final Plan: (goto fridge) (open fridge)") == "GoTo(Fridge), Open(Fridge)");
  CHECK(plan_of("[\"GoTo(Fridge)\", \"(open fridge)\"]") == "GoTo(Fridge), Open(Fridge)");
  CHECK(plan_of("[[\"goto\", \"fridge\"], [\"pick\", \"lettuce\", \"fridge\"]]") ==
        "GoTo(Fridge), Pick(Lettuce, Fridge)");
  CHECK(plan_of("{\"plan\": [{\"action\": \"Open\", \"args\": [\"Fridge\"]}]}") == "Open(Fridge)");
  CHECK(plan_of("def put_lettuce():\n    # 1: get there\n    goto('Fridge')\n    # 2: open\n    open('fridge')\n") ==
        "GoTo(Fridge), Open(Fridge)");
  CHECK(plan_of("Step 1: GoTo(Fridge)\nStep 2: Open(Fridge)\n") == "GoTo(Fridge), Open(Fridge)");
  CHECK(plan_of("Robot action: Pick(Lettuce, Fridge)") == "Pick(Lettuce, Fridge)");
  CHECK(plan_of("Final Plan: PickupObject(Lettuce, Fridge), navigate to the sink basin") ==
        "Pick(Lettuce, Fridge), GoTo(SinkBasin)");
  CHECK(plan_of("Final Plan: Pick the washed lettuce from the fridge.") == "Pick(Lettuce, Fridge)");
  CHECK(plan_of("Final Plan: GoTo(Fridge), Close(Fridge). This keeps the lettuce cold.") ==
        "GoTo(Fridge), Close(Fridge)");
  CHECK(plan_of("- GoTo(Fridge)\n- Open(Fridge)\n\nThat's all.") == "GoTo(Fridge), Open(Fridge)");
  CHECK(plan_of("Final Plan: []").empty());
}

TEST_CASE("reply parser: a reply that says there is no plan is E310 with its words", "[reply]") {
  const auto& k = wash_lettuce();
  auto r =
      translators::parse_reply(domain::make_source("r", "Step 1:\nCause: x\nFinal Plan: none - impossible."), *k.task);
  REQUIRE_FALSE(r.ok());
  REQUIRE(r.diagnostics().size() == 1);
  CHECK(r.diagnostics().items()[0].code == "E310");
  CHECK(r.diagnostics().items()[0].message == "the reply gives no plan: 'none - impossible.'");
  CHECK(domain::location_string(r.diagnostics().items()[0].range) == "r:3:13");
}

TEST_CASE("reply parser: a near miss gets a did-you-mean note", "[reply]") {
  const auto& k = wash_lettuce();
  auto r = translators::parse_reply(domain::make_source("r", "Final Plan: GoTo(Frige)"), *k.task);
  REQUIRE_FALSE(r.ok());
  const auto& d = r.diagnostics().items()[0];
  CHECK(d.code == "E304");
  CHECK(domain::location_string(d.range) == "r:1:18");
  REQUIRE(d.notes.size() == 1);
  CHECK(d.notes[0].message == "did you mean 'Fridge'?");
}

TEST_CASE("reply parser: skipped words inside a plan are warned about (W311)", "[reply]") {
  const auto& k = wash_lettuce();
  auto r = translators::parse_reply(domain::make_source("r", "Final Plan: GoTo(Fridge), wash lettuce"), *k.task);
  REQUIRE(r.ok());
  CHECK(r->plan.steps.size() == 1);
  REQUIRE(r.diagnostics().size() == 1);
  CHECK(r.diagnostics().items()[0].code == "W311");
  CHECK(r.diagnostics().items()[0].message == "skipped 'wash lettuce' in the plan: it names no operation");
}

TEST_CASE("reply parser: garbage never crashes", "[reply]") {
  const auto& k = wash_lettuce();
  for (std::string text :
       std::vector<std::string>{"", "(((((", ")))", "Final Plan:", "[{\"action\": ", "```json\n[1, 2", "Step 1:\n\n\n",
                                "Final Plan: ((goto fridge)", std::string(10000, '(') + "x"}) {
    auto r = translators::parse_reply(domain::make_source("r", text), *k.task);
    CHECK((r.ok() || r.diagnostics().has_errors()));
  }
}

TEST_CASE("reply: a damaged byte inside a name keeps the name unknown instead of being dropped", "[reply]") {
  const auto& k = wash_lettuce();
  for (const std::string bad : {"\xff", "\xc3", "\x80", "\xed\xa0\x80"}) {
    INFO("byte(s) " << static_cast<int>(static_cast<unsigned char>(bad[0])));
    const std::string text = "Final Plan: [GoTo(Fridge), Open(Fridge), Pick(Lettuce" + bad + ", Fridge)]";
    auto r = translators::parse_reply(domain::make_source("reply", text), *k.task);
    REQUIRE_FALSE(r.ok());
    const domain::Diagnostic* d = find_code(r.diagnostics(), "E304");
    REQUIRE(d != nullptr);
    CHECK(d->message == "unknown object 'Lettuce" + bad + "': the task has no such object");
    CHECK(domain::location_string(d->range) == "reply:1:47");
    // In the words notation too.
    auto w = translators::parse_reply(domain::make_source("reply", "Final Plan: pick lettuce" + bad + " fridge"),
                                      *k.task);
    CHECK(find_code(w.diagnostics(), "E304") != nullptr);
  }
}

TEST_CASE("reply: well-formed UTF-8 between steps still separates them", "[reply]") {
  CHECK(plan_of("Final Plan: GoTo(Fridge) \xe2\x86\x92 Open(Fridge) \xe2\x86\x92 Pick(Lettuce, Fridge)") ==
        "GoTo(Fridge), Open(Fridge), Pick(Lettuce, Fridge)");
  CHECK(plan_of("Final Plan: [GoTo(Fridge)\xe2\x80\x94Open(Fridge)]") == "GoTo(Fridge), Open(Fridge)");
}
