#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "t2r_test/cli.hpp"

using t2r_test::run_cli;

namespace {
const std::string k_kitchen = "tasks/domains/kitchen.t2r tasks/kitchen/wash_lettuce.task ";
}

TEST_CASE("validate: a valid plan exits 0 and says so") {
  auto r = run_cli("validate " + k_kitchen + "tasks/kitchen/wash_lettuce.plan");
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("Plan valid: ") == 0);
  CHECK(r.out.find("goal reached.") != std::string::npos);
  CHECK(r.err.empty());
}

TEST_CASE("validate: a failing step exits 1 with the step, its location and the unsatisfied literal") {
  auto r = run_cli("validate " + k_kitchen + "tasks/kitchen/wash_lettuce.closed_fridge.bad.plan");
  CHECK(r.exit_code == 1);
  CHECK(r.out.find("Plan failed to execute at step ") == 0);
  CHECK(r.out.find("  at tasks/kitchen/wash_lettuce.closed_fridge.bad.plan:") != std::string::npos);
  CHECK(r.out.find("  unsatisfied precondition: ") != std::string::npos);
  CHECK(r.out.find("  repair: set ") != std::string::npos);
}

TEST_CASE("validate: a plan that misses the goal lists every unmet goal") {
  auto r = run_cli("validate " + k_kitchen + "tasks/kitchen/wash_lettuce.unwashed.bad.plan");
  CHECK(r.exit_code == 1);
  CHECK(r.out.find("Goal not satisfied after ") == 0);
  CHECK(r.out.find("  unmet goal: clean(Lettuce)") != std::string::npos);
}

TEST_CASE("validate: --json gives a stable document") {
  auto r = run_cli("validate --json " + k_kitchen + "tasks/kitchen/wash_lettuce.closed_fridge.bad.plan");
  CHECK(r.exit_code == 1);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["valid"] == false);
  CHECK(j["verdict"] == "step_failed");
  CHECK(j["failure"]["step"].get<int>() >= 1);
  CHECK(j["failure"]["unsatisfied"].size() >= 1);
  CHECK(j["failure"]["repair"][0].contains("set_to"));
  auto ok = run_cli("validate --json --verbose " + k_kitchen + "tasks/kitchen/wash_lettuce.plan");
  CHECK(ok.exit_code == 0);
  auto k = nlohmann::json::parse(ok.out);
  CHECK(k["verdict"] == "valid");
  CHECK(k["trace"].size() == k["steps"].get<std::size_t>());
}

TEST_CASE("validate: --verbose prints the state change of every step") {
  auto r = run_cli("validate -v " + k_kitchen + "tasks/kitchen/wash_lettuce.plan");
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("step 1: GoTo(") == 0);
  CHECK(r.out.find("  + near(") != std::string::npos);
}

TEST_CASE("validate: an unknown object in the plan is a parse error with position and suggestion") {
  auto r = run_cli("validate " + k_kitchen + "tests/fixtures/validate/unknown_object.plan");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("tests/fixtures/validate/unknown_object.plan:3:7: error[") != std::string::npos);
  CHECK(r.err.find("lettuse") != std::string::npos);
  CHECK(r.err.find("did you mean 'Lettuce'") != std::string::npos);
}

TEST_CASE("validate: bad usage and unreadable files exit 2") {
  CHECK(run_cli("validate").exit_code == 2);
  CHECK(run_cli("validate --bogus " + k_kitchen + "tasks/kitchen/wash_lettuce.plan").exit_code == 2);
  CHECK(run_cli("validate --format yaml " + k_kitchen + "tasks/kitchen/wash_lettuce.plan").exit_code == 2);
  auto missing =
      run_cli("validate tasks/domains/nope.t2r tasks/kitchen/wash_lettuce.task tasks/kitchen/wash_lettuce.plan");
  CHECK(missing.exit_code == 2);
  CHECK(missing.err.find("error[E001]: cannot read 'tasks/domains/nope.t2r': No such file or directory\n") !=
        std::string::npos);
  auto empty = run_cli("validate " + k_kitchen + "tests/fixtures/validate/empty.plan");
  CHECK(empty.exit_code == 2);
  CHECK(run_cli("validate --help").exit_code == 0);
}

TEST_CASE("t2r without a command prints help and exits 2; an unknown command exits 2") {
  auto r = run_cli("");
  CHECK(r.exit_code == 2);
  CHECK(r.out.find("usage: t2r <command>") == 0);
  CHECK(run_cli("frobnicate").exit_code == 2);
  CHECK(run_cli("help").exit_code == 0);
}
