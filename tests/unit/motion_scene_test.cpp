// Scene files: the reader's diagnostics (codes, positions, messages), checks against a task, and the SVG renderer.
#include <catch2/catch.hpp>

#include <regex>
#include <string>
#include <vector>

#include "t2r/translators/load.hpp"
#include "t2r/translators/scene_json.hpp"
#include "t2r/translators/scene_svg.hpp"

namespace {

using namespace t2r;

std::string path(const std::string& rel) { return std::string(T2R_SOURCE_DIR) + "/" + rel; }

// A small scene in which each test breaks one thing.
std::string scene_text(const std::string& rooms_extra = "", const std::string& door = "\"open_when\": \"open(Door1)\"",
                       const std::string& start = "[1, 1, 0]", const std::string& object_pos = "[2, 2]") {
  return R"({
  "scene": "mini",
  "rooms": [
    {"name": "A", "polygon": [[0, 0], [4, 0], [4, 4], [0, 4]]},
    {"name": "B", "polygon": [[4.2, 0], [8, 0], [8, 4], [4.2, 4]]})" +
         rooms_extra + R"(
  ],
  "obstacles": [{"name": "Crate", "polygon": [[2.5, 2.5], [3, 2.5], [3, 3], [2.5, 3]]}],
  "doors": [{"name": "Door1", "polygon": [[4, 1.5], [4.2, 1.5], [4.2, 2.5], [4, 2.5]], )" +
         door + R"(}],
  "objects": [{"name": "Box", "position": )" +
         object_pos + R"(, "interaction": [2, 1.5, 0]}],
  "robot": {"kind": "mobile", "footprint": {"circle": 0.3}, "start": )" +
         start + R"(},
  "bindings": {"robot_at": "near", "navigation": [{"operation": "GoTo", "argument": 0}]}
}
)";
}

domain::Expected<domain::Scene> read(const std::string& text) {
  return translators::read_scene(domain::make_source("mini.json", text));
}

const domain::Diagnostic& only_error(const domain::Expected<domain::Scene>& s) {
  REQUIRE_FALSE(s.ok());
  std::vector<const domain::Diagnostic*> errors;
  for (const auto& d : s.diagnostics())
    if (d.severity == domain::Severity::Error) errors.push_back(&d);
  INFO(domain::render(s.diagnostics()));
  REQUIRE(errors.size() == 1);
  return *errors.front();
}

}  // namespace

TEST_CASE("the shipped scenes read without diagnostics", "[scene]") {
  for (const char* f : {"tasks/scenes/walkplace.json", "tasks/scenes/tabletop.json"}) {
    auto src = translators::read_source(path(f));
    REQUIRE(src.ok());
    auto s = translators::read_scene(src.value());
    INFO(domain::render(s.diagnostics()));
    REQUIRE(s.ok());
    CHECK(s.diagnostics().empty());
  }
  auto src = translators::read_source(path("tasks/scenes/walkplace.json"));
  auto s = translators::read_scene(src.value());
  CHECK(s->name == "walkplace");
  CHECK(s->rooms.size() == 2);
  REQUIRE(s->doors.size() == 1);
  CHECK(s->doors[0].open_predicate == "closed");
  CHECK(s->doors[0].open_negated);
  CHECK(s->doors[0].open_args == std::vector<std::string>{"Door1"});
  CHECK(s->robot.has_arm);
  CHECK(s->robot.arm.links == std::vector<double>{0.5, 0.4});
}

TEST_CASE("a JSON syntax error is E160 at its line and column", "[scene]") {
  auto s = read("{\n  \"scene\": \"x\",\n  \"rooms\": [}\n");
  const auto& e = only_error(s);
  CHECK(e.code == "E160");
  CHECK(domain::location_string(e.range) == "mini.json:3:13");
  CHECK_THAT(e.message, Catch::StartsWith("scene is not valid JSON: syntax error while parsing value"));
}

TEST_CASE("a self-intersecting polygon is E602 pointing at it", "[scene]") {
  std::string bad = R"(,
    {"name": "Bow", "polygon": [[0, 5], [2, 7], [2, 5], [0, 7]]})";
  auto s = read(scene_text(bad));
  const auto& e = only_error(s);
  CHECK(e.code == "E602");
  CHECK(e.message == "/rooms/2/polygon: the polygon of room 'Bow' intersects itself");
  CHECK(domain::location_string(e.range) == "mini.json:6:32");
}

TEST_CASE("an object outside every room is E603 naming it", "[scene]") {
  auto s = read(scene_text("", "\"open_when\": \"open(Door1)\"", "[1, 1, 0]", "[9, 9]"));
  const auto& e = only_error(s);
  CHECK(e.code == "E603");
  CHECK(e.message == "/objects/0/position: object 'Box' at (9, 9) is outside every room (A, B)");
  CHECK(domain::location_string(e.range) == "mini.json:9:43");
}

TEST_CASE("a door not tied to a predicate is E605", "[scene]") {
  auto s = read(scene_text("", "\"note\": 1"));
  const auto& e = only_error(s);
  CHECK(e.code == "E605");
  CHECK(e.message ==
        "/doors/0: door 'Door1' is not tied to a predicate: add \"open_when\": \"open(Door1)\" (or \"not "
        "closed(Door1)\")");
  // The unknown key is a warning with a suggestion.
  bool warned = false;
  for (const auto& d : s.diagnostics())
    warned = warned || (d.code == "W601" && d.message == "/doors/0/note: unknown key \"note\" is ignored");
  CHECK(warned);
  auto malformed = read(scene_text("", "\"open_when\": \"open(Door1\""));
  CHECK(only_error(malformed).code == "E605");
}

TEST_CASE("a robot starting in collision is E606 naming what it hits", "[scene]") {
  auto s = read(scene_text("", "\"open_when\": \"open(Door1)\"", "[2.7, 2.7, 0]"));
  const auto& e = only_error(s);
  CHECK(e.code == "E606");
  CHECK(e.message == "/robot/start: the robot starts in collision with obstacle 'Crate'");
  auto wall = read(scene_text("", "\"open_when\": \"open(Door1)\"", "[0.1, 2, 0]"));
  CHECK(only_error(wall).message ==
        "/robot/start: the robot starts in collision: its footprint at (0.1, 2) overlaps the walls");
}

TEST_CASE("scene names are checked against the task", "[scene]") {
  auto p = translators::load_problem(path("tasks/domains/walkplace.t2r"), path("tasks/realworld/walk_place.task"));
  REQUIRE(p.ok());
  std::string text = scene_text("", "\"open_when\": \"not closd(Door1)\"");
  auto file = domain::make_source("mini.json", text);
  auto s = translators::read_scene(file);
  REQUIRE(s.ok());
  auto diags = translators::check_scene(s.value(), *p->task, file);
  std::vector<std::string> seen;
  for (const auto& d : diags) seen.push_back(d.code + " " + d.message);
  CHECK(seen == std::vector<std::string>{
                    "E604 /objects/0/name: scene object 'Box' is not an object of task 'walk_place'",
                    "E607 /doors/0/open_when: 'closd' is not a predicate of domain 'walkplace'",
                });
  REQUIRE(diags.size() == 2);
  REQUIRE(diags.items()[1].notes.size() == 1);
  CHECK(diags.items()[1].notes[0].message == "did you mean 'closed'?");
}

namespace {

// Well-formedness of the SVG as XML: every tag closes in order, attributes are quoted. Returns element counts.
std::map<std::string, int> xml_elements(const std::string& text, std::string& error) {
  std::map<std::string, int> count;
  std::vector<std::string> stack;
  std::size_t i = 0;
  static const std::regex attr_re(R"(^\s*([A-Za-z_:][-A-Za-z0-9_:.]*)\s*=\s*"[^"<]*")");
  while ((i = text.find('<', i)) != std::string::npos) {
    std::size_t end = text.find('>', i);
    if (end == std::string::npos) {
      error = "unterminated tag";
      return count;
    }
    std::string tag = text.substr(i + 1, end - i - 1);
    i = end + 1;
    if (tag.rfind("?xml", 0) == 0) continue;
    if (!tag.empty() && tag[0] == '/') {
      if (stack.empty() || stack.back() != tag.substr(1)) {
        error = "mismatched </" + tag.substr(1) + ">";
        return count;
      }
      stack.pop_back();
      continue;
    }
    bool self_closing = !tag.empty() && tag.back() == '/';
    if (self_closing) tag.pop_back();
    std::size_t sp = tag.find_first_of(" \n");
    std::string name = tag.substr(0, sp);
    std::string rest = sp == std::string::npos ? "" : tag.substr(sp);
    std::smatch m;
    while (!rest.empty() && rest.find_first_not_of(" \n") != std::string::npos) {
      if (!std::regex_search(rest, m, attr_re)) {
        error = "bad attribute in <" + name + ">: " + rest;
        return count;
      }
      rest = m.suffix();
    }
    ++count[name];
    if (!self_closing) stack.push_back(name);
  }
  if (!stack.empty()) error = "unclosed <" + stack.back() + ">";
  return count;
}

}  // namespace

TEST_CASE("the SVG is well-formed and draws rooms, doors, obstacles, objects and numbered steps", "[scene][svg]") {
  auto src = translators::read_source(path("tasks/scenes/walkplace.json"));
  auto s = translators::read_scene(src.value());
  REQUIRE(s.ok());
  translators::SceneDrawing drawing;
  drawing.door_open = {false};
  drawing.title = "walk <place> & \"door\"";
  drawing.steps.push_back({1, "GoTo(Table)", "feasible", {{1, 1}, {1.75, 3.2}}, {}});
  drawing.steps.push_back({2, "Pick(Bread, Table)", "feasible", {}, {{{1.85, 3.2}, {2.3, 3.4}, {1.6, 4.0}}}});
  drawing.steps.push_back({3, "GoTo(Microwave)", "infeasible", {}, {}});
  std::string svg = translators::render_scene_svg(s.value(), drawing);
  std::string error;
  auto count = xml_elements(svg, error);
  INFO(error);
  REQUIRE(error.empty());
  CHECK(count["svg"] == 1);
  CHECK(count["polygon"] == 2 + 1 + 3);   // rooms, door, obstacles
  CHECK(count["polyline"] == 1 + 1 + 1);  // arm at rest, base path, arm pose
  CHECK(count["g"] == 6 + 3);             // layers and steps
  CHECK(svg.find("class=\"door closed\" data-name=\"Door1\"") != std::string::npos);
  CHECK(svg.find("<title>walk &lt;place&gt; &amp; &quot;door&quot;</title>") != std::string::npos);
  CHECK(svg.find("<title>3. GoTo(Microwave) (infeasible)</title>") != std::string::npos);
  CHECK(svg.find(">2</text>") != std::string::npos);  // the numbered marker of step 2
  drawing.door_open = {true};
  CHECK(translators::render_scene_svg(s.value(), drawing).find("class=\"door open\"") != std::string::npos);
}
