// End-to-end checks of `t2r plan` on the shipped PDDL families: output shape, exit codes, limits, re-planning.
#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "t2r_test/cli.hpp"
#include "t2r_test/pddl_helpers.hpp"
#include "t2r_test/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path k_pddl = fs::path(T2R_SOURCE_DIR) / "tasks/pddl";

using Run = t2r_test::CliRun;

Run run_plan(const std::string& args) { return t2r_test::run_cli("plan " + args); }

std::string family(const std::string& f, const std::string& problem) {
  return "\"" + (k_pddl / f / "domain.pddl").string() + "\" \"" + (k_pddl / f / problem).string() + "\"";
}

// Files of this executable's tests, removed at exit with their directory.
fs::path write_temp(const std::string& name, const std::string& text) {
  static const t2r_test::TempDir dir("plan_cli");
  return dir.write(name, text);
}

}  // namespace

TEST_CASE("t2r plan prints the plan and statistics as Fast Downward does") {
  Run r = run_plan(family("gripper", "gripper-n002.pddl"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.rfind("(pick ball", 0) == 0);
  CHECK(r.out.find("; cost = 5 (unit cost)\n") != std::string::npos);
  CHECK(r.out.find("Expanded ") != std::string::npos);
  CHECK(r.out.find(" state(s).\nGenerated ") != std::string::npos);
  CHECK(r.out.find("Evaluated ") != std::string::npos);
  CHECK(r.out.find("Search time: ") != std::string::npos);
  CHECK(r.out.find("Peak memory: ") != std::string::npos);
  CHECK(r.out.find("Plan length: 5 step(s).\n") != std::string::npos);
}

TEST_CASE("t2r plan finds the hand-checked optimal lengths with every admissible heuristic") {
  struct Case {
    const char* fam;
    const char* problem;
    int cost;
  };
  for (const Case& c : {Case{"gripper", "gripper-n004.pddl", 11}, Case{"gripper", "gripper-n001.pddl", 3},
                        Case{"blocksworld", "sussman.pddl", 6}, Case{"blocksworld", "reverse-4.pddl", 8},
                        Case{"blocksworld", "reverse-5.pddl", 10}}) {
    for (const char* h : {"blind", "hmax", "lmcut", "lmcut --no-incremental"}) {
      Run r = run_plan(family(c.fam, c.problem) + " --heuristic " + h);
      INFO(c.problem << " " << h << "\n" << r.err);
      REQUIRE(r.exit_code == 0);
      CHECK(r.out.find("; cost = " + std::to_string(c.cost) + " (unit cost)") != std::string::npos);
    }
  }
}

TEST_CASE("t2r plan --json reports status, plan and statistics") {
  Run r = run_plan(family("logistics", "p02-logistics-c2-s2-a1-p1.pddl") + " --search gbfs --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "solved");
  CHECK(j["search"] == "gbfs");
  CHECK(j["heuristic"] == "ff");
  CHECK(j["plan"].size() == j["cost"].get<std::size_t>());
  CHECK(j["statistics"]["expanded"].get<int>() >= 1);
  CHECK(j["optimal"] == false);
}

TEST_CASE("t2r plan reports limits and bad input with the documented exit codes") {
  SECTION("node limit") {
    Run r = run_plan(family("gripper", "gripper-n012.pddl") + " --heuristic blind --node-limit 50");
    CHECK(r.exit_code == 1);
    CHECK(r.err == "t2r plan: no plan found within the node limit of 50 expansions\n");
    CHECK(r.out.find("Expanded 50 state(s).") != std::string::npos);
  }
  SECTION("the time limit holds while grounding too") {
    const auto [domain_text, problem_text] = t2r_test::slow_grounding_pddl();  // grounds for minutes
    const fs::path d = write_temp("slow-d.pddl", domain_text);
    const fs::path p = write_temp("slow-p.pddl", problem_text);
    Run r = run_plan("\"" + d.string() + "\" \"" + p.string() + "\" --time-limit 0.3 --json");
    CHECK(r.exit_code == 1);
    CHECK(r.err ==
          "error[E502]: grounding task 'sp' did not finish within the time limit\n"
          "t2r plan: no plan found within the time limit of 0.3s\n");
    auto j = nlohmann::json::parse(r.out);
    CHECK(j["status"] == "time-limit");
    CHECK(j["message"] == "no plan found within the time limit of 0.3s");
    CHECK(j["total_seconds"].get<double>() < 10);
  }
  SECTION("the time and memory limits hold while the task is read") {
    // 100,000 balls (5.6 MB): reading takes longer than 0.02 s and grows the process by far more than 20 MB.
    std::string objects, init, goal;
    for (int i = 0; i < 100000; ++i) {
      const std::string b = "ball" + std::to_string(i);
      objects += " " + b;
      init += " (at " + b + " rooma)";
      goal += " (at " + b + " roomb)";
    }
    const fs::path p =
        write_temp("big-p.pddl", "(define (problem big) (:domain gripper) (:objects rooma roomb - room" + objects +
                                     " - ball left right - gripper) (:init (at-robby rooma)"
                                     " (free left) (free right)" +
                                     init + ") (:goal (and" + goal + ")))");
    const std::string task = "\"" + (k_pddl / "gripper" / "domain.pddl").string() + "\" \"" + p.string() + "\"";
    Run r = run_plan(task + " --time-limit 0.02 --json");
    CHECK(r.exit_code == 1);
    CHECK(r.err ==
          "error[E504]: reading the task did not finish within the time limit of 0.02s\n"
          "t2r plan: no plan found within the time limit of 0.02s\n");
    auto j = nlohmann::json::parse(r.out);
    CHECK(j["status"] == "time-limit");
    CHECK(j["diagnostics"][0]["code"] == "E504");
    CHECK(j["total_seconds"].get<double>() < 5);
    Run m = run_plan(task + " --memory-limit 20");
    CHECK(m.exit_code == 1);
    CHECK(m.err ==
          "error[E505]: reading the task took more than the memory limit of 20 MB\n"
          "t2r plan: no plan found within the memory limit of 20 MB\n");
    CHECK(m.out.empty());
  }
  SECTION("unknown heuristic") {
    Run r = run_plan(family("gripper", "gripper-n002.pddl") + " --heuristic hadd");
    CHECK(r.exit_code == 2);
    CHECK(r.err == "t2r plan: unknown heuristic 'hadd': expected one of blind, hmax, lmcut, ff, lmcount\n");
    Run near = run_plan(family("gripper", "gripper-n002.pddl") + " --heuristic lmcutt");
    CHECK(near.err ==
          "t2r plan: unknown heuristic 'lmcutt': expected one of blind, hmax, lmcut, ff, lmcount; did you mean 'lmcut' "
          "or 'lmcount'?\n");
  }
  SECTION("unknown search") {
    Run r = run_plan(family("gripper", "gripper-n002.pddl") + " --search astr");
    CHECK(r.exit_code == 2);
    CHECK(r.err ==
          "t2r plan: unknown search 'astr': expected one of astar, gbfs, wastar; did you mean 'astar' or 'wastar'?\n");
  }
  SECTION("a heuristic list is for greedy search only") {
    Run r = run_plan(family("gripper", "gripper-n002.pddl") + " --heuristic ff,lmcount");
    CHECK(r.exit_code == 2);
    CHECK(r.err == "t2r plan: several heuristics ('ff,lmcount') need --search gbfs\n");
    Run bad = run_plan(family("gripper", "gripper-n002.pddl") + " --search gbfs --heuristic ff,");
    CHECK(bad.exit_code == 2);
    CHECK(bad.err == "t2r plan: unknown heuristic '': expected one of blind, hmax, lmcut, ff, lmcount\n");
  }
  SECTION("missing problem") {
    Run r = run_plan("\"" + (k_pddl / "gripper/domain.pddl").string() + "\"");
    CHECK(r.exit_code == 2);
    CHECK(r.err.rfind("t2r plan: expected DOMAIN and PROBLEM\n", 0) == 0);
  }
  SECTION("an existing -o file is kept, and refused before the search") {
    const fs::path kept = write_temp("kept.plan", "(my own notes)\n");
    const fs::path beside = write_temp("kept.plan.tmp", "also mine\n");
    Run r = run_plan(family("gripper", "gripper-n002.pddl") + " -o \"" + kept.string() + "\"");
    CHECK(r.exit_code == 2);
    CHECK(r.err == "t2r plan: '" + kept.string() + "' exists; pass --force to replace it\n");
    CHECK(r.out.empty());  // no search ran
    CHECK(t2r_test::read_file(kept) == "(my own notes)\n");
    Run forced = run_plan(family("gripper", "gripper-n002.pddl") + " -o \"" + kept.string() + "\" --force");
    CHECK(forced.exit_code == 0);
    CHECK(t2r_test::read_file(kept).find("; cost = 5 (unit cost)") != std::string::npos);
    CHECK(t2r_test::read_file(beside) == "also mine\n");
    CHECK(fs::status(kept).permissions() == fs::status(beside).permissions());
    const fs::path nowhere = kept.parent_path() / "no-such-folder" / "x.plan";
    Run missing = run_plan(family("gripper", "gripper-n002.pddl") + " -o \"" + nowhere.string() + "\"");
    CHECK(missing.exit_code == 2);
    CHECK(missing.err ==
          "t2r plan: cannot write '" + nowhere.string() + "': no folder '" + nowhere.parent_path().string() + "'\n");
    CHECK(missing.out.empty());
  }
  SECTION("unreadable file") {
    Run r = run_plan(family("gripper", "no-such-problem.pddl"));
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("error[E001]") != std::string::npos);
  }
}

TEST_CASE("t2r plan re-plans from a state file and after a plan prefix") {
  // Ball 1 and 2 delivered, the robot back in rooma: two balls left, 5 steps.
  fs::path state = write_temp("state.txt",
                              "# after two deliveries\nat-robby(rooma)\nfree(left)\n(free right)\nat(ball1, roomb)\n"
                              "at(ball2, roomb)\nat(ball3, rooma)\nat(ball4, rooma)\n");
  Run r = run_plan(family("gripper", "gripper-n004.pddl") + " --from-state \"" + state.string() + "\"");
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("; cost = 5 (unit cost)") != std::string::npos);

  fs::path prefix = write_temp("prefix.plan", "(pick ball1 rooma left)\n(move rooma roomb)\n");
  Run p = run_plan(family("gripper", "gripper-n004.pddl") + " --prefix \"" + prefix.string() + "\"");
  INFO(p.err);
  CHECK(p.exit_code == 0);
  // Carrying one ball in roomb with three left in rooma: 11 more steps (3 + 3 + 5), as many as from the start.
  CHECK(p.out.find("; cost = 11 (unit cost)") != std::string::npos);

  fs::path bad_state = write_temp("bad_state.txt", "at-robby(rooma)\nat(bal1, roomb)\nfree(left, right)\nat(ball1\n");
  Run b = run_plan(family("gripper", "gripper-n004.pddl") + " --from-state \"" + bad_state.string() + "\"");
  CHECK(b.exit_code == 2);
  CHECK(b.err.find(":2:4: error[E241]: unknown object 'bal1'") != std::string::npos);
  CHECK(b.err.find("did you mean 'ball1'") != std::string::npos);
  CHECK(b.err.find(":3:1: error[E242]: 'free' takes 1 argument(s), 2 given") != std::string::npos);
  CHECK(b.err.find(":4:9: error[E170]: missing ')' after the arguments of 'at'") != std::string::npos);

  fs::path bad_prefix = write_temp("bad_prefix.plan", "(move rooma roomb)\n(pick ball1 rooma left)\n");
  Run bp = run_plan(family("gripper", "gripper-n004.pddl") + " --prefix \"" + bad_prefix.string() + "\"");
  CHECK(bp.exit_code == 2);
  CHECK(bp.err.find("error[E410]: prefix step 2 pick(ball1, rooma, left) is not applicable") != std::string::npos);
  CHECK(bp.err.find("precondition at-robby(rooma) is false") != std::string::npos);
  for (const auto& f : {state, prefix, bad_state, bad_prefix}) fs::remove(f);
}

TEST_CASE("t2r plan solves the large instances greedily") {
  Run r = run_plan(family("gripper", "gripper-n100.pddl") + " --search gbfs --time-limit 60");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("Plan length: ") != std::string::npos);
}

TEST_CASE("t2r plan proves medium gripper optimal through its symmetry, and the plan validates") {
  const fs::path plan = write_temp("gripper20.plan", "");
  fs::remove(plan);
  Run r = run_plan(family("gripper", "gripper-n020.pddl") + " --time-limit 60 -o \"" + plan.string() + "\"");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("Plan length: 59 step(s).") != std::string::npos);  // 3n - 1
  CHECK(r.out.find("Symmetry: 22 interchangeable object(s) in 2 class(es)") != std::string::npos);
  Run v = t2r_test::run_cli("validate " + family("gripper", "gripper-n020.pddl") + " \"" + plan.string() + "\"");
  INFO(v.out << v.err);
  CHECK(v.exit_code == 0);
  CHECK(v.out == "Plan valid: 59 steps, cost 59, the goal holds.\n");
  fs::remove(plan);
}

TEST_CASE("t2r plan solves large logistics greedily, and the plans validate") {
  // h_FF leaves the truck-move plateaus through novelty; ff,lmcount alternates it with the landmark count.
  const std::string task = family("logistics", "p09-logistics-c8-s4-a3-p30.pddl");
  for (const char* heuristic : {"ff", "ff,lmcount"}) {
    INFO(heuristic);
    const fs::path plan = write_temp("logistics-p09.plan", "");
    fs::remove(plan);
    Run r =
        run_plan(task + " --search gbfs --heuristic " + heuristic + " --time-limit 60 -o \"" + plan.string() + "\"");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    Run v = t2r_test::run_cli("validate " + task + " \"" + plan.string() + "\"");
    INFO(v.out << v.err);
    CHECK(v.exit_code == 0);
    fs::remove(plan);
  }
}

TEST_CASE("t2r plan --json: one document on stdout also when it fails, with the same exit code") {
  const fs::path broken =
      write_temp("broken.pddl", "(define (problem p) (:domain gripper)\n  (:objects rooma - room\n");
  const std::string domain = "\"" + (k_pddl / "gripper/domain.pddl").string() + "\" ";
  for (const std::string& args :
       {domain + "\"" + broken.string() + "\"", family("gripper", "gripper-n002.pddl") + " --search astr",
        domain + "/nonexistent/p.pddl"}) {
    INFO(args);
    Run plain = run_plan(args);
    Run json = run_plan(args + " --json");
    CHECK(plain.exit_code == 2);
    CHECK(json.exit_code == plain.exit_code);
    CHECK(json.err == plain.err);
    auto j = nlohmann::json::parse(json.out);
    CHECK(j["status"] == "error");
    CHECK(j["exit_code"] == 2);
    REQUIRE(!j["diagnostics"].empty());
  }
  auto j = nlohmann::json::parse(run_plan(domain + "\"" + broken.string() + "\" --json").out);
  const auto& d = j["diagnostics"][0];
  CHECK(d["code"] == "E151");
  CHECK(d["file"] == broken.string());
  CHECK(d["line"] == 2);
  CHECK(d["column"] == 3);
  CHECK(d["message"] == "'(' is not closed: the file ends before its ')'");
  CHECK(d["notes"][0]["line"] == 1);
  CHECK(d["notes"][0]["column"] == 1);
}

TEST_CASE("t2r plan --json names every heuristic of a list") {
  Run j =
      run_plan(family("logistics", "p04-logistics-c2-s3-a1-p3.pddl") + " --search gbfs --heuristic FF,lmcount --json");
  REQUIRE(j.exit_code == 0);
  CHECK(nlohmann::json::parse(j.out)["heuristic"] == "ff,lmcount");
}

TEST_CASE("t2r plan, validate and domain convert on a task whose costs come from a function") {
  const fs::path d =
      write_temp("roads-d.pddl",
                 "(define (domain roads) (:requirements :typing :action-costs) (:types place)\n"
                 "  (:predicates (at ?p - place) (road ?a ?b - place))\n"
                 "  (:functions (total-cost) - number (len ?a ?b - place) - number)\n"
                 "  (:action drive :parameters (?x ?y - place) :precondition (and (at ?x) (road ?x ?y))\n"
                 "   :effect (and (not (at ?x)) (at ?y) (increase (total-cost) (len ?x ?y)))))\n");
  const fs::path p = write_temp("roads-p.pddl",
                                "(define (problem trip) (:domain roads) (:objects a b c d - place)\n"
                                "  (:init (at a) (road a d) (road a b) (road b c) (road c d)\n"
                                "    (= (len a d) 9) (= (len a b) 2) (= (len b c) 2) (= (len c d) 2))\n"
                                "  (:goal (at d)) (:metric minimize (total-cost)))\n");
  const std::string task = "\"" + d.string() + "\" \"" + p.string() + "\"";
  const fs::path plan = write_temp("roads.plan", "");
  fs::remove(plan);
  Run r = run_plan(task + " -o \"" + plan.string() + "\"");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(t2r_test::read_file(plan) == "(drive a b)\n(drive b c)\n(drive c d)\n; cost = 6 (general cost)\n");
  Run v = t2r_test::run_cli("validate " + task + " \"" + plan.string() + "\"");
  CHECK(v.exit_code == 0);
  CHECK(v.out.find("cost 6") != std::string::npos);
  Run native = t2r_test::run_cli("domain convert \"" + d.string() + "\" --to native");
  CHECK(native.exit_code == 1);
  CHECK(native.err ==
        "t2r domain: the domain cannot be written in the native language: the cost of 'drive' is read from function "
        "'len', and native operations have constant costs only\n");
}
