// `t2r llm prompt|answer|parse` end to end, as a user runs them: on shipped tasks and replies, and on broken input
// (missing files, a reply without a final plan, a hallucinated object, an undeclared operation, an unexecutable order,
// an unreadable state file). Exit codes: 0 valid, 1 rejected, 2 bad input.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "t2r_test/cli.hpp"

namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using t2r_test::run_cli;

const std::string kitchen = "tasks/domains/kitchen.t2r";
const std::string lettuce = "tasks/kitchen/wash_lettuce.task";
const std::string orange = "tasks/kitchen51/orange_juice.task";

// A file in the temporary directory, removed when the test ends.
struct TempFile {
  explicit TempFile(const std::string& name, const std::string& text)
      : path(std::filesystem::temp_directory_path() / ("t2r_llm_cli_" + std::to_string(::getpid()) + "_" + name)) {
    std::ofstream(path) << text;
  }
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
  std::string arg() const { return t2r_test::quote(path); }
  std::filesystem::path path;
};

// wash_lettuce after someone opened the fridge while the robot stood at it: the state the reply corpus answers.
const char* fridge_open_state =
    "# the fridge was opened by someone\n"
    "handempty, in(Lettuce, Fridge), in(Apple, CounterTop)\n"
    "dirty(Lettuce)\n"
    "feeds(Faucet, SinkBasin), near(Fridge)\n";

std::string reply(const std::string& name) { return "tests/fixtures/replies/" + name + ".txt"; }

}  // namespace

TEST_CASE("t2r llm parse: a valid reply from the state a file describes", "[cli][llm]") {
  TempFile state("open.state", fridge_open_state);
  auto r = run_cli("llm parse " + kitchen + " " + lettuce + " " + reply("terse") + " --state " + state.arg());
  CHECK(r.exit_code == 0);
  CHECK(r.err.empty());
  CHECK_THAT(r.out, StartsWith("Plan (from the final plan line, 9 steps):\n  1. Pick(Lettuce, Fridge)\n"));
  CHECK_THAT(r.out, Contains("  9. Close(Fridge)\nVerdict: Plan valid: 9 steps, cost 9, the goal holds.\n"));

  // The same reply from the task's initial state (fridge closed, robot elsewhere) is rejected at its first step.
  r = run_cli("llm parse " + kitchen + " " + lettuce + " " + reply("terse"));
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Contains("terse.txt:1:13: error[E401]: Plan failed to execute: step 1, Pick(Lettuce, Fridge), "
                             "is not executable: near(Fridge), not closed(Fridge) do not hold"));
  CHECK_THAT(r.out, Contains("Verdict: Plan failed to execute: step 1"));

  // A Markdown reply from a chatty model, read from standard input.
  r = run_cli("llm parse " + kitchen + " " + lettuce + " - --state " + state.arg() + " < " + reply("gpt_markdown"));
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("Verdict: Plan valid: 9 steps, cost 9, the goal holds.\n"));
}

TEST_CASE("t2r llm parse: the verifier's findings on wrong replies", "[cli][llm]") {
  TempFile state("open.state", fridge_open_state);
  const std::string base = "llm parse " + kitchen + " " + lettuce + " ";
  const std::string with_state = " --state " + state.arg();

  SECTION("an unexecutable order: the first failing step, what does not hold, exit 1") {
    auto r = run_cli(base + reply("unexecutable_order") + with_state);
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err, Contains("unexecutable_order.txt:5:36: error[E401]: Plan failed to execute: step 2, "
                               "Put(Lettuce, SinkBasin), is not executable: near(SinkBasin) does not hold"));
    CHECK_THAT(r.out, Contains("Verdict: Plan failed to execute: step 2, Put(Lettuce, SinkBasin)"));
  }
  SECTION("the goal missed: the unmet goal literals, exit 1") {
    auto r = run_cli(base + reply("goal_missed") + with_state);
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err, Contains("goal_missed.txt:6:3: error[E402]: Goal not satisfied after 5 steps: clean(Lettuce) "
                               "does not hold."));
  }
  SECTION("a hallucinated object: every mention, exit 2 (the reply names what the task does not have)") {
    auto r = run_cli(base + reply("hallucinated_object") + with_state);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("hallucinated_object.txt:5:66: error[E304]: unknown object 'Colander'"));
    CHECK_THAT(r.err, Contains("hallucinated_object.txt:5:128: error[E304]: unknown object 'Colander'"));
    CHECK_THAT(r.out, Contains("  3. Put(Lettuce, Colander)\n"));
    CHECK_THAT(r.out, Contains("Verdict: the plan names operations or objects the task does not have.\n"));
  }
  SECTION("an operation the domain does not have, and a near miss of an object's name") {
    auto r = run_cli(base + reply("undefined_operation") + with_state);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("undefined_operation.txt:5:36: error[E303]: unknown operation 'Wash'"));
    TempFile typo("typo.txt", "Final Plan: Pick(Letuce, Fridge)\n");
    r = run_cli(base + typo.arg() + with_state);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains(":1:18: error[E304]: unknown object 'Letuce': the task has no such object"));
    CHECK_THAT(r.err, Contains("note: did you mean 'Lettuce'?"));
  }
  SECTION("an operation not declared for the object's group (the Constraint Statement)") {
    TempFile open_counter("counter.txt", "Final Plan: GoTo(CounterTop), Open(CounterTop)\n");
    auto r = run_cli(base + open_counter.arg());
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains(":1:36: error[E306]: Open's 1st parameter r is Openable; CounterTop is CounterTop"));
    CHECK_THAT(r.err, Contains("note: 'Open' is also not declared for CounterTop: the domain declares it for "
                               "Openable"));
  }
  SECTION("a reply without a final plan: E310, exit 2") {
    auto r = run_cli(base + reply("no_final_plan") + with_state);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("no_final_plan.txt:1:1: error[E310]: no plan found in the reply"));
    CHECK(r.out.empty());
  }
}

TEST_CASE("t2r llm parse: bad input files and usage exit 2", "[cli][llm]") {
  const std::string base = "llm parse " + kitchen + " " + lettuce + " ";
  auto r = run_cli(base + "tests/fixtures/replies/no_such_reply.txt");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("error[E001]: cannot read 'tests/fixtures/replies/no_such_reply.txt'"));
  r = run_cli("llm parse " + kitchen + " tasks/kitchen/no_such.task " + reply("terse"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("cannot read 'tasks/kitchen/no_such.task'"));
  r = run_cli(base + reply("terse") + " --state /nonexistent/state.txt");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("cannot read '/nonexistent/state.txt'"));
  r = run_cli(base);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err,
             StartsWith("t2r llm parse: expected DOMAIN PROBLEM REPLY\nusage: t2r llm parse DOMAIN PROBLEM REPLY "
                        "[--from-state FILE] [--prefix PLAN]"));
  r = run_cli(base + reply("terse") + " --stat x");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "t2r llm parse: unknown option '--stat' (did you mean '--state'?); see `t2r llm parse --help`\n");
  r = run_cli("llm parse --help");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("Exit: 0 valid, 1 rejected by the verifier, 2 no plan or unknown names."));

  // Every atom of a state file that cannot be read is reported at its line and column (the reader of
  // `t2r plan --from-state`).
  TempFile bad("bad.state",
               "handempty, near(Fridge\nnot closed(Fridge)\nwet(Lettuce), in(Lettuce)\n  near(Colander)\n");
  r = run_cli(base + reply("terse") + " --state " + bad.arg());
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("bad.state:1:23: error[E170]: missing ')' after the arguments of 'near'"));
  CHECK_THAT(r.err, Contains("bad.state:2:1: error[E170]: a state lists the atoms that are true: leave a false atom "
                             "out"));
  CHECK_THAT(r.err, Contains("bad.state:3:1: error[E240]: unknown predicate 'wet'"));
  CHECK_THAT(r.err, Contains("bad.state:3:15: error[E242]: 'in' takes 2 argument(s), 1 given"));
  CHECK_THAT(r.err, Contains("bad.state:4:8: error[E241]: unknown object 'Colander'"));
  CHECK(r.out.empty());
}

TEST_CASE("t2r llm parse: verification from any state, with the task's changes, as `t2r validate`", "[cli][llm]") {
  const std::string alfred = "llm parse " + kitchen + " tasks/alfred20/wash_lettuce.task ";
  const std::string after =
      " --prefix tasks/alfred20/wash_lettuce.executed.plan --interferences make_lettuce_dirty_again";
  TempFile stale("stale.txt", "Final Plan: Put(Lettuce, Fridge), Close(Fridge)\n");
  auto r = run_cli(alfred + stale.arg() + after);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.out, Contains("  2. Close(Fridge)\nChange before step 1: Someone made the lettuce dirty again.\n"
                             "Verdict: Goal not satisfied after 2 steps: clean(Lettuce) does not hold.\n"));
  r = run_cli(alfred + "tasks/alfred20/wash_lettuce.dirty_again.replan.plan" + after);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("Change before step 1: Someone made the lettuce dirty again.\n"
                             "Verdict: Plan valid: 8 steps, cost 8, the goal holds.\n"));
  // --from-state is --state's long name, as in `t2r plan`.
  TempFile state("open.state", fridge_open_state);
  r = run_cli("llm parse " + kitchen + " " + lettuce + " " + reply("terse") + " --from-state " + state.arg());
  CHECK(r.exit_code == 0);
  // An undeclared operation: E403 by default, accepted with --allow-undeclared, as in `t2r validate`.
  const std::string wash = "llm parse tests/fixtures/validate/wash.t2r tests/fixtures/validate/wash.task ";
  TempFile wash_reply("wash.txt", "Final Plan: Wash(Apple)\n");
  r = run_cli(wash + wash_reply.arg());
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Contains(":1:13: error[E403]: step 1, Wash(Apple): 'Wash' is not declared for Apple"));
  r = run_cli(wash + wash_reply.arg() + " --allow-undeclared");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("Verdict: Plan valid: 1 step, cost 1, the goal holds.\n"));
}

TEST_CASE("t2r llm parse --json: the plan, where it was found, the resolved steps and the verdict", "[cli][llm]") {
  TempFile state("open.state", fridge_open_state);
  const std::string base = "llm parse --json " + kitchen + " " + lettuce + " ";
  auto r = run_cli(base + reply("terse") + " --state " + state.arg());
  CHECK(r.exit_code == 0);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["plan"]["source"] == "final_plan_line");
  CHECK(j["plan"]["steps"].size() == 9);
  const auto first = nlohmann::json::parse(
      R"J({"text": "Pick(Lettuce, Fridge)", "operation": "Pick", "args": ["Lettuce", "Fridge"], "line": 1,)J"
      R"J( "column": 13})J");
  CHECK(j["plan"]["steps"][0] == first);
  CHECK(j["resolved"][8] == "Close(Fridge)");
  CHECK(j["verdict"] == "valid");
  CHECK(j["text"] == "Plan valid: 9 steps, cost 9, the goal holds.");
  CHECK(j["exit_code"] == 0);
  SECTION("failures: the same exit code as without --json, and the diagnostics with line and column") {
    for (const char* name : {"no_final_plan", "hallucinated_object", "unexecutable_order", "goal_missed"}) {
      INFO(name);
      auto plain = run_cli("llm parse " + kitchen + " " + lettuce + " " + reply(name) + " --state " + state.arg());
      auto json = run_cli(base + reply(name) + " --state " + state.arg());
      CHECK(json.exit_code == plain.exit_code);
      CHECK(json.err == plain.err);
      auto d = nlohmann::json::parse(json.out);
      CHECK(d["exit_code"] == plain.exit_code);
      REQUIRE(!d["diagnostics"].empty());
      CHECK(d["diagnostics"][0]["line"].is_number_integer());
      CHECK(d["diagnostics"][0]["column"].is_number_integer());
    }
    auto none = nlohmann::json::parse(run_cli(base + reply("no_final_plan")).out);
    CHECK(none["plan"].is_null());
    CHECK(none["diagnostics"][0]["code"] == "E310");
    auto unknown = nlohmann::json::parse(run_cli(base + reply("hallucinated_object")).out);
    CHECK(unknown["plan"]["source"].is_string());
    CHECK(unknown["resolved"].is_null());
    CHECK(unknown["verdict"].is_null());
    CHECK(unknown["diagnostics"][0]["code"] == "E304");
    CHECK(unknown["diagnostics"][0]["file"] == reply("hallucinated_object"));
    CHECK(unknown["diagnostics"][0]["line"] == 5);
    CHECK(unknown["diagnostics"][0]["column"] == 66);
    auto usage = run_cli("llm parse --json " + kitchen);
    CHECK(usage.exit_code == 2);
    CHECK(nlohmann::json::parse(usage.out)["diagnostics"][0]["code"] == "usage");
  }
}

TEST_CASE("t2r llm prompt: the exact messages of each method", "[cli][llm]") {
  // The On-Planner after the suite's change: at the moment the task says (before step 4), with P, C, D and the query.
  auto r = run_cli("llm prompt " + kitchen + " " + orange + " --change block_juicer_with_pear");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, StartsWith("[system]\nYou are the task planner"));
  CHECK_THAT(r.out, Contains("Constraint Statement"));
  CHECK_THAT(r.out, Contains("Example 8:"));
  CHECK_THAT(r.out, Contains("Task: Make orange juice.\nProcess: GoTo(Fridge), Open(Fridge), Pick(Orange, Fridge), "
                             "Close(Fridge)\nChange: Someone blocked the juicer with a pear.\nOriginal Plan: "
                             "GoTo(Juicer), Put(Orange, Juicer), ToggleOn(Juicer), ToggleOff(Juicer)"));
  // An ablation drops its part; --at-step overrides the moment.
  auto no_c = run_cli("llm prompt --variant no-constraint " + kitchen + " " + orange +
                      " --at-step 2 --change block_juicer_with_pear");
  CHECK(no_c.exit_code == 0);
  CHECK(no_c.out.find("Constraint Statement") == std::string::npos);
  CHECK_THAT(no_c.out, Contains("Process: GoTo(Fridge), Open(Fridge)\n"));
  // A change with a condition happens when the condition first holds along the optimal plan.
  auto when = run_cli("llm prompt " + kitchen + " tasks/kitchen51/wash_pear.task --change close_fridge");
  CHECK(when.exit_code == 0);
  CHECK_THAT(when.out, Contains("Change: Someone closed the fridge.\nOriginal Plan: Put(Pear, Fridge), "
                                "Close(Fridge)"));
  // Without a change: the Off-Planner's program prompt; the prior methods' own prompts.
  auto off = run_cli("llm prompt " + kitchen + " " + orange);
  CHECK(off.exit_code == 0);
  CHECK_THAT(off.out, StartsWith("[user]\nfrom actions import goto, pick, put"));
  CHECK_THAT(off.out, Contains("def make_orange_juice():"));
  auto cape = run_cli("llm prompt --method cape " + kitchen + " " + orange);
  CHECK(cape.exit_code == 0);
  CHECK_THAT(cape.out, StartsWith("[user]\n"));
  auto im = run_cli("llm prompt --method innermono " + kitchen + " " + orange);
  CHECK(im.exit_code == 0);
  CHECK_THAT(im.out, Contains("Scene: "));
  CHECK_THAT(im.out, Contains("\nRobot:"));
}

TEST_CASE("t2r llm prompt: usage errors exit 2 with the reason", "[cli][llm]") {
  auto r = run_cli("llm prompt " + kitchen + " " + orange + " --change block_juicer");
  CHECK(r.exit_code == 2);
  CHECK(r.err ==
        "t2r llm prompt: unknown interference 'block_juicer': expected one of block_juicer_with_pear, "
        "orange_into_microwave, open_fridge, juicer_on, cup_moved, close_fridge; did you mean "
        "'block_juicer_with_pear'?\n");
  r = run_cli("llm prompt --method text2reactoin " + kitchen + " " + orange);
  CHECK(r.exit_code == 2);
  CHECK(r.err ==
        "t2r llm prompt: unknown method 'text2reactoin': expected one of text2reaction, no-problem, no-constraint, "
        "no-demos, one-step, answer-only, no-consequence, no-adjust, no-cause-consequence, ours-no-online, "
        "ours-err-offline, innermono, progprompt, cape, tot; did you mean 'text2reaction'?\n");
  r = run_cli("llm prompt --variant no-demo " + kitchen + " " + orange);
  CHECK(r.exit_code == 2);
  CHECK(r.err ==
        "t2r llm prompt: unknown variant 'no-demo': expected one of full, no-problem, no-constraint, no-demos, "
        "one-step, answer-only, no-consequence, no-adjust, no-cause-consequence; did you mean 'no-demos'?\n");
  r = run_cli("llm prompt " + kitchen + " " + orange + " --at-step many");
  CHECK(r.exit_code == 2);
  r = run_cli("llm prompt " + kitchen + " tasks/kitchen51/no_such.task");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("cannot read 'tasks/kitchen51/no_such.task'"));
  r = run_cli("llm prompt " + kitchen + " " + orange + " --prompts /nonexistent/prompts");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("error[E720]: prompt template '/nonexistent/prompts/problem_statement.txt' cannot be "
                             "read"));
  r = run_cli("llm prompt " + kitchen);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, StartsWith("usage: t2r llm prompt"));
}

TEST_CASE("t2r llm answer: the oracle's reply and its verdict for each kind of method", "[cli][llm]") {
  const std::string task = kitchen + " " + orange;
  SECTION("the On-Planner: a three-hop answer whose final plan verifies") {
    auto r = run_cli("llm answer " + task + " --change block_juicer_with_pear");
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, StartsWith("# backend: oracle"));
    CHECK_THAT(r.out, Contains("Step 1:\nCause: Someone blocked the juicer with a pear"));
    CHECK_THAT(r.out, Contains("Plan (from the final plan line, 11 steps):"));
    CHECK_THAT(r.out, Contains("Verdict: Plan valid: 11 steps, cost 11, the goal holds.\n"));
  }
  SECTION("the Off-Planner: a program whose actions verify from the initial state") {
    auto r = run_cli("llm answer " + task);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("def make_orange_juice():"));
    CHECK_THAT(r.out, Contains("Verdict: Plan valid: 8 steps, cost 8, the goal holds.\n"));
  }
  SECTION("ProgPrompt: the program's asserts answered by the simulator, its actions verified") {
    auto r = run_cli("llm answer --method progprompt " + task);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("assert("));
    CHECK_THAT(r.out, Contains("it runs as 8 actions:\n  1. GoTo(Fridge)\n"));
    CHECK_THAT(r.out, Contains("Verdict: Plan valid: 8 steps, cost 8, the goal holds.\n"));
  }
  SECTION("Inner Monologue and CAPE: one next action, executable now") {
    for (const char* m : {"innermono", "cape"}) {
      INFO(m);
      auto r = run_cli(std::string("llm answer --method ") + m + " " + task + " --change block_juicer_with_pear");
      CHECK(r.exit_code == 0);
      CHECK_THAT(r.out, Contains("Next action: GoTo("));
      CHECK_THAT(r.out, Contains("Verdict: executable now; the goal does not hold after it yet.\n"));
    }
  }
  SECTION("CAPE after the whole plan: the reply says Done, and the goal holds") {
    auto r = run_cli("llm answer --method cape " + task + " --at-step 99");
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("Next action: none (the reply says the task is done)\nVerdict: the goal holds: the "
                               "task is done.\n"));
  }
  SECTION("an ablation answers in its own format") {
    auto r = run_cli("llm answer --variant answer-only " + task + " --change block_juicer_with_pear");
    CHECK(r.exit_code == 0);
    CHECK(r.out.find("Cause:") == std::string::npos);
    CHECK_THAT(r.out, Contains("Final Plan: "));
    CHECK_THAT(r.out, Contains("Verdict: Plan valid: 11 steps, cost 11, the goal holds.\n"));
  }
}

TEST_CASE("t2r llm answer: an endpoint that cannot be reached exits 3; bad flags exit 2", "[cli][llm]") {
  auto r = run_cli("llm answer --llm openai --model m --retries 0 --base-url http://127.0.0.1:1/v1 " + kitchen + " " +
                   orange);
  CHECK(r.exit_code == 3);
  CHECK_THAT(r.err, Contains("t2r llm answer: error[E701]: cannot reach the openai server at http://127.0.0.1:1/v1"));
  r = run_cli("llm answer --llm openai " + kitchen + " " + orange);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("error[E712]"));
  r = run_cli("llm answer --llm gpt " + kitchen + " " + orange);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("error[E713]"));
  r = run_cli("llm answer --help");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("Exit: 0 ok (answer: the reply's plan or next action is valid), 1 the verifier rejects"));
  CHECK_THAT(r.out, Contains("--api-key-env NAME"));
}
