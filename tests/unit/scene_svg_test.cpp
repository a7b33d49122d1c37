// Scene pictures: title, legend, scale bar, numbered steps, the infeasible step's colour and reason, doors marked with
// the steps that open them, a size that fits the scene, and no label over another.
#include <catch2/catch.hpp>

#include <map>
#include <regex>
#include <string>
#include <vector>

#include "t2r/translators/load.hpp"
#include "t2r/translators/scene_json.hpp"
#include "t2r/translators/scene_svg.hpp"

namespace {

using namespace t2r;

domain::Scene shipped(const std::string& name) {
  auto src = translators::read_source(std::string(T2R_SOURCE_DIR) + "/tasks/scenes/" + name + ".json");
  REQUIRE(src.ok());
  auto s = translators::read_scene(src.value());
  REQUIRE(s.ok());
  return s.value();
}

using Attributes = std::map<std::string, std::string>;

// Every `tag` element whose class starts with `cls`, with its attributes.
std::vector<Attributes> elements(const std::string& svg, const std::string& tag, const std::string& cls) {
  std::vector<Attributes> out;
  const std::regex element("<" + tag + "\\s([^>]*)>"), attr("([a-z-]+)=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), element); it != std::sregex_iterator(); ++it) {
    Attributes a;
    const std::string inside = (*it)[1];
    for (auto jt = std::sregex_iterator(inside.begin(), inside.end(), attr); jt != std::sregex_iterator(); ++jt)
      a[(*jt)[1]] = (*jt)[2];
    if (a["class"].rfind(cls, 0) == 0) out.push_back(a);
  }
  return out;
}

double num(const Attributes& a, const std::string& key) { return std::stod(a.at(key)); }

// Pairs of placed boxes (labels and step numbers) that overlap, as "i/j".
std::vector<std::string> overlapping_labels(const std::string& svg) {
  auto boxes = elements(svg, "rect", "placed");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      const auto &a = boxes[i], &b = boxes[j];
      if (num(a, "x") < num(b, "x") + num(b, "width") && num(b, "x") < num(a, "x") + num(a, "width") &&
          num(a, "y") < num(b, "y") + num(b, "height") && num(b, "y") < num(a, "y") + num(a, "height"))
        out.push_back(std::to_string(i) + "/" + std::to_string(j));
    }
  return out;
}

double svg_width(const std::string& svg) {
  std::smatch m;
  REQUIRE(std::regex_search(svg, m, std::regex("<svg [^>]*width=\"([0-9.]+)\"")));
  return std::stod(m[1]);
}

translators::SceneDrawing walk_drawing() {
  translators::SceneDrawing d;
  d.title = "Scene walkplace \u00b7 task walk_place_door_closed \u00b7 plan x.plan";
  d.subtitle = "Heat the bread in the microwave in the other room.";
  d.door_open = {false};
  d.door_changes = {{{4, true}}};
  d.steps.push_back({1, "GoTo(Table)", "feasible", {{1, 1}, {1.75, 3.2}}, {}});
  d.steps.push_back({2, "Pick(Bread, Table)", "feasible", {}, {{{1.85, 3.2}, {2.3, 3.4}, {1.6, 4.0}}}});
  translators::SceneDrawingStep shut;
  shut.number = 3;
  shut.label = "GoTo(Microwave)";
  shut.status = "infeasible";
  shut.reason = "no collision-free base path from Kitchen to Hall (Microwave): Door1 is closed";
  shut.tried_from = domain::Point2{1.75, 3.2};
  shut.tried_to = domain::Point2{9.2, 3.7};
  d.steps.push_back(shut);
  d.steps.push_back({4, "Open(Microwave)", "feasible", {}, {{{9.3, 3.7}, {9.5, 4.1}, {9.2, 4.6}}}});
  d.steps.push_back({5, "Put(Bread, Microwave)", "feasible", {}, {{{9.3, 3.7}, {9.5, 4.1}, {9.2, 4.6}}}});
  return d;
}

}  // namespace

TEST_CASE("a scene picture has a title, a legend, a scale bar and its steps numbered", "[scene][svg]") {
  const std::string svg = translators::render_scene_svg(shipped("walkplace"), walk_drawing());
  INFO(svg);
  CHECK(svg.find("<text class=\"title\"") != std::string::npos);
  CHECK(svg.find(">Scene walkplace \u00b7 task walk_place_door_closed \u00b7 plan x.plan</text>") != std::string::npos);
  CHECK(svg.find(">Heat the bread in the microwave in the other room.</text>") != std::string::npos);
  CHECK(svg.find(">5 steps: 4 feasible, step 3 infeasible</text>") != std::string::npos);
  // The legend explains what is drawn, the infeasible step among it.
  CHECK(svg.find("<g id=\"legend\"") != std::string::npos);
  for (const char* item : {">room</text>", ">door, closed</text>", ">base path of a step</text>",
                           ">infeasible step: no path, robot to goal</text>", ">step n, where it ends</text>"})
    CHECK(svg.find(item) != std::string::npos);
  // 1 m of the scale bar is as long as a metre of the map.
  auto bar = elements(svg, "g", "scale-bar");
  REQUIRE(bar.size() == 1);
  std::smatch m;
  REQUIRE(std::regex_search(svg, m, std::regex("data-scale=\"([0-9.]+)\"")));
  CHECK(num(bar[0], "data-pixels") == Approx(num(bar[0], "data-metres") * std::stod(m[1])).epsilon(0.01));
  CHECK(svg.find(">1 m</text>") != std::string::npos);
  // Every step has its number on the map and in the list.
  auto markers = elements(svg, "rect", "placed step-marker");
  REQUIRE(markers.size() == 5);
  for (std::size_t i = 0; i < markers.size(); ++i) CHECK(markers[i].at("data-step") == std::to_string(i + 1));
  CHECK(elements(svg, "g", "list-step").size() == 5);
  // The picture is sized for the scene: about 1000 px for 10 m.
  CHECK(svg_width(svg) >= 800);
  CHECK(svg_width(svg) <= 1200);
}

TEST_CASE("an infeasible step is drawn in its own colour with its reason", "[scene][svg]") {
  const std::string svg = translators::render_scene_svg(shipped("walkplace"), walk_drawing());
  INFO(svg);
  const std::string red = "#d62728";
  auto tried = elements(svg, "line", "tried");
  REQUIRE(tried.size() == 1);
  CHECK(tried[0].at("stroke") == red);
  CHECK(tried[0].at("stroke-dasharray") != "");
  auto markers = elements(svg, "rect", "placed step-marker");
  REQUIRE(markers.size() == 5);
  CHECK(markers[2].at("fill") == red);
  CHECK(markers[0].at("fill") != red);
  CHECK(svg.find(">step 3 infeasible: Door1 is closed</text>") != std::string::npos);
  CHECK(svg.find("fill=\"" + red + "\" text-anchor=\"middle\">step 3 infeasible") != std::string::npos);
  // The full reason is in the list of steps.
  CHECK(svg.find("GoTo(Microwave): infeasible \u2014 no collision-free base path from Kitchen to Hall (Microwave): "
                 "Door1 is") != std::string::npos);
  CHECK(svg.find("class=\"note\"") != std::string::npos);  // later steps are checked as if step 3 had happened
}

TEST_CASE("a door the plan opens is drawn closed, swung open and annotated with the step", "[scene][svg][door]") {
  const std::string svg = translators::render_scene_svg(shipped("walkplace"), walk_drawing());
  CHECK(svg.find("class=\"door closed\" data-name=\"Door1\"") != std::string::npos);
  CHECK(svg.find("<g class=\"door-swing\" data-name=\"Door1\">") != std::string::npos);
  CHECK(svg.find(">Door1: closed, opened at step 4</text>") != std::string::npos);
  CHECK(svg.find(">door swung open (while the plan has it open)</text>") != std::string::npos);
  translators::SceneDrawing never;
  never.door_open = {false};
  const std::string shut = translators::render_scene_svg(shipped("walkplace"), never);
  CHECK(shut.find("class=\"door-swing\"") == std::string::npos);
  CHECK(shut.find(">Door1: closed</text>") != std::string::npos);
}

TEST_CASE("no two labels overlap, in the walk-place scene and on the crowded tabletop", "[scene][svg][labels]") {
  // The check itself sees an overlap.
  CHECK(overlapping_labels("<rect class=\"placed a\" x=\"0\" y=\"0\" width=\"10\" height=\"10\"/><rect "
                           "class=\"placed b\" x=\"5\" y=\"5\" width=\"10\" height=\"10\"/>")
            .size() == 1);
  const std::string walk = translators::render_scene_svg(shipped("walkplace"), walk_drawing());
  CHECK(elements(walk, "rect", "placed").size() >= 5 + 4 + 3 + 2);  // steps, objects, obstacles, rooms
  CHECK(overlapping_labels(walk).empty());

  // Six arm steps that end next to the fruits and baskets of a 1.8 m table.
  translators::SceneDrawing d;
  d.title = "Scene tabletop";
  const std::vector<domain::Point2> ends = {{-0.25, 0.45}, {-0.55, 0.85}, {0.05, 0.4},
                                            {0.0, 0.95},   {0.3, 0.45},   {0.55, 0.85}};
  for (std::size_t i = 0; i < ends.size(); ++i)
    d.steps.push_back({i + 1, "Pick", "feasible", {}, {{{0, 0}, {0.2, 0.3}, ends[i]}}});
  const std::string table = translators::render_scene_svg(shipped("tabletop"), d);
  INFO(table);
  CHECK(svg_width(table) >= 800);  // a 1.8 m table is drawn large enough to read
  auto labels = elements(table, "rect", "placed");
  CHECK(labels.size() == 6 + 9 + 1 + 1 + 1);  // steps, objects, robot, obstacle, room
  auto overlaps = overlapping_labels(table);
  INFO(overlaps.size());
  CHECK(overlaps.empty());
  CHECK(table.find(">25 cm</text>") != std::string::npos);
}
