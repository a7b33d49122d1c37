// `t2r scene check|render` end to end: exit codes, messages, the SVG file and refusing to overwrite it.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "t2r_test/cli.hpp"
#include "t2r_test/temp_dir.hpp"

namespace {

struct Run {
  int code = -1;
  std::string out;  // stdout, then stderr
};

Run run(const std::string& args) {
  t2r_test::CliRun r = t2r_test::run_cli(args);
  return {r.exit_code, r.out + r.err};
}

std::string temp_path(const std::string& name) {
  static const t2r_test::TempDir dir("scene_cli");
  return (dir / name).string();
}

}  // namespace

TEST_CASE("scene check prints the motion verdicts of the initial state", "[cli][scene]") {
  auto r = run("scene check tasks/scenes/walkplace.json --task tasks/realworld/walk_place_door_closed.task");
  INFO(r.out);
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("scene 'walkplace': 2 room(s), 3 obstacle(s), 1 door(s), 4 object(s), mobile "
                                    "robot with a 2-link arm"));
  CHECK_THAT(r.out, Catch::Contains("GoTo(Microwave)") &&
                        Catch::Contains("infeasible no collision-free base path from Kitchen to Hall (Microwave): "
                                        "Door1 is closed"));
}

TEST_CASE("a malformed scene exits 2 naming the element", "[cli][scene]") {
  std::string bad = temp_path("bad.json");
  std::ofstream(bad) << R"({"rooms": [{"name": "A", "polygon": [[0, 0], [1, 1], [1, 0], [0, 1]]}],
 "robot": {"footprint": {"circle": 0.1}, "start": [0.5, 0.2, 0]}})";
  auto r = run("scene check '" + bad + "'");
  INFO(r.out);
  CHECK(r.code == 2);
  CHECK_THAT(r.out, Catch::Contains("bad.json:1:37: error[E602]: /rooms/0/polygon: the polygon of room 'A' intersects "
                                    "itself"));
  auto missing = run("scene check tasks/scenes/nonexistent.json");
  CHECK(missing.code == 2);
}

TEST_CASE("scene render writes an SVG with the plan's paths and refuses to overwrite it", "[cli][scene][svg]") {
  std::string out = temp_path("walk.svg");
  std::filesystem::remove(out);
  std::string args =
      "scene render tasks/scenes/walkplace.json --task tasks/realworld/walk_place_door_closed.task "
      "--plan tasks/realworld/walk_place_door_closed.plan -o '" +
      out + "'";
  auto r = run(args);
  INFO(r.out);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("step 5: GoTo(Microwave) feasible: base path from Kitchen to Hall (Microwave)"));
  std::ifstream in(out);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string svg = ss.str();
  CHECK(svg.rfind("<?xml", 0) == 0);
  CHECK_THAT(svg, Catch::Contains("class=\"door closed\"") && Catch::Contains("class=\"base-path\"") &&
                      Catch::Contains("class=\"arm-pose\"") && Catch::Contains("data-step=\"9\""));
  auto again = run(args);
  CHECK(again.code == 2);
  CHECK(run(args + " --force").code == 0);

  auto shut =
      run("scene render tasks/scenes/walkplace.json --task tasks/realworld/walk_place_door_closed.task "
          "--plan tasks/realworld/walk_place_door_closed.door_shut.motion.plan --force -o '" +
          out + "'");
  INFO(shut.out);
  CHECK(shut.code == 1);
  CHECK_THAT(shut.out, Catch::Contains("step 3: GoTo(Microwave) infeasible: no collision-free base path from Kitchen "
                                       "to Hall (Microwave): Door1 is closed"));
  // The picture is written all the same: the step is a dashed red line with its number and reason.
  std::ifstream again_in(out);
  std::stringstream shut_svg;
  shut_svg << again_in.rdbuf();
  CHECK_THAT(shut_svg.str(), Catch::Contains("<line class=\"tried\"") && Catch::Contains("stroke=\"#d62728\"") &&
                                 Catch::Contains(">step 3 infeasible: Door1 is closed</text>") &&
                                 Catch::Contains("class=\"placed step-marker\" data-step=\"3\""));
}

TEST_CASE("scene render --help documents the exit codes, 1 for an infeasible step", "[cli][scene]") {
  auto r = run("scene --help");
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("Exit codes: 0 ok (render: every step of the plan is motion-feasible or needs no "
                                    "motion), 1 render: a step\nis motion-infeasible, or not applicable in the "
                                    "symbolic state"));
}

TEST_CASE("scene render draws the tabletop large enough to read, titled with scene, task and plan",
          "[cli][scene][svg]") {
  std::string plan = temp_path("place3.plan");
  std::ofstream(plan) << "(pick lemon table)\n(put lemon pinkbasket)\n(pick apple table)\n(put apple redbasket)\n"
                         "(pick banana table)\n(put banana bluebasket)\n";
  std::string out = temp_path("tabletop.svg");
  auto r = run("scene render tasks/scenes/tabletop.json --task tasks/realworld/place3.task --plan '" + plan +
               "' --force -o '" + out + "'");
  INFO(r.out);
  REQUIRE(r.code == 0);
  std::ifstream in(out);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string svg = ss.str();
  CHECK_THAT(svg, Catch::Contains(">Scene tabletop \u00b7 task place3 \u00b7 plan place3.plan</text>") &&
                      Catch::Contains(">6 steps: 6 feasible</text>") && Catch::Contains("<g id=\"legend\"") &&
                      Catch::Contains("<g id=\"scale-bar\"") &&
                      Catch::Contains("class=\"placed step-marker\" data-step=\"6\""));
  std::smatch m;
  REQUIRE(std::regex_search(svg, m, std::regex("<svg [^>]*width=\"([0-9]+)\"")));
  CHECK(std::stoi(m[1]) >= 800);
}

TEST_CASE("scene check and render from the hall side of the closed door", "[cli][scene][door]") {
  auto r = run("scene check tasks/scenes/walkplace.json --task tasks/realworld/walk_place_hall_door_closed.task");
  INFO(r.out);
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("GoTo(Door1)                  feasible   base path from Hall to Hall (Door1)"));
  CHECK_THAT(r.out, Catch::Contains("GoTo(Table)                  infeasible no collision-free base path from Hall to "
                                    "Kitchen (Table): Door1 is closed"));

  std::string out = temp_path("hall.svg");
  std::filesystem::remove(out);
  auto drawn =
      run("scene render tasks/scenes/walkplace.json --task tasks/realworld/walk_place_hall_door_closed.task "
          "--plan tasks/realworld/walk_place_hall_door_closed.plan -o '" +
          out + "'");
  INFO(drawn.out);
  REQUIRE(drawn.code == 0);
  // The picture follows the robot: it opens the door from the hall-side pose it walked to, and leaves from there.
  CHECK_THAT(drawn.out, Catch::Contains("step 1: GoTo(Door1) feasible: base path from Hall to Hall (Door1)"));
  CHECK_THAT(drawn.out, Catch::Contains("step 2: Open(Door1) feasible: arm path to Door1 at (5.25, 2.50)") &&
                            Catch::Contains("feasible from each of Door1's 2 interaction poses"));
  CHECK_THAT(drawn.out, Catch::Contains("step 3: GoTo(Table) feasible: base path from Hall to Kitchen (Table)"));
  std::ifstream in(out);
  std::stringstream ss;
  ss << in.rdbuf();
  CHECK_THAT(ss.str(), Catch::Contains("class=\"reach\" data-name=\"Door1\"") && Catch::Contains("data-step=\"9\""));
}

namespace {

// The shipped Walk-Place scene with the kitchen stretched to +-e metres.
std::string stretched_walkplace(const std::string& e) {
  std::string text = t2r_test::slurp(t2r_test::source_dir() / "tasks/scenes/walkplace.json");
  const std::string kitchen = "[[0, 0], [5, 0], [5, 5], [0, 5]]";
  REQUIRE(text.find(kitchen) != std::string::npos);
  text.replace(text.find(kitchen), kitchen.size(),
               "[[-" + e + ", -" + e + "], [5, -" + e + "], [5, " + e + "], [-" + e + ", " + e + "]]");
  return text;
}

}  // namespace

// Issue 20's reproductions. Each goes through the three commands that read a scene; none may exit 4 (an internal
// error), die of a signal (exit 128 + n) or hang (killed at the limit: 124). Every run must also end well inside the
// limit, which leaves room for a loaded machine and a sanitized build (about 3x slower).
TEST_CASE("no bad scene crashes, hangs or exits 4 in scene check, scene render or validate --scene",
          "[cli][scene][limits]") {
  struct Bad {
    const char* name;
    std::string text;
    const char* code;  // in the messages; the commands exit 2
  };
  const std::vector<Bad> bad = {
      {"deep", std::string(1'000'000, '[') + std::string(1'000'000, ']'), "error[E550]"},
      {"coordinate", R"({"scene":"s","rooms":[{"name":"A","polygon":[[0,0],[1,0],[1,5e40],[0,1]]}]})", "error[E511]"},
      {"tiny_huge", R"({"scene":"s","rooms":[{"name":"A","polygon":[[0,0],[1,0],[1,1e300],[0,1]]}]})", "error[E511]"},
      {"e8", stretched_walkplace("1e8"), "error[E511]"},
      {"e12", stretched_walkplace("1e12"), "error[E511]"},
      {"e15", stretched_walkplace("1e15"), "error[E511]"},
      {"duplicate", R"({"scene": "s", "scene": "t"})", "error[E611]"},
  };
  const std::string task = " --task tasks/realworld/walk_place_door_closed.task";
  const std::string plan = " --plan tasks/realworld/walk_place_door_closed.plan";
  const std::string validate =
      "validate tasks/domains/walkplace.t2r tasks/realworld/walk_place_door_closed.task "
      "tasks/realworld/walk_place_door_closed.plan --scene ";
  for (const auto& b : bad) {
    const std::string file = "'" + temp_path(std::string(b.name) + ".json") + "'";
    std::ofstream(temp_path(std::string(b.name) + ".json")) << b.text;
    const std::string svg = " -o '" + temp_path(std::string(b.name) + ".svg") + "' --force";
    for (const std::string& args : {"scene check " + file, "scene check " + file + task,
                                    "scene render " + file + task + plan + svg, validate + file}) {
      INFO(args);
      const auto began = std::chrono::steady_clock::now();
      auto r = t2r_test::run_cli(args, t2r_test::source_dir(), 60);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
      INFO(r.err.substr(0, 2000));
      CHECK(r.exit_code == 2);
      CHECK_THAT(r.err, Catch::Contains(b.code));
      CHECK(seconds < 20);
    }
  }
}

TEST_CASE("the largest scene the reader allows is checked, drawn and validated in seconds", "[cli][scene][limits]") {
  // Every motion of a room of +-1e6 m is a million checks long: the 50 ms budget must hold inside one motion.
  const std::string file = temp_path("e6.json");
  std::ofstream(file) << stretched_walkplace("1e6");
  for (const std::string& args :
       {"scene check '" + file + "' --task tasks/realworld/walk_place.task",
        "scene render '" + file +
            "' --task tasks/realworld/walk_place_door_closed.task --plan tasks/realworld/walk_place_door_closed.plan "
            "-o '" +
            temp_path("e6.svg") + "' --force",
        "validate tasks/domains/walkplace.t2r tasks/realworld/walk_place_door_closed.task "
        "tasks/realworld/walk_place_door_closed.plan --scene '" +
            file + "'"}) {
    INFO(args);
    const auto began = std::chrono::steady_clock::now();
    auto r = t2r_test::run_cli(args, t2r_test::source_dir(), 60);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    INFO(r.out + r.err);
    CHECK((r.exit_code == 0 || r.exit_code == 1));  // 1: a step whose motion is unknown is not proven
    CHECK(seconds < 20);
  }
  auto r = t2r_test::run_cli("scene check '" + file + "' --task tasks/realworld/walk_place.task");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("GoTo(Table)                  unknown    no base path from Kitchen to Kitchen "
                                    "(Table) found within the budget (50 ms, "));
}
