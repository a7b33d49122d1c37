// End-to-end checks of the Walk-Place task with its scene (tasks/scenes/walkplace.json, found beside the domain's
// folder): the validator's motion verdicts the README shows, and the planner inserting the Open(Door1) that motion
// needs.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "t2r_test/cli.hpp"

namespace {

namespace fs = std::filesystem;
using t2r_test::run_cli;

const std::string k_task = "tasks/domains/walkplace.t2r tasks/realworld/walk_place_door_closed.task ";
const std::string k_shut_plan = "tasks/realworld/walk_place_door_closed.door_shut.motion.plan";
const std::string k_open_plan = "tasks/realworld/walk_place_door_closed.plan";

// The (lower-case PDDL) action lines of a printed plan, in order.
std::vector<std::string> plan_lines(const std::string& out) {
  std::vector<std::string> lines;
  std::size_t pos = 0;
  while (pos < out.size()) {
    std::size_t end = out.find('\n', pos);
    if (end == std::string::npos) end = out.size();
    std::string line = out.substr(pos, end - pos);
    if (!line.empty() && line[0] == '(') lines.push_back(line);
    pos = end + 1;
  }
  return lines;
}

std::ptrdiff_t index_of(const std::vector<std::string>& v, const std::string& s) {
  auto it = std::find(v.begin(), v.end(), s);
  return it == v.end() ? -1 : it - v.begin();
}

fs::path temp_plan(const std::string& text) {
  static int counter = 0;
  fs::path p = fs::temp_directory_path() /
               ("t2r_walkplace_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".plan");
  std::ofstream(p) << text;
  return p;
}

}  // namespace

TEST_CASE("walkplace: validate reports the GoTo through the shut door as motion-infeasible", "[cli][walkplace]") {
  auto r = run_cli("validate " + k_task + k_shut_plan);
  INFO(r.out << r.err);
  CHECK(r.exit_code == 1);
  // Symbolically the step is fine: nothing is unsatisfied and there is nothing to repair.
  CHECK(r.out ==
        "Plan failed to execute: step 3, GoTo(Microwave), cannot be carried out: no collision-free base path from "
        "Kitchen to Hall (Microwave): Door1 is closed.\nMotion checked in tasks/scenes/walkplace.json.\n");
  CHECK_THAT(r.err, Catch::Contains(k_shut_plan + ":4:1: error[E401]: Plan failed to execute: step 3"));
}

TEST_CASE("walkplace: the plan that opens the door first is valid with motion checks", "[cli][walkplace]") {
  auto r = run_cli("validate " + k_task + k_open_plan);
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.out.rfind("Plan valid: 9 steps, cost 9, the goal holds.\n", 0) == 0);
  CHECK_THAT(r.out, Catch::Contains("Motion checked in tasks/scenes/walkplace.json.\n"));
}

TEST_CASE("walkplace: --no-motion validates the shut-door plan symbolically", "[cli][walkplace]") {
  auto r = run_cli("validate --no-motion " + k_task + k_shut_plan);
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.out == "Plan valid: 7 steps, cost 7, the goal holds.\n");
}

TEST_CASE("walkplace: validate --json carries the motion verdict", "[cli][walkplace]") {
  auto r = run_cli("validate --json " + k_task + k_shut_plan);
  REQUIRE(r.exit_code == 1);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["valid"] == false);
  CHECK(j["verdict"] == "step_failed");
  CHECK(j["motion"] == "tasks/scenes/walkplace.json");
  CHECK(j["failure"]["step"] == 3);
  CHECK(j["failure"]["action"] == "GoTo(Microwave)");
  CHECK(j["failure"]["unsatisfied"].empty());
  CHECK(j["failure"]["motion"] == "no collision-free base path from Kitchen to Hall (Microwave): Door1 is closed");
  auto off = run_cli("validate --json --no-motion " + k_task + k_shut_plan);
  REQUIRE(off.exit_code == 0);
  CHECK(nlohmann::json::parse(off.out)["motion"].is_null());
}

TEST_CASE("walkplace: the closed-door proof does not depend on the motion budget", "[cli][walkplace]") {
  // The disconnection proof needs no sampling, so even a 10-microsecond budget proves the door shut; a sampled path
  // that runs out of budget is "undecided", which does not invalidate a plan.
  auto shut = run_cli("validate --motion-budget-ms 0.01 " + k_task + k_shut_plan);
  CHECK(shut.exit_code == 1);
  CHECK_THAT(shut.out, Catch::Contains("cannot be carried out: no collision-free base path from Kitchen to Hall "
                                       "(Microwave): Door1 is closed"));
  auto open = run_cli("validate --motion-budget-ms 0.01 " + k_task + k_open_plan);
  CHECK(open.exit_code == 0);
  CHECK(open.out.rfind("Plan valid: 9 steps", 0) == 0);
  auto bad = run_cli("validate --motion-budget-ms 0 " + k_task + k_open_plan);
  CHECK(bad.exit_code == 2);
}

TEST_CASE("walkplace: t2r plan opens Door1 before walking through it, and the plan validates", "[cli][walkplace]") {
  auto r = run_cli("plan " + k_task);
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  const auto lines = plan_lines(r.out);
  const auto open_door = index_of(lines, "(open door1)");
  const auto to_microwave = index_of(lines, "(goto microwave)");
  REQUIRE(open_door >= 0);
  REQUIRE(to_microwave >= 0);
  CHECK(open_door < to_microwave);
  CHECK(index_of(lines, "(goto door1)") < open_door);
  // Optimal among motion-feasible plans: the 7 symbolic steps plus GoTo(Door1) and Open(Door1).
  CHECK_THAT(r.out, Catch::Contains("; cost = 9 (unit cost)\n"));
  CHECK_THAT(r.out, Catch::Contains("Motion: checked in tasks/scenes/walkplace.json: "));
  CHECK_THAT(r.out, Catch::Matches("[\\s\\S]*Motion: checked in [^:]+: [1-9][0-9]* quer(y|ies), [1-9][0-9]* cache "
                                   "hit\\(s\\); planned [0-9]+ feasible, [1-9][0-9]* infeasible, 0 unknown; "
                                   "[1-9][0-9]* action\\(s\\) refused\\.\n"));

  std::string plan_text;
  for (const auto& l : lines) plan_text += l + "\n";
  fs::path plan = temp_plan(plan_text);
  auto v = run_cli("validate " + k_task + t2r_test::quote(plan));
  fs::remove(plan);
  INFO(v.out << v.err);
  CHECK(v.exit_code == 0);
  CHECK_THAT(v.out, Catch::Contains("Motion checked in tasks/scenes/walkplace.json"));
}

TEST_CASE("walkplace: t2r plan --json says motion was checked and counts the queries", "[cli][walkplace]") {
  auto r = run_cli("plan --json " + k_task);
  REQUIRE(r.exit_code == 0);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "solved");
  CHECK(j["optimal"] == true);
  REQUIRE(j["motion"].is_object());
  CHECK(j["motion"]["checked"] == true);
  CHECK(j["motion"]["scene"] == "tasks/scenes/walkplace.json");
  const auto queries = j["motion"]["queries"].get<std::uint64_t>();
  const auto hits = j["motion"]["cache_hits"].get<std::uint64_t>();
  CHECK(hits >= 1);
  CHECK(hits < queries);
  // Every query is either a cache hit or planned once with one of the three verdicts.
  CHECK(queries == hits + j["motion"]["feasible"].get<std::uint64_t>() +
                       j["motion"]["infeasible"].get<std::uint64_t>() + j["motion"]["unknown"].get<std::uint64_t>());
  CHECK(j["motion"]["refused_actions"] == j["statistics"]["filtered"]);
  CHECK(j["motion"]["refused_actions"].get<int>() >= 1);
  CHECK(std::find(j["plan"].begin(), j["plan"].end(), "(open door1)") != j["plan"].end());
}

TEST_CASE("walkplace: t2r plan --no-motion plans symbolically and walks through the shut door", "[cli][walkplace]") {
  auto r = run_cli("plan --no-motion " + k_task);
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  const auto lines = plan_lines(r.out);
  CHECK(index_of(lines, "(open door1)") == -1);
  CHECK(index_of(lines, "(goto microwave)") >= 0);
  CHECK_THAT(r.out, Catch::Contains("; cost = 7 (unit cost)\n"));
  CHECK_THAT(r.out, !Catch::Contains("Motion: checked"));
  auto j = nlohmann::json::parse(run_cli("plan --json --no-motion " + k_task).out);
  CHECK(j["motion"].is_null());
  CHECK(j["cost"] == 7);
}

TEST_CASE("walkplace: t2r plan --scene names the scene; a prefix step through the shut door is refused",
          "[cli][walkplace]") {
  auto r = run_cli("plan --scene tasks/scenes/walkplace.json " + k_task);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("(open door1)"));
  auto missing = run_cli("plan --scene tasks/scenes/no_such_scene.json " + k_task);
  CHECK(missing.exit_code == 2);
  CHECK_THAT(missing.err, Catch::Contains("error[E001]"));

  fs::path prefix = temp_plan("(goto table)\n(pick bread table)\n(goto microwave)\n");
  auto p = run_cli("plan " + k_task + "--prefix " + t2r_test::quote(prefix));
  CHECK(p.exit_code == 2);
  CHECK_THAT(p.err, Catch::Contains("error[E410]: prefix step 3 GoTo(Microwave) is motion-infeasible"));
  CHECK_THAT(p.err, Catch::Contains("Door1 is closed"));
  auto sym = run_cli("plan --no-motion " + k_task + "--prefix " + t2r_test::quote(prefix));
  fs::remove(prefix);
  CHECK(sym.exit_code == 0);
  CHECK_THAT(sym.out, Catch::Contains("; cost = 4 (unit cost)\n"));
}

namespace {

const std::string k_hall_task = "tasks/domains/walkplace.t2r tasks/realworld/walk_place_hall_door_closed.task ";
const std::string k_hall_plan = "tasks/realworld/walk_place_hall_door_closed.plan";

}  // namespace

TEST_CASE("walkplace: from the hall with the door closed, t2r plan opens Door1 from its hall side",
          "[cli][walkplace][door]") {
  auto r = run_cli("plan " + k_hall_task);
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  const auto lines = plan_lines(r.out);
  REQUIRE(lines.size() == 9);
  CHECK(lines[0] == "(goto door1)");
  CHECK(lines[1] == "(open door1)");
  CHECK(lines[2] == "(goto table)");
  CHECK(index_of(lines, "(pick bread table)") > 2);
  CHECK(index_of(lines, "(toggleon microwave)") == 8);
  CHECK_THAT(r.out, Catch::Contains("; cost = 9 (unit cost)\n"));
  CHECK_THAT(r.out, Catch::Contains("Motion: checked in tasks/scenes/walkplace.json: "));

  std::string plan_text;
  for (const auto& l : lines) plan_text += l + "\n";
  fs::path plan = temp_plan(plan_text);
  auto v = run_cli("validate " + k_hall_task + t2r_test::quote(plan));
  fs::remove(plan);
  INFO(v.out << v.err);
  CHECK(v.exit_code == 0);
  CHECK(v.out.rfind("Plan valid: 9 steps, cost 9, the goal holds.\n", 0) == 0);

  // Symbolically the door is no obstacle: 7 steps.
  auto sym = run_cli("plan --no-motion " + k_hall_task);
  CHECK(sym.exit_code == 0);
  CHECK_THAT(sym.out, Catch::Contains("; cost = 7 (unit cost)\n"));
}

TEST_CASE("walkplace: the shipped hall-side plan validates; walking through the closed door from the hall does not",
          "[cli][walkplace][door]") {
  auto ok = run_cli("validate " + k_hall_task + k_hall_plan);
  INFO(ok.out << ok.err);
  CHECK(ok.exit_code == 0);
  CHECK(ok.out == "Plan valid: 9 steps, cost 9, the goal holds.\nMotion checked in tasks/scenes/walkplace.json.\n");

  fs::path shut = temp_plan("(goto table)\n");
  auto r = run_cli("validate " + k_hall_task + t2r_test::quote(shut));
  fs::remove(shut);
  INFO(r.out << r.err);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.out, Catch::Contains("cannot be carried out: no collision-free base path from Hall to Kitchen "
                                    "(Table): Door1 is closed.\n"));
}
