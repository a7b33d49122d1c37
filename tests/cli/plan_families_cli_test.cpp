// End-to-end checks over the shipped PDDL families (tasks/pddl/<family>): every plan `t2r plan` prints validates with
// `t2r validate`, the admissible heuristics agree on the optimal cost, unsolvable tasks say so, and the kitchen family
// is exactly what its generator makes with `t2r domain convert`.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "t2r_test/cli.hpp"

namespace {

namespace fs = std::filesystem;
using t2r_test::quote;
using t2r_test::run_cli;

const fs::path k_pddl = t2r_test::source_dir() / "tasks/pddl";

struct Instance {
  std::string family, problem;
  int cost = -1;  // the optimum where it is known by hand, else -1
};

// Small instances of every family (each solved by every configuration in well under a second; each run of t2r costs
// tens of milliseconds of process start, so the list is short).
const std::vector<Instance>& small_instances() {
  static const std::vector<Instance> v = {
      {"gripper", "gripper-n001.pddl", 3},
      {"gripper", "gripper-n002.pddl", 5},
      {"gripper", "gripper-n004.pddl", 11},
      {"blocksworld", "sussman.pddl", 6},
      {"blocksworld", "reverse-3.pddl", 6},
      {"blocksworld", "random-n004.pddl", -1},
      {"logistics", "p01-logistics-c1-s2-a0-p1.pddl", -1},
      {"logistics", "p02-logistics-c2-s2-a1-p1.pddl", -1},
      {"kitchen", "chill-n002.pddl", 10},
      {"kitchen", "cool_potato.pddl", -1},
      {"kitchen", "heat_apple_slice.pddl", -1},
  };
  return v;
}

std::string files(const Instance& i) {
  return quote(k_pddl / i.family / "domain.pddl") + " " + quote(k_pddl / i.family / i.problem);
}

// The plan lines (everything before the "; cost" line) of `t2r plan` output, and the cost it states.
std::string printed_plan(const std::string& out) { return out.substr(0, out.find("; cost = ")); }

int printed_cost(const std::string& out) {
  const auto at = out.find("; cost = ");
  return at == std::string::npos ? -1 : std::stoi(out.substr(at + 9));
}

fs::path temp_path(const std::string& name) {
  static int counter = 0;
  return fs::temp_directory_path() /
         ("t2r_plan_families_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + "_" + name);
}

}  // namespace

TEST_CASE("every plan t2r plan prints validates, and A* agrees on the optimal cost with every admissible heuristic",
          "[cli][plan]") {
  const std::vector<std::string> configs = {"--search astar --heuristic blind",
                                            "--search astar --heuristic hmax",
                                            "--search astar --heuristic lmcut",
                                            "--search astar --heuristic blind --no-symmetry",
                                            "--search astar --heuristic lmcut --no-symmetry",
                                            "--search gbfs --heuristic ff",
                                            "--search gbfs --heuristic lmcut",
                                            "--search wastar --heuristic ff",
                                            "--search wastar --heuristic hmax --weight 3"};
  for (const Instance& inst : small_instances()) {
    std::map<std::string, int> optimal;
    std::set<std::string> validated;  // plan texts already validated for this instance
    for (const std::string& config : configs) {
      auto r = run_cli("plan " + files(inst) + " " + config + " --time-limit 20");
      INFO(inst.family << "/" << inst.problem << " " << config << "\n" << r.err);
      REQUIRE(r.exit_code == 0);
      const int cost = printed_cost(r.out);
      REQUIRE(cost >= 0);
      const std::string text = printed_plan(r.out);
      if (validated.insert(text).second) {
        fs::path plan = temp_path("plan.txt");
        std::ofstream(plan) << text;
        auto v = run_cli("validate " + files(inst) + " " + quote(plan));
        fs::remove(plan);
        INFO(v.out << v.err);
        CHECK(v.exit_code == 0);
        CHECK(v.out.rfind("Plan valid: ", 0) == 0);
        CHECK_THAT(v.out, Catch::Contains(" steps, cost " + std::to_string(cost) + ", the goal holds.\n"));
      }
      if (config.rfind("--search astar", 0) == 0) {
        optimal[config] = cost;
        if (inst.cost >= 0) CHECK(cost == inst.cost);
      } else if (!optimal.empty()) {
        CHECK(cost >= optimal.begin()->second);  // a satisficing plan is never cheaper than the optimum
      }
    }
    std::set<int> costs;
    for (const auto& [config, cost] : optimal) costs.insert(cost);
    INFO(inst.family << "/" << inst.problem);
    CHECK(costs.size() == 1);
  }
}

TEST_CASE("unsolvable tasks are reported as unsolvable with exit 1 by every search", "[cli][plan]") {
  // No gripper at all: no ball can ever be picked, so the goal is unreachable even ignoring deletes.
  fs::path relaxed = temp_path("no-gripper.pddl");
  std::ofstream(relaxed) << "(define (problem no-gripper) (:domain gripper)\n"
                            "  (:objects rooma roomb - room ball1 - ball)\n"
                            "  (:init (at-robby rooma) (at ball1 rooma))\n"
                            "  (:goal (at ball1 roomb)))\n";
  // Holding a ball and having it lie in a room at once: reachable in the relaxation, never in fact.
  fs::path exhausted = temp_path("carry-and-drop.pddl");
  std::ofstream(exhausted) << "(define (problem carry-and-drop) (:domain gripper)\n"
                              "  (:objects rooma roomb - room ball1 ball2 - ball left - gripper)\n"
                              "  (:init (at-robby rooma) (at ball1 rooma) (at ball2 rooma) (free left))\n"
                              "  (:goal (and (carry ball1 left) (at ball1 roomb))))\n";
  const std::string domain = quote(k_pddl / "gripper/domain.pddl");
  for (const std::string config :
       {"--heuristic blind", "--heuristic hmax", "--heuristic lmcut", "--search gbfs", "--search wastar"}) {
    INFO(config);
    auto r = run_cli("plan " + domain + " " + quote(relaxed) + " " + config);
    CHECK(r.exit_code == 1);
    CHECK(r.err == "t2r plan: task is unsolvable (proved: goal relaxed-unreachable)\n");
    CHECK_THAT(r.out, !Catch::Contains("; cost ="));
    auto e = run_cli("plan " + domain + " " + quote(exhausted) + " " + config);
    CHECK(e.exit_code == 1);
    CHECK(e.err == "t2r plan: task is unsolvable (proved: search space exhausted)\n");
    auto j = run_cli("plan --json " + domain + " " + quote(exhausted) + " " + config);
    CHECK(j.exit_code == 1);
    CHECK_THAT(j.out, Catch::Contains("\"status\": \"unsolvable\"") &&
                          Catch::Contains("\"reason\": \"search space exhausted\""));
  }
  fs::remove(relaxed);
  fs::remove(exhausted);
}

TEST_CASE("the kitchen PDDL family is what its generator makes with t2r domain convert", "[cli][plan]") {
  const fs::path dir = temp_path("kitchen");
  const std::string cmd =
      "python3 " + quote(k_pddl / "kitchen/generate.py") + " --t2r " + quote(T2R_BINARY) + " " + quote(dir) + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  std::string output;
  char buf[512];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) output.append(buf, n);
  const int status = ::pclose(p);
  INFO(output);
  REQUIRE(status == 0);
  std::set<std::string> generated, shipped;
  for (const auto& e : fs::directory_iterator(dir)) generated.insert(e.path().filename().string());
  for (const auto& e : fs::directory_iterator(k_pddl / "kitchen"))
    if (e.path().extension() == ".pddl") shipped.insert(e.path().filename().string());
  CHECK(generated == shipped);
  CHECK(generated.count("domain.pddl") == 1);
  CHECK(generated.count("chill-n100.pddl") == 1);
  for (const std::string& name : generated) {
    INFO(name);
    CHECK(t2r_test::slurp(dir / name) == t2r_test::slurp(k_pddl / "kitchen" / name));
  }
  // The family's domain and the shipped ALFRED-style tasks are the same renderings tasks/ ships beside the natives.
  CHECK(t2r_test::slurp(dir / "domain.pddl") == t2r_test::slurp(t2r_test::source_dir() / "tasks/domains/kitchen.pddl"));
  CHECK(t2r_test::slurp(dir / "wash_lettuce.pddl") ==
        t2r_test::slurp(t2r_test::source_dir() / "tasks/kitchen/wash_lettuce.pddl"));
  fs::remove_all(dir);
}

TEST_CASE("the chill instances of the kitchen family have the hand-checked optimum 4n + 2", "[cli][plan]") {
  for (int n : {4, 5}) {
    const std::string problem = "chill-n00" + std::to_string(n) + ".pddl";
    auto r = run_cli("plan " + files({"kitchen", problem}) + " --heuristic lmcut --time-limit 20");
    INFO(problem << "\n" << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(printed_cost(r.out) == 4 * n + 2);
    CHECK_THAT(r.out, Catch::Contains("(close fridge)"));
  }
  // Medium: the foods are interchangeable, so A* (symmetry is on by default) stores one state per orbit and proves 66
  // optimal.
  auto sym = run_cli("plan " + files({"kitchen", "chill-n016.pddl"}) + " --time-limit 60");
  INFO(sym.err);
  REQUIRE(sym.exit_code == 0);
  CHECK(printed_cost(sym.out) == 66);
  CHECK_THAT(sym.out, Catch::Contains("Symmetry: 16 interchangeable object(s) in 1 class(es)"));
  // Large: greedy search finds the optimal 402 steps for 100 foods.
  auto big = run_cli("plan " + files({"kitchen", "chill-n100.pddl"}) + " --search gbfs --time-limit 60");
  INFO(big.err);
  REQUIRE(big.exit_code == 0);
  CHECK(printed_cost(big.out) == 402);
}
