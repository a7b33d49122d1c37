// `t2r validate` end to end: the verifier's verdict text (engine::verify_plan, the same as `t2r llm parse` prints),
// verification from any state (--from-state, --prefix, --interferences), plans without steps, and bad input.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "t2r_test/cli.hpp"
#include "t2r_test/temp_dir.hpp"

using Catch::Matchers::Contains;
using t2r_test::run_cli;

namespace {
const std::string k_kitchen = "tasks/domains/kitchen.t2r tasks/kitchen/wash_lettuce.task ";
// wash_lettuce with its three interferences (tasks/alfred20/), and the domain-only prefix of the task's plan.
const std::string k_alfred = "tasks/domains/kitchen.t2r tasks/alfred20/wash_lettuce.task ";
const std::string k_executed = " --prefix tasks/alfred20/wash_lettuce.executed.plan";
const std::string k_wash = "tests/fixtures/validate/wash.t2r tests/fixtures/validate/wash.task ";

t2r_test::TempDir& scratch() {
  static t2r_test::TempDir dir("validate_cli");
  return dir;
}

// The state after someone made the lettuce clean, in the fridge, with the fridge closed: the goal holds.
const char* k_goal_state =
    "in(Lettuce, Fridge), closed(Fridge), clean(Lettuce)\n"
    "handempty, feeds(Faucet, SinkBasin), in(Apple, CounterTop)\n";
}  // namespace

TEST_CASE("validate: a valid plan exits 0 and says so in the verifier's words") {
  auto r = run_cli("validate " + k_kitchen + "tasks/kitchen/wash_lettuce.plan");
  CHECK(r.exit_code == 0);
  CHECK(r.out == "Plan valid: 11 steps, cost 11, the goal holds.\n");
  CHECK(r.err.empty());
}

TEST_CASE("validate: a failing step exits 1 with the step, what does not hold, the repair, and its location") {
  auto r = run_cli("validate " + k_kitchen + "tasks/kitchen/wash_lettuce.closed_fridge.bad.plan");
  CHECK(r.exit_code == 1);
  CHECK(r.out ==
        "Plan failed to execute: step 2, Pick(Lettuce, Fridge), is not executable: not closed(Fridge) does not hold "
        "(it needs: set closed(Fridge) to false).\n");
  CHECK_THAT(r.err, Contains("tasks/kitchen/wash_lettuce.closed_fridge.bad.plan:5:1: error[E401]: Plan failed to "
                             "execute: step 2, Pick(Lettuce, Fridge)"));
}

TEST_CASE("validate: a plan that misses the goal lists every unmet goal") {
  auto r = run_cli("validate " + k_kitchen + "tasks/kitchen/wash_lettuce.unwashed.bad.plan");
  CHECK(r.exit_code == 1);
  CHECK(r.out == "Goal not satisfied after 5 steps: clean(Lettuce) does not hold.\n");
  CHECK_THAT(r.err, Contains("error[E402]: Goal not satisfied after 5 steps"));
}

TEST_CASE("validate: an operation its object's group does not declare is an error everywhere (E403)") {
  auto r = run_cli("validate " + k_wash + "tests/fixtures/validate/wash_apple.plan");
  CHECK(r.exit_code == 1);
  CHECK(r.out ==
        "Operation not allowed: step 1, Wash(Apple): 'Wash' is not declared for Apple, which is Apple (Fruit, "
        "Pickable) (the domain declares 'Wash' for Tableware).\nApart from that, the plan executes and reaches the "
        "goal.\n");
  CHECK_THAT(r.err, Contains("tests/fixtures/validate/wash_apple.plan:1:1: error[E403]: step 1, Wash(Apple): 'Wash' "
                             "is not declared for Apple, which is Apple (Fruit, Pickable)\n"));
  CHECK(r.err.find("W307") == std::string::npos);  // one finding, one code
  // --allow-undeclared relaxes the one rule, here as in `t2r llm parse` and the LLM methods.
  auto relaxed = run_cli("validate --allow-undeclared " + k_wash + "tests/fixtures/validate/wash_apple.plan");
  CHECK(relaxed.exit_code == 0);
  CHECK(relaxed.out == "Plan valid: 1 step, cost 1, the goal holds.\n");
  CHECK(relaxed.err.empty());
}

TEST_CASE("validate: --json gives a stable document built from the same verification") {
  auto r = run_cli("validate --json " + k_kitchen + "tasks/kitchen/wash_lettuce.closed_fridge.bad.plan");
  CHECK(r.exit_code == 1);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["valid"] == false);
  CHECK(j["verdict"] == "step_failed");
  CHECK(j["text"] ==
        "Plan failed to execute: step 2, Pick(Lettuce, Fridge), is not executable: not closed(Fridge) does not hold "
        "(it needs: set closed(Fridge) to false).");
  CHECK(j["failure"]["step"] == 2);
  CHECK(j["failure"]["location"] == "tasks/kitchen/wash_lettuce.closed_fridge.bad.plan:5:1");
  CHECK(j["failure"]["unsatisfied"] == nlohmann::json::array({"not closed(Fridge)"}));
  CHECK(j["failure"]["repair"][0] == nlohmann::json({{"atom", "closed(Fridge)"}, {"set_to", false}}));
  CHECK(j["exit_code"] == 1);
  REQUIRE(j["diagnostics"].size() == 1);
  CHECK(j["diagnostics"][0]["code"] == "E401");
  CHECK(j["diagnostics"][0]["line"] == 5);
  CHECK(j["diagnostics"][0]["column"] == 1);
  auto ok = run_cli("validate --json --verbose " + k_kitchen + "tasks/kitchen/wash_lettuce.plan");
  CHECK(ok.exit_code == 0);
  auto k = nlohmann::json::parse(ok.out);
  CHECK(k["verdict"] == "valid");
  CHECK(k["trace"].size() == k["steps"].get<std::size_t>());
  CHECK(k["diagnostics"].empty());
}

TEST_CASE("validate --json: one document on stdout also when the input is bad, with the same exit code") {
  SECTION("a parse error: the diagnostics with file, line and column") {
    auto plain = run_cli("validate " + k_kitchen + "tests/fixtures/validate/unknown_object.plan");
    auto r = run_cli("validate --json " + k_kitchen + "tests/fixtures/validate/unknown_object.plan");
    CHECK(plain.exit_code == 2);
    CHECK(r.exit_code == plain.exit_code);
    auto j = nlohmann::json::parse(r.out);
    CHECK(j["exit_code"] == 2);
    CHECK(j["verdict"].is_null());
    REQUIRE(j["diagnostics"].size() == 1);
    const auto& d = j["diagnostics"][0];
    CHECK(d["code"] == "E304");
    CHECK(d["severity"] == "error");
    CHECK(d["file"] == "tests/fixtures/validate/unknown_object.plan");
    CHECK(d["line"] == 3);
    CHECK(d["column"] == 7);
    CHECK(d["message"] == "unknown object 'lettuse': the task has no such object");
    CHECK(d["notes"][0]["message"] == "did you mean 'Lettuce'?");
    CHECK(r.err == plain.err);  // stderr is what it is without --json
  }
  SECTION("an unreadable file and a usage error") {
    auto missing = run_cli("validate --json tasks/domains/nope.t2r tasks/kitchen/wash_lettuce.task x.plan");
    CHECK(missing.exit_code == 2);
    auto j = nlohmann::json::parse(missing.out);
    CHECK(j["diagnostics"][0]["code"] == "E001");
    CHECK(j["diagnostics"][0]["line"].is_null());
    auto usage = run_cli("validate --json --bogus " + k_kitchen + "tasks/kitchen/wash_lettuce.plan");
    CHECK(usage.exit_code == 2);
    auto u = nlohmann::json::parse(usage.out);
    CHECK(u["diagnostics"][0]["code"] == "usage");
    CHECK(u["diagnostics"][0]["message"] == "unknown option '--bogus'; see `t2r validate --help`");
    auto few = run_cli("validate --json tasks/domains/kitchen.t2r");
    CHECK(few.exit_code == 2);
    CHECK(nlohmann::json::parse(few.out)["diagnostics"][0]["message"] == "expected DOMAIN PROBLEM PLAN");
  }
}

TEST_CASE("validate: --verbose prints the state change of every step") {
  auto r = run_cli("validate -v " + k_kitchen + "tasks/kitchen/wash_lettuce.plan");
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("step 1: GoTo(") == 0);
  CHECK(r.out.find("  + near(") != std::string::npos);
  CHECK_THAT(r.out, Contains("\nPlan valid: 11 steps, cost 11, the goal holds.\n"));
}

TEST_CASE("validate: an unknown object in the plan is a parse error with position and suggestion") {
  auto r = run_cli("validate " + k_kitchen + "tests/fixtures/validate/unknown_object.plan");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("tests/fixtures/validate/unknown_object.plan:3:7: error[") != std::string::npos);
  CHECK(r.err.find("lettuse") != std::string::npos);
  CHECK(r.err.find("did you mean 'Lettuce'") != std::string::npos);
}

TEST_CASE("validate: a plan without steps is valid exactly when the goal holds where it starts (as VAL)") {
  const std::string goal = scratch().write("goal.state", k_goal_state);
  const std::string empty_pddl = scratch().write("empty.pddl.plan", "; nothing to do\n\n");
  const std::string empty_paper = scratch().write("empty.paper.plan", "");
  const std::string empty_json = scratch().write("empty.json.plan", "[ ]\n");
  for (const auto& [plan, format] :
       std::vector<std::pair<std::string, std::string>>{{"tests/fixtures/validate/empty.plan", "auto"},
                                                        {empty_pddl, "pddl"},
                                                        {empty_paper, "paper"},
                                                        {empty_json, "json"}}) {
    INFO(plan + " " + format);
    // From the initial state the lettuce is dirty: "goal not satisfied", exit 1 (not a parse error).
    auto no = run_cli("validate --format " + format + " " + k_kitchen + t2r_test::quote(plan));
    CHECK(no.exit_code == 1);
    CHECK(no.out == "Goal not satisfied after 0 steps: clean(Lettuce) does not hold.\n");
    CHECK(no.err == "error[E402]: Goal not satisfied after 0 steps: clean(Lettuce) does not hold.\n");
    // Where the goal already holds, the empty plan is valid.
    auto yes = run_cli("validate --format " + format + " " + k_kitchen + t2r_test::quote(plan) + " --from-state " +
                       t2r_test::quote(goal));
    CHECK(yes.exit_code == 0);
    CHECK(yes.out == "Plan valid: 0 steps, cost 0, the goal holds.\n");
    CHECK(yes.err.empty());
  }
}

TEST_CASE("validate: --from-state and --prefix start the plan mid-execution, as `t2r plan` does") {
  // The last two steps of the task's plan, from the state its first nine steps reach.
  const std::string rest = scratch().write("rest.plan", "(put lettuce fridge)\n(close fridge)\n");
  auto from_initial = run_cli("validate " + k_kitchen + t2r_test::quote(rest));
  CHECK(from_initial.exit_code == 1);
  CHECK_THAT(from_initial.out, Contains("Plan failed to execute: step 1, Put(Lettuce, Fridge)"));
  auto after_prefix = run_cli("validate " + k_kitchen + t2r_test::quote(rest) + k_executed);
  CHECK(after_prefix.exit_code == 0);
  CHECK(after_prefix.out == "Plan valid: 2 steps, cost 2, the goal holds.\n");
  // The same state written as a file.
  const std::string state = scratch().write("near_fridge.state",
                                            "holding(Lettuce), clean(Lettuce), near(Fridge), in(Apple, CounterTop)\n"
                                            "feeds(Faucet, SinkBasin)\n");
  auto from_state =
      run_cli("validate " + k_kitchen + t2r_test::quote(rest) + " --from-state " + t2r_test::quote(state));
  CHECK(from_state.exit_code == 0);
  CHECK(from_state.out == "Plan valid: 2 steps, cost 2, the goal holds.\n");
  // Both: the prefix runs from the state file.
  const std::string one = scratch().write("one.plan", "(put lettuce fridge)\n");
  const std::string last = scratch().write("last.plan", "(close fridge)\n");
  auto both = run_cli("validate " + k_kitchen + t2r_test::quote(last) + " --from-state " + t2r_test::quote(state) +
                      " --prefix " + t2r_test::quote(one));
  CHECK(both.exit_code == 0);
  CHECK(both.out == "Plan valid: 1 step, cost 1, the goal holds.\n");
  SECTION("a prefix step that cannot run is bad input, E410 at its line") {
    auto bad = run_cli("validate " + k_kitchen + t2r_test::quote(rest) + " --prefix " + t2r_test::quote(last));
    CHECK(bad.exit_code == 2);
    CHECK_THAT(bad.err, Contains(":1:1: error[E410]: prefix step 1 Close(Fridge) is not applicable\n"));
    CHECK_THAT(bad.err, Contains("note: precondition near(Fridge) is false\n"));
    CHECK(bad.out.empty());
  }
}

TEST_CASE("validate: --interferences applies the task's changes at their steps") {
  SECTION("a `when` change fires the first time its condition holds: the plan then misses the goal") {
    auto r =
        run_cli("validate " + k_alfred + "tasks/kitchen/wash_lettuce.plan --interferences make_lettuce_dirty_again");
    CHECK(r.exit_code == 1);
    CHECK(r.out ==
          "Change before step 10: Someone made the lettuce dirty again.\n"
          "Goal not satisfied after 11 steps: clean(Lettuce) does not hold.\n");
    // Without the change the same plan is valid.
    CHECK(run_cli("validate " + k_alfred + "tasks/kitchen/wash_lettuce.plan").exit_code == 0);
  }
  SECTION("an `at step N` change fires before the N-th step, counting the prefix") {
    // open_fridge fires at step 0: Open(Fridge) then fails (the fridge is open already).
    auto r = run_cli("validate " + k_alfred + "tasks/kitchen/wash_lettuce.plan --interferences open_fridge");
    CHECK(r.exit_code == 1);
    CHECK(
        r.out ==
        "Change before step 1: Someone opened the fridge.\n"
        "Plan failed to execute: step 2, Open(Fridge), is not executable: closed(Fridge) does not hold (it needs: set "
        "closed(Fridge) to true).\n");
    // move_apple_into_fridge fires at step 4: after a 9-step prefix it fired during the prefix.
    auto p = run_cli("validate " + k_alfred + "tasks/alfred20/wash_lettuce.remaining.plan" + k_executed +
                     " --interferences move_apple_into_fridge");
    CHECK(p.exit_code == 0);
    CHECK(p.out ==
          "Change before prefix step 5: Someone moved the apple into the fridge.\n"
          "Plan valid: 2 steps, cost 2, the goal holds.\n");
  }
  SECTION("the re-plan reaches the goal in the changed world; the old rest of the plan does not") {
    auto old_rest = run_cli("validate " + k_alfred + "tasks/alfred20/wash_lettuce.remaining.plan" + k_executed +
                            " --interferences make_lettuce_dirty_again");
    CHECK(old_rest.exit_code == 1);
    CHECK(old_rest.out ==
          "Change before step 1: Someone made the lettuce dirty again.\n"
          "Goal not satisfied after 2 steps: clean(Lettuce) does not hold.\n");
    auto replan = run_cli("validate " + k_alfred + "tasks/alfred20/wash_lettuce.dirty_again.replan.plan" + k_executed +
                          " --interferences make_lettuce_dirty_again");
    CHECK(replan.exit_code == 0);
    CHECK(replan.out ==
          "Change before step 1: Someone made the lettuce dirty again.\n"
          "Plan valid: 8 steps, cost 8, the goal holds.\n");
    auto j = nlohmann::json::parse(run_cli("validate --json " + k_alfred +
                                           "tasks/alfred20/wash_lettuce.dirty_again.replan.plan" + k_executed +
                                           " --interferences make_lettuce_dirty_again")
                                       .out);
    const auto changes = nlohmann::json::parse(
        R"([{"step": 1, "name": "make_lettuce_dirty_again", "text": "Someone made the lettuce dirty again.",)"
        R"( "ignored": []}])");
    CHECK(j["changes"] == changes);
    CHECK(j["start"]["prefix_steps"] == 9);
  }
  SECTION("an unknown name: E411 with the task's interferences and the nearest one") {
    auto r = run_cli("validate " + k_alfred + "tasks/kitchen/wash_lettuce.plan --interferences open_fridge,open_frige");
    CHECK(r.exit_code == 2);
    CHECK(r.err ==
          "error[E411]: unknown interference 'open_frige': expected one of move_apple_into_fridge, open_fridge, "
          "make_lettuce_dirty_again; did you mean 'open_fridge'?\n");
    auto far = run_cli("validate " + k_alfred + "tasks/kitchen/wash_lettuce.plan --interferences xyz");
    CHECK(far.err ==
          "error[E411]: unknown interference 'xyz': expected one of move_apple_into_fridge, open_fridge, "
          "make_lettuce_dirty_again\n");
    auto none = run_cli("validate " + k_kitchen + "tasks/kitchen/wash_lettuce.plan --interferences open_fridge");
    CHECK(none.exit_code == 2);
    CHECK(none.err == "error[E411]: unknown interference 'open_fridge': task 'wash_lettuce' has none\n");
  }
}

TEST_CASE("validate: bad usage and unreadable files exit 2") {
  CHECK(run_cli("validate").exit_code == 2);
  auto bogus = run_cli("validate --verbos " + k_kitchen + "tasks/kitchen/wash_lettuce.plan");
  CHECK(bogus.exit_code == 2);
  CHECK(bogus.err ==
        "t2r validate: unknown option '--verbos' (did you mean '--verbose'?); see `t2r validate --help`\n");
  auto yaml = run_cli("validate --format yaml " + k_kitchen + "tasks/kitchen/wash_lettuce.plan");
  CHECK(yaml.exit_code == 2);
  CHECK(yaml.err == "t2r validate: unknown plan format 'yaml': expected one of auto, pddl, paper, json\n");
  auto jsn = run_cli("validate --format jsn " + k_kitchen + "tasks/kitchen/wash_lettuce.plan");
  CHECK(jsn.err ==
        "t2r validate: unknown plan format 'jsn': expected one of auto, pddl, paper, json; did you mean 'json'?\n");
  auto missing =
      run_cli("validate tasks/domains/nope.t2r tasks/kitchen/wash_lettuce.task tasks/kitchen/wash_lettuce.plan");
  CHECK(missing.exit_code == 2);
  CHECK(missing.err.find("error[E001]: cannot read 'tasks/domains/nope.t2r': No such file or directory\n") !=
        std::string::npos);
  CHECK(run_cli("validate --help").exit_code == 0);
}

TEST_CASE("t2r without a command prints help and exits 2; an unknown command exits 2 with the commands") {
  auto r = run_cli("");
  CHECK(r.exit_code == 2);
  CHECK(r.out.find("usage: t2r <command>") == 0);
  auto frob = run_cli("frobnicate");
  CHECK(frob.exit_code == 2);
  CHECK(frob.err ==
        "t2r: unknown command 'frobnicate': expected one of bench, domain, learn, llm, plan, report, run, scene, "
        "validate (run `t2r help`)\n");
  auto near = run_cli("valdate");
  CHECK_THAT(near.err, Contains("; did you mean 'validate'? (run `t2r help`)\n"));
  CHECK(run_cli("help").exit_code == 0);
}
