#include "t2r/translators/scene_svg.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace t2r::translators {

using domain::Point2;

namespace {

constexpr double scale = 100;  // pixels per metre

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // Control characters are not allowed in XML 1.0.
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n') out += c;
    }
  }
  return out;
}

struct Frame {
  double min_x, max_y;
  double x(double v) const { return (v - min_x) * scale; }
  double y(double v) const { return (max_y - v) * scale; }  // SVG's y grows downwards
};

std::string points(const Frame& f, const std::vector<Point2>& pts) {
  std::string out;
  for (const auto& p : pts) out += fmt::format("{}{:.1f},{:.1f}", out.empty() ? "" : " ", f.x(p.x), f.y(p.y));
  return out;
}

const char* step_colour(const std::string& status) {
  if (status == "infeasible") return "#d62728";
  if (status == "unknown") return "#ff7f0e";
  return "#1f77b4";
}

}  // namespace

std::string render_scene_svg(const domain::Scene& scene, const SceneDrawing& drawing) {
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
  for (const auto& o : scene.objects) grow(o.position);
  grow(scene.robot.start.point());
  if (min_x > max_x) min_x = min_y = 0, max_x = max_y = 1;
  const double margin = 0.5;
  min_x -= margin;
  min_y -= margin;
  max_x += margin;
  max_y += margin + 0.3;  // room for the title
  Frame f{min_x, max_y};
  const double width = (max_x - min_x) * scale, height = (max_y - min_y) * scale;

  std::string out;
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" viewBox=\"0 0 {:.0f} {:.0f}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n",
      width, height, width, height);
  out += fmt::format("<title>{}</title>\n", escape(drawing.title.empty() ? scene.name : drawing.title));
  out += fmt::format("<rect class=\"background\" x=\"0\" y=\"0\" width=\"{:.0f}\" height=\"{:.0f}\" fill=\"#555\"/>\n",
                     width, height);
  out += "<g id=\"rooms\">\n";
  for (const auto& r : scene.rooms) {
    out += fmt::format("<polygon class=\"room\" data-name=\"{}\" points=\"{}\" fill=\"#fafaf5\" stroke=\"#333\"/>\n",
                       escape(r.name), points(f, r.polygon));
    Point2 c{0, 0};
    for (const auto& p : r.polygon) c = {c.x + p.x / r.polygon.size(), c.y + p.y / r.polygon.size()};
    out += fmt::format(
        "<text class=\"room-label\" x=\"{:.1f}\" y=\"{:.1f}\" fill=\"#999\" font-size=\"16\" "
        "text-anchor=\"middle\">{}</text>\n",
        f.x(c.x), f.y(c.y), escape(r.name));
  }
  out += "</g>\n<g id=\"doors\">\n";
  for (std::size_t i = 0; i < scene.doors.size(); ++i) {
    const auto& d = scene.doors[i];
    bool open = i < drawing.door_open.size() && drawing.door_open[i];
    out += fmt::format(
        "<polygon class=\"door {}\" data-name=\"{}\" points=\"{}\" fill=\"{}\" stroke=\"#8c564b\" "
        "stroke-dasharray=\"{}\"/>\n",
        open ? "open" : "closed", escape(d.name), points(f, d.polygon), open ? "#fafaf5" : "#8c564b",
        open ? "4 3" : "none");
  }
  out += "</g>\n<g id=\"obstacles\">\n";
  for (const auto& o : scene.obstacles) {
    out += fmt::format(
        "<polygon class=\"obstacle\" data-name=\"{}\" points=\"{}\" fill=\"{}\" stroke=\"#333\"><title>{}</title>"
        "</polygon>\n",
        escape(o.name), points(f, o.polygon), o.blocks_base ? "#bbb" : "#ddd", escape(o.name));
  }
  out += "</g>\n<g id=\"objects\">\n";
  for (const auto& o : scene.objects) {
    out += fmt::format(
        "<circle class=\"object\" data-name=\"{}\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"5\" fill=\"#2ca02c\"/>\n",
        escape(o.name), f.x(o.position.x), f.y(o.position.y));
    out += fmt::format("<text class=\"object-label\" x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n", f.x(o.position.x) + 7,
                       f.y(o.position.y) - 4, escape(o.name));
    if (o.has_interaction) {
      const auto& p = o.interaction;
      out += fmt::format(
          "<line class=\"interaction\" x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#2ca02c\" "
          "stroke-dasharray=\"2 2\"/>\n",
          f.x(p.x), f.y(p.y), f.x(p.x + 0.2 * std::cos(p.theta)), f.y(p.y + 0.2 * std::sin(p.theta)));
    }
  }
  out += "</g>\n<g id=\"robot\">\n";
  const auto& robot = scene.robot;
  const auto& s = robot.start;
  if (robot.shape == domain::RobotModel::Shape::Circle) {
    out += fmt::format(
        "<circle class=\"robot\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\" fill=\"none\" "
        "stroke=\"#9467bd\" stroke-width=\"2\"/>\n",
        f.x(s.x), f.y(s.y), robot.radius * scale);
  } else {
    std::vector<Point2> moved;
    for (const auto& q : robot.footprint)
      moved.push_back({s.x + std::cos(s.theta) * q.x - std::sin(s.theta) * q.y,
                       s.y + std::sin(s.theta) * q.x + std::cos(s.theta) * q.y});
    out += fmt::format("<polygon class=\"robot\" points=\"{}\" fill=\"none\" stroke=\"#9467bd\" stroke-width=\"2\"/>\n",
                       points(f, moved));
  }
  if (robot.has_arm) {
    out += fmt::format(
        "<polyline class=\"arm-rest\" points=\"{}\" fill=\"none\" stroke=\"#9467bd\" stroke-width=\"3\"/>\n",
        points(f, domain::arm_points(robot.arm, s, robot.arm.rest)));
  }
  out += "</g>\n<g id=\"steps\">\n";
  for (const auto& step : drawing.steps) {
    const char* colour = step_colour(step.status);
    out += fmt::format("<g class=\"step {}\" data-step=\"{}\"><title>{}. {} ({})</title>\n", escape(step.status),
                       step.number, step.number, escape(step.label), escape(step.status));
    Point2 anchor{0, 0};
    bool has_anchor = false;
    if (step.base_path.size() >= 2) {
      out +=
          fmt::format("<polyline class=\"base-path\" points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\"/>\n",
                      points(f, step.base_path), colour);
      anchor = step.base_path.back();
      has_anchor = true;
    }
    for (std::size_t k = 0; k < step.arm_poses.size(); ++k) {
      bool last = k + 1 == step.arm_poses.size();
      out += fmt::format(
          "<polyline class=\"arm-pose\" points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\" "
          "stroke-opacity=\"{}\"/>\n",
          points(f, step.arm_poses[k]), colour, last ? 3 : 1, last ? "1" : "0.35");
      if (last && !step.arm_poses[k].empty()) {
        anchor = step.arm_poses[k].back();
        has_anchor = true;
      }
    }
    if (has_anchor) {
      out += fmt::format(
          "<circle class=\"step-marker\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"8\" fill=\"{}\"/>"
          "<text class=\"step-number\" x=\"{:.1f}\" y=\"{:.1f}\" fill=\"white\" font-size=\"10\" "
          "text-anchor=\"middle\">{}</text>\n",
          f.x(anchor.x), f.y(anchor.y), colour, f.x(anchor.x), f.y(anchor.y) + 3.5, step.number);
    }
    out += "</g>\n";
  }
  out += "</g>\n";
  out += fmt::format("<text class=\"title\" x=\"10\" y=\"20\" fill=\"white\" font-size=\"14\">{}</text>\n",
                     escape(drawing.title.empty() ? scene.name : drawing.title));
  out += "</svg>\n";
  return out;
}

}  // namespace t2r::translators
