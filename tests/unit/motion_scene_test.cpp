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

TEST_CASE("a JSON syntax error is worded as nlohmann's parser words it, with what it read last", "[scene]") {
  auto e160 = [](const std::string& text) {
    auto s = read(text);
    const auto& e = only_error(s);
    CHECK(e.code == "E160");
    return domain::location_string(e.range) + " " + e.message;
  };
  const std::string prefix = "scene is not valid JSON: syntax error while parsing ";
  // A literal is read up to the first wrong byte, and "last read" runs from the last string or number on.
  CHECK(e160(R"({"a": tru})") == "mini.json:1:10 " + prefix + "value - invalid literal; last read: '\"a\": tru}'");
  // A number is read by its grammar: 1.2 is a number, then '.' cannot start a token.
  CHECK(e160(R"({"a": 1.2.3})") ==
        "mini.json:1:10 " + prefix + "object - invalid literal; last read: '1.2.'; expected '}'");
  CHECK(e160("[01]") == "mini.json:1:3 " + prefix + "array - unexpected number literal; expected ']'");
  CHECK(e160(R"({"a" "b"})") ==
        "mini.json:1:8 " + prefix + "object separator - unexpected string literal; expected ':'");
  CHECK(e160(R"({"a": "x\)") ==
        "mini.json:1:10 " + prefix + "value - invalid string: forbidden character after backslash; last read: '\"x\\'");
  CHECK(e160("{\"a\tb\": 1}") == "mini.json:1:4 " + prefix +
                                     "object key - invalid string: control character U+0009 (HT) must be escaped to "
                                     "\\u0009 or \\t; last read: '\"a<U+0009>'; expected string literal");
  CHECK(e160("{\"a\": \"\\uD800x\"}") ==
        "mini.json:1:14 " + prefix +
            "value - invalid string: surrogate U+D800..U+DBFF must be followed by U+DC00..U+DFFF; last read: "
            "'\"\\uD800x'");
  CHECK(e160("{\"a\": \"\xC3(\"}") ==
        "mini.json:1:9 " + prefix + "value - invalid string: ill-formed UTF-8 byte; last read: '\"\xC3('");
  CHECK(e160("") == "mini.json:1:1 " + prefix + "value - unexpected end of input; expected '[', '{', or a literal");
  CHECK(e160("{} x") ==
        "mini.json:1:4 " + prefix + "value - invalid literal; last read: '{} x'; expected end of input");
  // A number a double cannot hold is refused, in nlohmann's words too.
  CHECK(e160(R"({"a": [1, 1e999]})") ==
        "mini.json:1:15 scene is not valid JSON: [json.exception.out_of_range.406] number overflow parsing '1e999'");
}

TEST_CASE("an integer zero is 0, never -0", "[scene]") {
  auto s = read(scene_text("", "\"open_when\": \"open(Door1)\"", "[1, 1, 0]", "[-0, 9]"));
  CHECK(only_error(s).message == "/objects/0/position: object 'Box' at (0, 9) is outside every room (A, B)");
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
  CHECK(count["polygon"] == 2 + 1 + 3);       // rooms, door, obstacles
  CHECK(count["polyline"] == 1 + 1 + 1 + 1);  // arm at rest, base path, arm pose; the legend's arm
  for (const char* layer :
       {"rooms", "doors", "obstacles", "objects", "robot", "steps", "labels", "scale-bar", "legend", "step-list"})
    CHECK(svg.find(std::string("<g id=\"") + layer + "\"") != std::string::npos);
  CHECK(svg.find("<g class=\"step infeasible\" data-step=\"3\">") != std::string::npos);
  CHECK(svg.find("class=\"door closed\" data-name=\"Door1\"") != std::string::npos);
  CHECK(svg.find("<title>walk &lt;place&gt; &amp; &quot;door&quot;</title>") != std::string::npos);
  CHECK(svg.find("<title>3. GoTo(Microwave) (infeasible)</title>") != std::string::npos);
  CHECK(svg.find(">2</text>") != std::string::npos);  // the numbered marker of step 2
  drawing.door_open = {true};
  CHECK(translators::render_scene_svg(s.value(), drawing).find("class=\"door open\"") != std::string::npos);
}

namespace {

// The mini scene with Box's interaction replaced by `value` (its line is line 9).
std::string with_interaction(const std::string& value) {
  std::string text = scene_text();
  const std::string one = R"("interaction": [2, 1.5, 0])";
  auto at = text.find(one);
  REQUIRE(at != std::string::npos);
  return text.replace(at, one.size(), "\"interaction\": " + value);
}

}  // namespace

TEST_CASE("an object may have several interaction poses, each with an optional reach point", "[scene][interaction]") {
  auto s = read(with_interaction(R"([[2, 1.5, 0], {"pose": [5, 2, 3.1416], "reach": [4.5, 2]}])"));
  INFO(domain::render(s.diagnostics()));
  REQUIRE(s.ok());
  CHECK(s.diagnostics().empty());
  const auto& box = s->objects.at(0);
  REQUIRE(box.interactions.size() == 2);
  CHECK(box.interactions[0].pose == domain::Pose2{2, 1.5, 0});
  CHECK_FALSE(box.interactions[0].reach);
  CHECK(box.interactions[0].where == "/objects/0/interaction/0");
  CHECK(box.interactions[1].pose == domain::Pose2{5, 2, 3.1416});
  REQUIRE(box.interactions[1].reach);
  CHECK(*box.interactions[1].reach == domain::Point2{4.5, 2});
  CHECK(box.interactions[1].where == "/objects/0/interaction/1/pose");
  CHECK(box.reach_from(0) == domain::Point2{2, 2});
  CHECK(box.reach_from(1) == domain::Point2{4.5, 2});

  // One pose, written either way, is a list of one; no "interaction" is none.
  auto one = read(scene_text());
  REQUIRE(one.ok());
  REQUIRE(one->objects[0].interactions.size() == 1);
  CHECK(one->objects[0].interactions[0].where == "/objects/0/interaction");
  auto object = read(with_interaction(R"({"pose": [2, 1.5, 0], "reach": [2, 1.9]})"));
  REQUIRE(object.ok());
  REQUIRE(object->objects[0].interactions.size() == 1);
  CHECK(object->objects[0].reach_from(0) == domain::Point2{2, 1.9});
  auto none = read(with_interaction("[[2, 1.5, 0]]"));
  REQUIRE(none.ok());
  CHECK(none->objects[0].interactions.size() == 1);
}

TEST_CASE("an empty list of interaction poses is E610", "[scene][interaction]") {
  auto s = read(with_interaction("[]"));
  const auto& e = only_error(s);
  CHECK(e.code == "E610");
  CHECK(e.message == "/objects/0/interaction: object 'Box' has an empty list of interaction poses");
  CHECK(domain::location_string(e.range) == "mini.json:9:66");
  REQUIRE(e.notes.size() == 1);
  CHECK(e.notes[0].message ==
        "give at least one pose [x, y, theta], or leave out \"interaction\" if the robot never goes to it");
}

TEST_CASE("an interaction pose or reach point outside every room is E603 naming which", "[scene][interaction]") {
  auto pose = read(with_interaction("[[2, 1.5, 0], [9, 9, 0]]"));
  const auto& e = only_error(pose);
  CHECK(e.code == "E603");
  CHECK(e.message == "/objects/0/interaction/1: the interaction pose of 'Box' at (9, 9) is outside every room");
  CHECK(domain::location_string(e.range) == "mini.json:9:80");
  auto entry = read(with_interaction(R"([[2, 1.5, 0], {"pose": [9, 9, 0]}])"));
  const auto& p = only_error(entry);
  CHECK(p.message == "/objects/0/interaction/1/pose: the interaction pose of 'Box' at (9, 9) is outside every room");
  CHECK(domain::location_string(p.range) == "mini.json:9:89");

  auto reach = read(with_interaction(R"([{"pose": [2, 1.5, 0], "reach": [9, 2]}])"));
  const auto& r = only_error(reach);
  CHECK(r.code == "E603");
  CHECK(r.message == "/objects/0/interaction/0/reach: the reach point of 'Box' at (9, 2) is outside every room");
  CHECK(domain::location_string(r.range) == "mini.json:9:98");
}

TEST_CASE("interaction values of the wrong type are E601 at the element", "[scene][interaction]") {
  struct Case {
    const char* value;
    const char* message;
  };
  const Case cases[] = {
      {R"("north")",
       "/objects/0/interaction: the interaction of 'Box' is a pose [x, y, theta], an object {\"pose\": [x, y, theta], "
       "\"reach\": [x, y]} or a list of them, found a string"},
      {R"([[2, 1.5, 0], "east"])",
       "/objects/0/interaction/1: an interaction pose is [x, y, theta] or {\"pose\": [x, y, theta], \"reach\": [x, "
       "y]}, found a string"},
      {"[[2, 1.5]]", "/objects/0/interaction/0: a pose [x, y, theta] is an array of 3 numbers"},
      {"[2, 1.5]", "/objects/0/interaction: a pose [x, y, theta] is an array of 3 numbers"},
      {R"([{"reach": [2, 2]}])", "/objects/0/interaction/0: an interaction of 'Box' has no \"pose\" [x, y, theta]"},
      {R"([{"pose": [2, 1.5, 0], "reach": [2, "y"]}])",
       "/objects/0/interaction/0/reach/1: expected a finite number, found a string"},
      {R"([{"pose": [2, 1.5, 0], "reach": 2}])", "/objects/0/interaction/0/reach: a point is an array of 2 numbers"},
  };
  for (const auto& c : cases) {
    INFO(c.value);
    auto s = read(with_interaction(c.value));
    const auto& e = only_error(s);
    CHECK(e.code == "E601");
    CHECK(e.message == c.message);
    CHECK(domain::location_string(e.range).rfind("mini.json:9:", 0) == 0);
  }
  // An unknown key in an entry is a warning with a suggestion; the pose still counts.
  auto typo = read(with_interaction(R"([{"pose": [2, 1.5, 0], "rech": [2, 2]}])"));
  REQUIRE(typo.ok());
  REQUIRE(typo.diagnostics().size() == 1);
  const auto& w = typo.diagnostics().items()[0];
  CHECK(w.code == "W601");
  CHECK(w.message == "/objects/0/interaction/0/rech: unknown key \"rech\" is ignored");
  REQUIRE(w.notes.size() == 1);
  CHECK(w.notes[0].message == "did you mean 'reach'?");
  CHECK(typo->objects[0].interactions.size() == 1);
  CHECK_FALSE(typo->objects[0].interactions[0].reach);
}

TEST_CASE("the shipped Walk-Place scene gives Door1 an interaction pose on each side", "[scene][interaction]") {
  auto src = translators::read_source(path("tasks/scenes/walkplace.json"));
  auto s = translators::read_scene(src.value());
  REQUIRE(s.ok());
  const domain::SceneObject* door = nullptr;
  for (const auto& o : s->objects)
    if (o.name == "Door1") door = &o;
  REQUIRE(door);
  REQUIRE(door->interactions.size() == 2);
  CHECK(door->interactions[0].pose.x < 5.0);  // in the kitchen
  CHECK(door->interactions[1].pose.x > 5.2);  // in the hall
  CHECK(door->reach_from(0) == door->position);
  CHECK(door->reach_from(1).x > 5.2);
  // The renderer draws every pose and the reach point.
  std::string svg = translators::render_scene_svg(s.value(), {});
  auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (auto at = svg.find(what); at != std::string::npos; at = svg.find(what, at + 1)) ++n;
    return n;
  };
  CHECK(count("class=\"interaction\"") == 4);  // Table, Microwave, Door1 twice
  CHECK(count("class=\"reach\" data-name=\"Door1\"") == 1);
}

namespace {

std::string repeat(const std::string& s, std::size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

// Each diagnostic as "code@line:col", in order.
std::string codes(const domain::Diagnostics& ds) {
  std::string out;
  for (const auto& d : ds) out += (out.empty() ? "" : " ") + d.code + "@" + domain::location_string(d.range);
  return out;
}

}  // namespace

TEST_CASE("nesting deeper than 64 levels is E550 at the first bracket too deep", "[scene][limits]") {
  // A million levels: neither the reader nor the position finder may recurse on them.
  auto s = read(repeat("[", 1'000'000) + repeat("]", 1'000'000));
  const auto& e = only_error(s);
  CHECK(e.code == "E550");
  CHECK(e.message == "scene nests arrays and objects deeper than 64 levels");
  CHECK(domain::location_string(e.range) == "mini.json:1:65");
  CHECK(codes(read(repeat("[", 1'000'000)).diagnostics()) == "E550@mini.json:1:65");  // never closed
  // Objects count as well as arrays; the 63rd {"a": on line 2 opens level 65.
  auto objects = read("{\"rooms\": [\n" + repeat("{\"a\": ", 70) + "1" + repeat("}", 70) + "]}");
  CHECK(codes(objects.diagnostics()) == "E550@mini.json:2:373");
  // 64 levels are read, and then judged as a scene.
  auto deepest = read(repeat("[", 64) + repeat("]", 64));
  CHECK(only_error(deepest).code == "E601");
}

TEST_CASE("a number beyond +-1e6 is E511 at the number", "[scene][limits]") {
  auto s = read(scene_text("", "\"open_when\": \"open(Door1)\"", "[1, 1, 0]", "[2, 5e40]"));
  const auto& e = only_error(s);
  CHECK(e.code == "E511");
  CHECK(e.message ==
        "/objects/0/position/1: 5e+40 is out of range: a scene's coordinates, lengths and angles lie within "
        "±1000000");
  CHECK(domain::location_string(e.range) == "mini.json:9:47");
  // The issue's reproduction, and 1e300: refused before Boost.Geometry sees them.
  for (const char* big : {"5e40", "1e300", "-1e300"}) {
    auto r =
        read(std::string(R"({"scene":"s","rooms":[{"name":"A","polygon":[[0,0],[1,0],[1,)") + big + R"(],[0,1]]}]})");
    CHECK(codes(r.diagnostics()) == "E511@mini.json:1:61 E601@mini.json:1:1");
  }
  // Radii, lengths and angles are held to the same range.
  auto radius = read(scene_text("", "\"open_when\": \"open(Door1)\"", "[1, 1, 1e7]"));
  CHECK(only_error(radius).message ==
        "/robot/start/2: 1e+07 is out of range: a scene's coordinates, lengths and angles lie within ±1000000");
  // The limit itself is allowed.
  auto far = read(scene_text(R"(,
    {"name": "Far", "polygon": [[-1e6, -1e6], [-999990, -1e6], [-999990, 1e6], [-1e6, 1e6]]})"));
  INFO(domain::render(far.diagnostics()));
  CHECK(far.ok());
}

TEST_CASE("a key twice in one object is E611 at the second, with a note at the first", "[scene]") {
  std::string text = scene_text();
  const std::string once = "\"scene\": \"mini\",";
  text.replace(text.find(once), once.size(), once + " \"scene\": \"again\",");
  auto s = read(text);
  const auto& e = only_error(s);
  CHECK(e.code == "E611");
  CHECK(e.message == "/scene: the key \"scene\" appears twice in one object");
  CHECK(domain::location_string(e.range) == "mini.json:2:20");
  REQUIRE(e.notes.size() == 1);
  CHECK(e.notes[0].message == "first here");
  CHECK(domain::location_string(e.notes[0].range) == "mini.json:2:3");
  // Keys are compared decoded, and the pointer names the member inside nested objects.
  std::string nested = scene_text();
  nested.replace(nested.find("{\"circle\": 0.3}"), 15, "{\"circle\": 0.3, \"\\u0063ircle\": 0.4}");
  CHECK(only_error(read(nested)).message == "/robot/footprint/circle: the key \"circle\" appears twice in one object");
  // The same key in two objects is no duplicate.
  CHECK(read(scene_text()).ok());
}

TEST_CASE("a UTF-8 byte order mark at the start is skipped; positions are counted without it", "[scene]") {
  auto plain = read(scene_text());
  auto bom = read("\xEF\xBB\xBF" + scene_text());
  INFO(domain::render(bom.diagnostics()));
  REQUIRE(bom.ok());
  CHECK(bom.diagnostics().empty());
  CHECK(bom->rooms.size() == plain->rooms.size());
  CHECK(bom->name == "mini");
  // The mark is not part of the text (as an editor shows it): positions are those of the file without it.
  std::string bad = R"(,
    {"name": "Bow", "polygon": [[0, 5], [2, 7], [2, 5], [0, 7]]})";
  CHECK(codes(read("\xEF\xBB\xBF" + scene_text(bad)).diagnostics()) == "E602@mini.json:6:32");
  CHECK(codes(read("\xEF\xBB\xBF{\"scene\": 5}").diagnostics()) ==
        "E601@mini.json:1:11 E601@mini.json:1:1 E601@mini.json:1:1");
  // Only one, and only at the start.
  CHECK(only_error(read("\xEF\xBB\xBF\xEF\xBB\xBF" + scene_text())).code == "E160");
  CHECK(only_error(read("{\xEF\xBB\xBF}")).code == "E160");
  CHECK(only_error(read("\xEF\xBB{}")).code == "E160");
}

TEST_CASE("an unknown key with '/' or '~' in it is pointed at with an escaped JSON pointer", "[scene]") {
  std::string text = scene_text();
  const std::string kind = "\"kind\": \"mobile\",";
  text.replace(text.find(kind), kind.size(), kind + " \"a/b~c\": 1,");
  auto s = read(text);
  REQUIRE(s.ok());
  REQUIRE(s.diagnostics().size() == 1);
  const auto& w = *s.diagnostics().begin();
  CHECK(w.code == "W601");
  CHECK(w.message == "/robot/a~1b~0c: unknown key \"a/b~c\" is ignored");
  CHECK(domain::location_string(w.range) == "mini.json:10:40");
}

// How the time of many diagnostics grows with their number is measured by perf/reader_scaling.py ("scene, unknown
// keys", docs/performance.md), not here.
TEST_CASE("each of fifty thousand unknown keys is located at its own key", "[scene][limits]") {
  std::string keys;
  for (int i = 0; i < 50'000; ++i) keys += "\"x" + std::to_string(i) + "\": 0, ";
  std::string text = scene_text();
  text.insert(1, keys);
  auto s = read(text);
  REQUIRE(s.ok());
  CHECK(s.diagnostics().size() == 50'000);
  // Keys are reported in sorted order; the last one written sits near the end of line 1.
  const domain::Diagnostic* last = nullptr;
  for (const auto& d : s.diagnostics())
    if (d.message == "/x49999: unknown key \"x49999\" is ignored") last = &d;
  REQUIRE(last != nullptr);
  CHECK(domain::location_string(last->range) == "mini.json:1:" + std::to_string(keys.size() - 1));
}
