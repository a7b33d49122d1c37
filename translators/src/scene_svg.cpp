#include "t2r/translators/scene_svg.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "scene_svg_parts.hpp"

namespace t2r::translators {

using domain::Point2;
using scene_svg::Box;
using scene_svg::status_colour;
using scene_svg::text_width;
using scene_svg::xml_escape;

namespace {

constexpr double k_target_width = 1000;  // px the scene is scaled to, within the scale limits below
constexpr double k_min_scale = 2, k_max_scale = 600;
constexpr double k_margin = 70, k_pad = 16;  // px around the scene; px left and right of the text

struct Frame {
  double min_x, max_y, scale, top;
  double x(double v) const { return (v - min_x) * scale; }
  double y(double v) const { return top + (max_y - v) * scale; }  // SVG's y grows downwards
};

std::string points(const Frame& f, const std::vector<Point2>& pts) {
  std::string out;
  for (const auto& p : pts) out += fmt::format("{}{:.1f},{:.1f}", out.empty() ? "" : " ", f.x(p.x), f.y(p.y));
  return out;
}

Point2 centroid(const domain::Polygon2& poly) {
  Point2 c{0, 0};
  for (const auto& p : poly)
    c = {c.x + p.x / static_cast<double>(poly.size()), c.y + p.y / static_cast<double>(poly.size())};
  return c;
}

// What a map label says of a verdict: the last clause of its reason ("Door1 is closed"), kept short.
std::string short_reason(const std::string& reason) {
  auto at = reason.rfind(": ");
  std::string s = at == std::string::npos ? reason : reason.substr(at + 2);
  if (s.size() > 48) s = s.substr(0, 45) + "...";
  return s;
}

std::string door_note(const std::string& name, bool open, const std::vector<DoorChange>& changes) {
  std::string s = name + (open ? ": open" : ": closed");
  for (const auto& c : changes) s += fmt::format(", {} at step {}", c.open ? "opened" : "closed", c.step);
  return s;
}

// A scale bar of a round length near 150 px.
std::string scale_bar(double scale, double x, double y, Box& box) {
  double metres = 0.05;
  for (double m : {0.05, 0.1, 0.2, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0})
    if (m * scale <= 160) metres = m;
  const double w = metres * scale;
  const std::string label = metres < 1 ? fmt::format("{:g} cm", metres * 100) : fmt::format("{:g} m", metres);
  box = {x - 4, y - 22, w + 8, 30};
  return fmt::format(
      "<g id=\"scale-bar\" class=\"scale-bar\" data-metres=\"{:g}\" data-pixels=\"{:.1f}\">"
      "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"6\" fill=\"#222\"/>"
      "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"6\" fill=\"#fff\" stroke=\"#222\"/>"
      "<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"12\" text-anchor=\"middle\">{}</text></g>\n",
      metres, w, x, y, w / 2, x + w / 2, y, w / 2, x + w / 2, y - 6, label);
}

// The leaf of a door swung open about one end of its doorway (into +x or +y), with the arc it sweeps.
// `area` gets the box the swing covers, which labels keep clear of.
std::string door_swing(const Frame& f, const domain::SceneDoor& d, Box& area) {
  double x0 = std::numeric_limits<double>::max(), y0 = x0, x1 = std::numeric_limits<double>::lowest(), y1 = x1;
  for (const auto& p : d.polygon)
    x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  Point2 hinge, shut, swung;
  if (y1 - y0 >= x1 - x0) {
    hinge = {(x0 + x1) / 2, y1}, shut = {hinge.x, y0}, swung = {hinge.x + (y1 - y0), y1};
  } else {
    hinge = {x0, (y0 + y1) / 2}, shut = {x1, hinge.y}, swung = {x0, hinge.y + (x1 - x0)};
  }
  const double r = std::hypot(shut.x - hinge.x, shut.y - hinge.y) * f.scale;
  const double ax = std::min({f.x(hinge.x), f.x(shut.x), f.x(swung.x)}),
               ay = std::min({f.y(hinge.y), f.y(shut.y), f.y(swung.y)});
  area = {ax, ay, std::max({f.x(hinge.x), f.x(shut.x), f.x(swung.x)}) - ax,
          std::max({f.y(hinge.y), f.y(shut.y), f.y(swung.y)}) - ay};
  return fmt::format(
      "<g class=\"door-swing\" data-name=\"{}\"><line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" "
      "stroke=\"#8c564b\" stroke-width=\"3\"/><path d=\"M{:.1f},{:.1f} A{:.1f},{:.1f} 0 0 0 {:.1f},{:.1f}\" "
      "fill=\"none\" "
      "stroke=\"#8c564b\" stroke-dasharray=\"3 3\"/></g>\n",
      xml_escape(d.name), f.x(hinge.x), f.y(hinge.y), f.x(swung.x), f.y(swung.y), f.x(shut.x), f.y(shut.y), r, r,
      f.x(swung.x), f.y(swung.y));
}

struct Placed {
  std::string svg, leaders;
};

// A text label placed beside (or on) its anchor, with a white backing box and a leader line when it moved away.
void add_label(Placed& out, scene_svg::LabelPlacer& placer, double ax, double ay, const std::string& text,
               const std::string& kind, double font, const char* colour, bool on_anchor) {
  const double w = text_width(text, font) + 6, h = font + 5;
  const Box b = placer.place(ax, ay, w, h, on_anchor);
  const double nx = std::clamp(ax, b.x, b.x + b.w), ny = std::clamp(ay, b.y, b.y + b.h);
  if (std::hypot(nx - ax, ny - ay) > 12)
    out.leaders += fmt::format(
        "<line class=\"leader\" x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#777\" "
        "stroke-width=\"0.8\"/>\n",
        ax, ay, nx, ny);
  out.svg += fmt::format(
      "<rect class=\"placed label-bg\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" rx=\"2\" "
      "fill=\"#ffffff\" fill-opacity=\"0.8\"/><text class=\"label {}\" x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"{}\" "
      "fill=\"{}\" text-anchor=\"middle\">{}</text>\n",
      b.x, b.y, b.w, b.h, kind, b.cx(), b.cy() + font * 0.36, font, colour, xml_escape(text));
}

// What the map covers, in metres, and its size in px.
struct MapLayout {
  double min_x, min_y, max_x, max_y;
  double scale, width, height;
};

// The half-size of the box the map keeps around the robot's start: its radius, or 0.3 m for a footprint.
double robot_reach(const domain::RobotModel& robot) {
  return robot.shape == domain::RobotModel::Shape::Circle ? robot.radius : 0.3;
}

// Everything drawn fits: the rooms, doors, objects with their interaction poses, the robot and the steps' paths,
// scaled to the target width and with a margin all round.
MapLayout map_layout(const domain::Scene& scene, const SceneDrawing& drawing) {
  double min_x = std::numeric_limits<double>::max(), min_y = min_x;
  double max_x = std::numeric_limits<double>::lowest(), max_y = max_x;
  auto grow = [&](Point2 p) {
    min_x = std::min(min_x, p.x);
    min_y = std::min(min_y, p.y);
    max_x = std::max(max_x, p.x);
    max_y = std::max(max_y, p.y);
  };
  for (const auto& r : scene.rooms)
    for (const auto& p : r.polygon) grow(p);
  for (const auto& d : scene.doors)
    for (const auto& p : d.polygon) grow(p);
  for (const auto& o : scene.objects) {
    grow(o.position);
    for (const auto& ip : o.interactions) grow(ip.pose.point());
  }
  const auto& robot = scene.robot;
  const double r_robot = robot_reach(robot);
  grow({robot.start.x - r_robot, robot.start.y - r_robot});
  grow({robot.start.x + r_robot, robot.start.y + r_robot});
  for (const auto& s : drawing.steps) {
    for (const auto& p : s.base_path) grow(p);
    for (const auto& pose : s.arm_poses)
      for (const auto& p : pose) grow(p);
  }
  if (min_x > max_x) min_x = min_y = 0, max_x = max_y = 1;
  const double scale =
      std::clamp((k_target_width - 2 * k_margin) / std::max(max_x - min_x, 0.1), k_min_scale, k_max_scale);
  const double margin = k_margin / scale;
  min_x -= margin, min_y -= margin, max_x += margin, max_y += margin;
  const double width = std::ceil((max_x - min_x) * scale), map_h = std::ceil((max_y - min_y) * scale);
  return {min_x, min_y, max_x, max_y, scale, width, map_h};
}

std::string group(const char* id, const std::string& content) {
  return fmt::format("<g id=\"{}\">\n", id) + content + "</g>\n";
}

std::string draw_rooms(const Frame& f, const domain::Scene& scene) {
  std::string out;
  for (const auto& r : scene.rooms)
    out += fmt::format("<polygon class=\"room\" data-name=\"{}\" points=\"{}\" fill=\"#fafaf5\" stroke=\"#333\"/>\n",
                       xml_escape(r.name), points(f, r.polygon));
  return out;
}

// Doors in their state before the first step; a door the plan has open also gets its swing, whose area goes to
// `swing_areas`.
std::string draw_doors(const Frame& f, const domain::Scene& scene, const SceneDrawing& drawing,
                       std::vector<Box>& swing_areas) {
  std::string out;
  for (std::size_t i = 0; i < scene.doors.size(); ++i) {
    const auto& d = scene.doors[i];
    const bool open = i < drawing.door_open.size() && drawing.door_open[i];
    out += fmt::format(
        "<polygon class=\"door {}\" data-name=\"{}\" points=\"{}\" fill=\"{}\" stroke=\"{}\" stroke-width=\"1.5\" "
        "stroke-dasharray=\"{}\"/>\n",
        open ? "open" : "closed", xml_escape(d.name), points(f, d.polygon), open ? "#fafaf5" : "#8c564b",
        open ? "#8c564b" : "#5a3328", open ? "4 3" : "none");
    if (scene_svg::opens_during(drawing, i)) out += door_swing(f, d, swing_areas.emplace_back());
  }
  return out;
}

std::string draw_obstacles(const Frame& f, const domain::Scene& scene) {
  std::string out;
  for (const auto& o : scene.obstacles)
    out += fmt::format(
        "<polygon class=\"obstacle\" data-name=\"{}\" points=\"{}\" fill=\"{}\" stroke=\"#333\"><title>{}</title>"
        "</polygon>\n",
        xml_escape(o.name), points(f, o.polygon), o.blocks_base ? "#bbb" : "#ddd", xml_escape(o.name));
  return out;
}

// Objects as dots, each interaction pose as a short line in its heading, and where the arm reaches as a ring.
std::string draw_objects(const Frame& f, const domain::Scene& scene) {
  std::string out;
  for (const auto& o : scene.objects) {
    out += fmt::format(
        "<circle class=\"object\" data-name=\"{}\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"5\" fill=\"#2ca02c\"/>\n",
        xml_escape(o.name), f.x(o.position.x), f.y(o.position.y));
    for (const auto& ip : o.interactions) {
      const auto& p = ip.pose;
      const double len = 24 / f.scale;  // px, whatever the scale
      out += fmt::format(
          "<line class=\"interaction\" data-name=\"{}\" x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" "
          "stroke=\"#2ca02c\" stroke-dasharray=\"2 2\"/>\n",
          xml_escape(o.name), f.x(p.x), f.y(p.y), f.x(p.x + len * std::cos(p.theta)),
          f.y(p.y + len * std::sin(p.theta)));
      if (ip.reach)
        out += fmt::format(
            "<circle class=\"reach\" data-name=\"{}\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\" fill=\"none\" "
            "stroke=\"#2ca02c\"/>\n",
            xml_escape(o.name), f.x(ip.reach->x), f.y(ip.reach->y));
    }
  }
  return out;
}

// The robot at its start, with its arm at rest.
std::string draw_robot(const Frame& f, const domain::RobotModel& robot) {
  std::string out;
  const auto& s0 = robot.start;
  if (robot.shape == domain::RobotModel::Shape::Circle) {
    out += fmt::format(
        "<circle class=\"robot\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\" fill=\"none\" stroke=\"#9467bd\" "
        "stroke-width=\"2\"/>\n",
        f.x(s0.x), f.y(s0.y), robot.radius * f.scale);
  } else {
    std::vector<Point2> moved;
    for (const auto& q : robot.footprint)
      moved.push_back({s0.x + std::cos(s0.theta) * q.x - std::sin(s0.theta) * q.y,
                       s0.y + std::sin(s0.theta) * q.x + std::cos(s0.theta) * q.y});
    out += fmt::format("<polygon class=\"robot\" points=\"{}\" fill=\"none\" stroke=\"#9467bd\" stroke-width=\"2\"/>\n",
                       points(f, moved));
  }
  if (robot.has_arm)
    out += fmt::format(
        "<polyline class=\"arm-rest\" points=\"{}\" fill=\"none\" stroke=\"#9467bd\" stroke-width=\"3\"/>\n",
        points(f, domain::arm_points(robot.arm, s0, robot.arm.rest)));
  return out;
}

// Where a step's number goes (in px): the end of its path, or where a step without one was going.
struct Anchor {
  double x, y;
  const SceneDrawingStep* step;
};

// The steps' paths; their numbers are placed with the labels, at the anchors this adds.
std::string draw_steps(const Frame& f, const SceneDrawing& drawing, std::vector<Anchor>& anchors) {
  std::string out;
  for (const auto& step : drawing.steps) {
    const char* colour = status_colour(step.status);
    out += fmt::format("<g class=\"step {}\" data-step=\"{}\"><title>{}. {} ({})</title>\n", xml_escape(step.status),
                       step.number, step.number, xml_escape(step.label), xml_escape(step.status));
    std::optional<Point2> anchor;
    if (step.base_path.size() >= 2) {
      out += fmt::format(
          "<polyline class=\"base-path\" points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2.5\" "
          "marker-end=\"url(#arrow)\"/>\n",
          points(f, step.base_path), colour);
      anchor = step.base_path.back();
    }
    for (std::size_t k = 0; k < step.arm_poses.size(); ++k) {
      const bool last = k + 1 == step.arm_poses.size();
      out += fmt::format(
          "<polyline class=\"arm-pose\" points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\" "
          "stroke-opacity=\"{}\"/>\n",
          points(f, step.arm_poses[k]), colour, last ? 3 : 1, last ? "1" : "0.35");
      if (last && !step.arm_poses[k].empty()) anchor = step.arm_poses[k].back();
    }
    if (!anchor && step.tried_from && step.tried_to) {
      const Point2 a = *step.tried_from, b = *step.tried_to;
      out += fmt::format(
          "<line class=\"tried\" x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\" "
          "stroke-width=\"2.5\" stroke-dasharray=\"8 5\"/>\n",
          f.x(a.x), f.y(a.y), f.x(b.x), f.y(b.y), colour);
      const double cx = f.x(b.x), cy = f.y(b.y);
      out += fmt::format(
          "<path class=\"cross\" d=\"M{:.1f},{:.1f} l12,12 m0,-12 l-12,12\" stroke=\"{}\" stroke-width=\"3\"/>\n",
          cx - 6, cy - 6, colour);
      anchor = b;
    }
    if (anchor) anchors.push_back({f.x(anchor->x), f.y(anchor->y), &step});
    out += "</g>\n";
  }
  return out;
}

// The map: its background, then each layer in its own group, bottom first.
std::string draw_map(const Frame& f, const MapLayout& m, const domain::Scene& scene, const SceneDrawing& drawing,
                     std::vector<Box>& swing_areas, std::vector<Anchor>& anchors) {
  std::string out = fmt::format("<rect class=\"map\" x=\"0\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#e4e2dc\"/>\n",
                                f.top, m.width, m.height);
  out += group("rooms", draw_rooms(f, scene));
  out += group("doors", draw_doors(f, scene, drawing, swing_areas));
  out += group("obstacles", draw_obstacles(f, scene));
  out += group("objects", draw_objects(f, scene));
  out += group("robot", draw_robot(f, scene.robot));
  out += group("steps", draw_steps(f, drawing, anchors));
  return out;
}

// What labels must not cover: the objects' dots, their interaction poses and reach rings, and the doors' swings.
void block_marks(scene_svg::LabelPlacer& placer, const Frame& f, const domain::Scene& scene,
                 const std::vector<Box>& swing_areas) {
  for (const auto& o : scene.objects) {
    placer.block({f.x(o.position.x) - 6, f.y(o.position.y) - 6, 12, 12});
    for (const auto& ip : o.interactions) {
      const double x = f.x(ip.pose.x), y = f.y(ip.pose.y), c = 24 * std::cos(ip.pose.theta),
                   s = -24 * std::sin(ip.pose.theta);
      placer.block({std::min(x, x + c) - 3, std::min(y, y + s) - 3, std::abs(c) + 6, std::abs(s) + 6});
      if (ip.reach) placer.block({f.x(ip.reach->x) - 4, f.y(ip.reach->y) - 4, 8, 8});
    }
  }
  for (const auto& b : swing_areas) placer.block(b);
}

// The step numbers, in round badges at their anchors (or led to them), and for a step that is neither feasible nor
// without motion, the reason beside its badge.
void label_steps(Placed& labels, std::string& badges, scene_svg::LabelPlacer& placer,
                 const std::vector<Anchor>& anchors) {
  std::vector<std::pair<Box, const Anchor*>> badge_boxes;
  for (const auto& a : anchors) {
    const std::string num = std::to_string(a.step->number);
    const double bw = std::max(18.0, text_width(num, 11) + 8);
    const Box b = placer.place(a.x, a.y, bw, 18, true);
    if (std::hypot(b.cx() - a.x, b.cy() - a.y) > 8)
      labels.leaders += fmt::format(
          "<line class=\"leader\" x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\" "
          "stroke-width=\"1\"/>\n",
          a.x, a.y, b.cx(), b.cy(), status_colour(a.step->status));
    badges += fmt::format(
        "<rect class=\"placed step-marker\" data-step=\"{}\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"18\" "
        "rx=\"9\" fill=\"{}\" stroke=\"#fff\"/><text class=\"step-number\" x=\"{:.1f}\" y=\"{:.1f}\" fill=\"white\" "
        "font-size=\"11\" font-weight=\"bold\" text-anchor=\"middle\">{}</text>\n",
        a.step->number, b.x, b.y, b.w, status_colour(a.step->status), b.cx(), b.cy() + 4, num);
    badge_boxes.push_back({b, &a});
  }
  for (const auto& [b, a] : badge_boxes) {
    const auto& st = *a->step;
    if (st.status == "feasible" || st.status == "no motion") continue;
    add_label(labels, placer, b.cx(), b.cy(),
              fmt::format("step {} {}: {}", st.number, st.status, short_reason(st.reason)), "reason", 12,
              status_colour(st.status), false);
  }
}

// The names of the doors (with their changes), objects, the robot, obstacles and rooms, in that order of priority.
void label_scene(Placed& labels, scene_svg::LabelPlacer& placer, const Frame& f, const domain::Scene& scene,
                 const SceneDrawing& drawing) {
  for (std::size_t i = 0; i < scene.doors.size(); ++i) {
    const auto& d = scene.doors[i];
    const Point2 c = centroid(d.polygon);
    const bool open = i < drawing.door_open.size() && drawing.door_open[i];
    static const std::vector<DoorChange> none;
    add_label(labels, placer, f.x(c.x), f.y(c.y),
              door_note(d.name, open, i < drawing.door_changes.size() ? drawing.door_changes[i] : none), "door-note",
              12, "#5a3328", false);
  }
  for (const auto& o : scene.objects) {
    if (std::any_of(scene.doors.begin(), scene.doors.end(), [&](const auto& d) { return d.name == o.name; })) continue;
    add_label(labels, placer, f.x(o.position.x), f.y(o.position.y), o.name, "object-label", 12, "#1d5e1d", false);
  }
  const auto& s0 = scene.robot.start;
  add_label(labels, placer, f.x(s0.x), f.y(s0.y) + robot_reach(scene.robot) * f.scale, "robot", "robot-label", 11,
            "#6b4596", false);
  for (const auto& o : scene.obstacles) {
    const Point2 c = centroid(o.polygon);
    add_label(labels, placer, f.x(c.x), f.y(c.y), o.name, "obstacle-label", 11, "#555", true);
  }
  for (const auto& r : scene.rooms) {
    double left = std::numeric_limits<double>::max(), top = std::numeric_limits<double>::lowest();
    for (const auto& p : r.polygon) left = std::min(left, p.x), top = std::max(top, p.y);
    const double w = text_width(r.name, 15) + 6;
    add_label(labels, placer, f.x(left) + w / 2 + 6, f.y(top) + 16, r.name, "room-label", 15, "#888", true);
  }
}

// The SVG document around `body` (header, map, labels, scale bar and panel, drawn in that order).
std::string document(double width, double height, double scale, const std::string& title, const std::string& body) {
  std::string out;
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" viewBox=\"0 0 {:.0f} {:.0f}\" "
      "font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"12\" data-scale=\"{:.2f}\">\n",
      width, height, width, height, scale);
  out += fmt::format("<title>{}</title>\n", xml_escape(title));
  out += fmt::format(
      "<defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"8\" refY=\"5\" markerWidth=\"5\" markerHeight=\"5\" "
      "orient=\"auto\" markerUnits=\"strokeWidth\"><path d=\"M0,0 L10,5 L0,10 z\" fill=\"{}\"/></marker></defs>\n",
      status_colour("feasible"));
  out += fmt::format("<rect class=\"background\" x=\"0\" y=\"0\" width=\"{:.0f}\" height=\"{:.0f}\" fill=\"#fff\"/>\n",
                     width, height);
  out += body;
  out += "</svg>\n";
  return out;
}

}  // namespace

std::string render_scene_svg(const domain::Scene& scene, const SceneDrawing& drawing) {
  const MapLayout m = map_layout(scene, drawing);
  const std::string title = drawing.title.empty() ? scene.name : drawing.title;
  double header_h = 0;
  const std::string header = scene_svg::render_header(title, drawing, k_pad, m.width - 2 * k_pad, header_h);
  const Frame f{m.min_x, m.max_y, m.scale, header_h};

  std::vector<Box> swing_areas;
  std::vector<Anchor> anchors;
  const std::string map = draw_map(f, m, scene, drawing, swing_areas, anchors);

  // Labels: step numbers first (they matter most), then the reasons, doors, objects, the robot, obstacles, rooms.
  scene_svg::LabelPlacer placer({2, header_h + 2, m.width - 4, m.height - 4});
  block_marks(placer, f, scene, swing_areas);
  Box bar_box;
  const std::string bar = scale_bar(m.scale, k_pad + 4, header_h + m.height - 14, bar_box);
  placer.block(bar_box);
  Placed labels;
  std::string badges;
  label_steps(labels, badges, placer, anchors);
  label_scene(labels, placer, f, scene, drawing);
  const std::string label_group = "<g id=\"labels\">\n" + labels.leaders + badges + labels.svg + "</g>\n";

  double panel_h = 0;
  const std::string panel =
      scene_svg::render_panel(scene, drawing, k_pad, header_h + m.height + 18, m.width - 2 * k_pad, panel_h);
  const double height = std::ceil(header_h + m.height + 18 + panel_h + 12);
  return document(m.width, height, m.scale, title, header + map + label_group + bar + panel);
}

}  // namespace t2r::translators
