// The bad inputs that once crashed, hung or ended in "internal error" (exit 4), through the commands a user runs.
// Every one must end within its time limit with exit 1 or 2 and a coded message. The CI runs this file under
// AddressSanitizer and UBSan as well, which is where a crash that happens to give the right exit code shows up.
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "t2r_test/cli.hpp"
#include "t2r_test/temp_dir.hpp"

using Catch::Matchers::Contains;
using t2r_test::quote;
using t2r_test::run_cli;

namespace {

const t2r_test::TempDir g_dir("bad_input_sweep");

// The shipped walkplace scene with its first room replaced by a square of half-width m.
std::string room_of(double m) {
  auto scene = nlohmann::json::parse(t2r_test::slurp(t2r_test::source_dir() / "tasks/scenes/walkplace.json"));
  scene["rooms"][0]["polygon"] = {{-m, -m}, {m, -m}, {m, m}, {-m, m}};
  return g_dir.write("room_" + std::to_string(m) + ".json", scene.dump());
}

void refused(const std::string& args, int code, const std::string& message, int limit_s = 60) {
  INFO("t2r " << args);
  auto r = run_cli(args, t2r_test::source_dir(), limit_s);
  INFO(r.err.substr(0, 2000));
  CHECK(r.exit_code == code);
  CHECK_THAT(r.err, Contains(message));
  CHECK_THAT(r.err, !Contains("internal error"));
}

}  // namespace

TEST_CASE("sweep: a scene nested a million levels deep is refused (E550), by every command that reads scenes",
          "[cli][sweep]") {
  const std::string deep = g_dir.write("deep.json", std::string(1000000, '[') + std::string(1000000, ']'));
  refused("scene check " + quote(deep), 2, "error[E550]");
  refused("scene render " + quote(deep) + " --task tasks/realworld/walk_place.task -o " + quote(g_dir / "x.svg"), 2,
          "error[E550]");
  refused("validate tasks/domains/walkplace.t2r tasks/realworld/walk_place_door_closed.task "
          "tasks/realworld/walk_place_door_closed.plan --scene " +
              quote(deep),
          2, "error[E550]");
}

TEST_CASE("sweep: coordinates out of range are refused (E511), never an overflow or a hang", "[cli][sweep]") {
  for (const char* v : {"5e40", "1e300"}) {
    const std::string s = g_dir.write(std::string("huge_") + v + ".json",
                                      std::string(R"({"scene":"s","rooms":[{"name":"A","polygon":[[0,0],[1,0],[1,)") +
                                          v + R"(],[0,1]]}]})");
    refused("scene check " + quote(s), 2, "error[E511]");
  }
  for (double m : {1e8, 1e12, 1e15}) refused("scene check " + quote(room_of(m)) +
                                             " --task tasks/realworld/walk_place.task", 2, "error[E511]");
}

TEST_CASE("sweep: a room at the edge of the range answers within the motion budget", "[cli][sweep]") {
  auto r = run_cli("scene check " + quote(room_of(1e6)) + " --task tasks/realworld/walk_place.task",
                   t2r_test::source_dir(), 60);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("within the budget"));
}

TEST_CASE("sweep: an output directory that cannot be made is a usage error", "[cli][sweep]") {
  const std::string file = g_dir.write("a_file", "x");
  for (const std::string& out : {std::string("/proc/nope/x"), file})
    refused("bench --suite realworld --methods strips --quiet --out " + quote(out), 2, "error[E271]");
}

TEST_CASE("sweep: thousands of findings on one long line are few lines of output", "[cli][sweep]") {
  std::string preds;
  for (int i = 0; i < 8000; ++i) preds += " (p" + std::to_string(i) + ")";
  const std::string domain =
      g_dir.write("many.pddl", "(define (domain many) (:predicates" + preds +
                                   ") (:action a :parameters () :precondition (and) :effect (and)))");
  auto r = run_cli("domain check " + quote(domain), t2r_test::source_dir(), 60);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.err, Contains("warning[W234]"));
  CHECK_THAT(r.err, Contains("more"));
  std::size_t lines = 0;
  for (char c : r.err) lines += c == '\n';
  CHECK(lines < 400);
}

TEST_CASE("sweep: a goal of many literals gives a verdict of one short line", "[cli][sweep]") {
  std::string objects, init, goal;
  for (int i = 0; i < 5000; ++i) {
    objects += " ball" + std::to_string(i);
    init += " (at ball" + std::to_string(i) + " rooma)";
    goal += " (at ball" + std::to_string(i) + " roomb)";
  }
  const std::string problem = g_dir.write(
      "balls.pddl", "(define (problem balls) (:domain gripper) (:objects rooma roomb - room left right - gripper" +
                        objects + " - ball) (:init (at-robby rooma) (free left) (free right)" + init +
                        ") (:goal (and" + goal + ")))");
  const std::string plan = g_dir.write("move.plan", "(move rooma roomb)\n");
  auto r = run_cli("validate tasks/pddl/gripper/domain.pddl " + quote(problem) + " " + quote(plan),
                   t2r_test::source_dir(), 60);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.out, Contains("at(ball9, roomb) and 4990 more do not hold"));
  CHECK(r.out.size() < 1000);
  auto j = run_cli("validate --json tasks/pddl/gripper/domain.pddl " + quote(problem) + " " + quote(plan),
                   t2r_test::source_dir(), 60);
  CHECK(nlohmann::json::parse(j.out).at("unmet_goals").size() == 5000);  // the document lists every one
}
