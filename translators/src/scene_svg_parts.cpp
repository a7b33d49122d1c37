#include "scene_svg_parts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace t2r::translators::scene_svg {

double text_width(const std::string& s, double font_size) {
  std::size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return 0.62 * font_size * static_cast<double>(n);
}

Box LabelPlacer::place(double ax, double ay, double w, double h, bool on_anchor) {
  std::vector<Box> candidates;
  if (on_anchor) candidates.push_back({ax - w / 2, ay - h / 2, w, h});
  // Right, left, above, below, then the corners; each ring a little farther out.
  for (double d : {6.0, 16.0, 30.0, 48.0, 70.0, 96.0, 130.0}) {
    const double gap = on_anchor ? d + 4 : d;
    candidates.push_back({ax + gap, ay - h / 2, w, h});
    candidates.push_back({ax - gap - w, ay - h / 2, w, h});
    candidates.push_back({ax - w / 2, ay - gap - h, w, h});
    candidates.push_back({ax - w / 2, ay + gap, w, h});
    candidates.push_back({ax + gap, ay - gap - h, w, h});
    candidates.push_back({ax - gap - w, ay - gap - h, w, h});
    candidates.push_back({ax + gap, ay + gap, w, h});
    candidates.push_back({ax - gap - w, ay + gap, w, h});
  }
  auto inside = [&](const Box& b) {
    return b.x >= m_bounds.x && b.y >= m_bounds.y && b.x + b.w <= m_bounds.x + m_bounds.w &&
           b.y + b.h <= m_bounds.y + m_bounds.h;
  };
  const Box* best = nullptr;
  double best_cover = std::numeric_limits<double>::max();
  for (const auto& c : candidates) {
    if (!inside(c)) continue;
    double cover = 0;
    for (const auto& t : m_taken) {
      if (!c.overlaps(t)) continue;
      cover +=
          (std::min(c.x + c.w, t.x + t.w) - std::max(c.x, t.x)) * (std::min(c.y + c.h, t.y + t.h) - std::max(c.y, t.y));
    }
    if (cover == 0) {
      best = &c;
      break;
    }
    if (cover < best_cover) best_cover = cover, best = &c;
  }
  Box out = best ? *best : candidates.front();
  m_taken.push_back(out);
  return out;
}

const char* status_colour(const std::string& status) {
  if (status == "infeasible") return "#d62728";
  if (status == "unknown") return "#e08a00";
  if (status == "feasible") return "#1f77b4";
  return "#7f7f7f";  // no motion, not applicable
}

bool opens_during(const SceneDrawing& drawing, std::size_t door) {
  if (door < drawing.door_open.size() && drawing.door_open[door]) return true;
  if (door >= drawing.door_changes.size()) return false;
  const auto& changes = drawing.door_changes[door];
  return std::any_of(changes.begin(), changes.end(), [](const DoorChange& c) { return c.open; });
}

std::vector<std::string> wrap(const std::string& text, double width, double font, const std::string& separator) {
  std::vector<std::string> pieces;
  for (std::size_t at = 0; at < text.size();) {
    auto next = text.find(separator, at);
    next = next == std::string::npos ? text.size() : next + separator.size();
    pieces.push_back(text.substr(at, next - at));
    at = next;
  }
  std::vector<std::string> lines;
  std::string line;
  for (const auto& p : pieces) {
    if (!line.empty() && text_width(line + p, font) > width) {
      lines.push_back(line.substr(0, line.find_last_not_of(' ') + 1));
      line.clear();
    }
    line += p;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

namespace {

// One line on how the steps fared: "5 steps: 3 feasible, 1 without motion, step 4 infeasible".
std::string summary(const SceneDrawing& d) {
  if (d.steps.empty()) return "";
  std::size_t feasible = 0, none = 0;
  std::vector<std::string> bad;
  for (const auto& s : d.steps) {
    if (s.status == "feasible")
      ++feasible;
    else if (s.status == "no motion")
      ++none;
    else
      bad.push_back(fmt::format("step {} {}", s.number, s.status));
  }
  std::string out = fmt::format("{} step{}: {} feasible", d.steps.size(), d.steps.size() == 1 ? "" : "s", feasible);
  if (none) out += fmt::format(", {} without motion", none);
  for (const auto& b : bad) out += ", " + b;
  return out;
}

}  // namespace

std::string render_header(const std::string& title, const SceneDrawing& drawing, double x, double width,
                          double& height) {
  std::string header;
  double header_y = 28;
  for (const auto& line : wrap(title, width, 18, " \u00b7 ")) {
    header += fmt::format("<text class=\"title\" x=\"{}\" y=\"{}\" font-size=\"18\" font-weight=\"bold\">{}</text>\n",
                          x, header_y, xml_escape(line));
    header_y += 24;
  }
  for (const auto& line : wrap(drawing.subtitle, width, 13, " ")) {
    header += fmt::format("<text class=\"subtitle\" x=\"{}\" y=\"{}\" font-size=\"13\" fill=\"#333\">{}</text>\n", x,
                          header_y - 2, xml_escape(line));
    header_y += 18;
  }
  const std::string sum = summary(drawing);
  if (!sum.empty()) {
    header += fmt::format("<text class=\"summary\" x=\"{}\" y=\"{}\" font-size=\"13\" fill=\"#555\">{}</text>\n", x,
                          header_y - 2, xml_escape(sum));
    header_y += 18;
  }
  height = std::ceil(header_y - 6);
  return header;
}

namespace {

struct LegendItem {
  std::string symbol;  // SVG drawn in a 28 x 14 box at (0, 0)
  std::string text;
};

std::vector<LegendItem> legend_items(const domain::Scene& scene, const SceneDrawing& drawing) {
  auto any_step = [&](auto pred) { return std::any_of(drawing.steps.begin(), drawing.steps.end(), pred); };
  std::vector<LegendItem> items;
  items.push_back({"<rect width=\"28\" height=\"14\" fill=\"#fafaf5\" stroke=\"#333\"/>", "room"});
  if (std::any_of(scene.obstacles.begin(), scene.obstacles.end(), [](const auto& o) { return o.blocks_base; }))
    items.push_back(
        {"<rect width=\"28\" height=\"14\" fill=\"#bbb\" stroke=\"#333\"/>", "furniture (blocks the base)"});
  if (std::any_of(scene.obstacles.begin(), scene.obstacles.end(), [](const auto& o) { return !o.blocks_base; }))
    items.push_back({"<rect width=\"28\" height=\"14\" fill=\"#ddd\" stroke=\"#333\"/>", "obstacle for the arm only"});
  if (!scene.doors.empty()) {
    items.push_back({"<rect x=\"8\" width=\"12\" height=\"14\" fill=\"#8c564b\" stroke=\"#5a3328\"/>", "door, closed"});
    items.push_back(
        {"<rect x=\"8\" width=\"12\" height=\"14\" fill=\"none\" stroke=\"#8c564b\" "
         "stroke-dasharray=\"3 2\"/>",
         "door, open"});
    bool swings = false;
    for (std::size_t i = 0; i < scene.doors.size(); ++i) swings = swings || opens_during(drawing, i);
    if (swings)
      items.push_back(
          {"<line x1=\"4\" y1=\"1\" x2=\"24\" y2=\"1\" stroke=\"#8c564b\" stroke-width=\"3\"/><path "
           "d=\"M4,14 A20,13 0 0 0 24,1\" fill=\"none\" stroke=\"#8c564b\" stroke-dasharray=\"3 3\"/>",
           "door swung open (while the plan has it open)"});
  }
  items.push_back({"<circle cx=\"14\" cy=\"7\" r=\"5\" fill=\"#2ca02c\"/>", "object"});
  bool poses = false, reach = false;
  for (const auto& o : scene.objects)
    for (const auto& ip : o.interactions) poses = true, reach = reach || ip.reach.has_value();
  if (poses)
    items.push_back({"<line x1=\"4\" y1=\"7\" x2=\"24\" y2=\"7\" stroke=\"#2ca02c\" stroke-dasharray=\"2 2\"/>",
                     "where the base stands to act on an object"});
  if (reach)
    items.push_back({"<circle cx=\"14\" cy=\"7\" r=\"3\" fill=\"none\" stroke=\"#2ca02c\"/>", "where the arm reaches"});
  items.push_back({"<circle cx=\"14\" cy=\"7\" r=\"6\" fill=\"none\" stroke=\"#9467bd\" stroke-width=\"2\"/>",
                   "robot at its start, arm at rest"});
  const std::string blue = status_colour("feasible");
  if (any_step([](const auto& s) { return s.base_path.size() >= 2; }))
    items.push_back(
        {fmt::format("<line x1=\"2\" y1=\"7\" x2=\"26\" y2=\"7\" stroke=\"{}\" stroke-width=\"2.5\"/>", blue),
         "base path of a step"});
  if (any_step([](const auto& s) { return !s.arm_poses.empty(); }))
    items.push_back(
        {fmt::format("<polyline points=\"2,12 12,3 26,8\" fill=\"none\" stroke=\"{}\" stroke-width=\"3\"/>", blue),
         "arm at the end of a step (thin: where it started)"});
  items.push_back({fmt::format("<rect x=\"5\" y=\"-2\" width=\"18\" height=\"18\" rx=\"9\" fill=\"{}\"/><text x=\"14\" "
                               "y=\"11\" fill=\"#fff\" font-size=\"11\" font-weight=\"bold\" "
                               "text-anchor=\"middle\">n</text>",
                               blue),
                   "step n, where it ends"});
  for (const char* status : {"infeasible", "unknown"}) {
    if (!any_step([&](const auto& s) { return s.status == status; })) continue;
    items.push_back({fmt::format("<line x1=\"2\" y1=\"7\" x2=\"26\" y2=\"7\" stroke=\"{}\" stroke-width=\"2.5\" "
                                 "stroke-dasharray=\"6 4\"/>",
                                 status_colour(status)),
                     std::string(status) + (std::string(status) == "infeasible" ? " step: no path, robot to goal"
                                                                                : " step: no path within the budget")});
  }
  return items;
}

}  // namespace

std::string render_panel(const domain::Scene& scene, const SceneDrawing& drawing, double x, double y, double width,
                         double& height) {
  std::string out = "<g id=\"legend\" class=\"legend\">\n";
  out +=
      fmt::format("<text x=\"{:.0f}\" y=\"{:.0f}\" font-size=\"13\" font-weight=\"bold\">Legend</text>\n", x, y + 12);
  const auto items = legend_items(scene, drawing);
  double column = 0;
  for (const auto& item : items) column = std::max(column, 36 + text_width(item.text, 12) + 24);
  const std::size_t columns = std::max<std::size_t>(1, static_cast<std::size_t>(width / column));
  const std::size_t rows = (items.size() + columns - 1) / columns;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const double ix = x + static_cast<double>(i / rows) * column, iy = y + 24 + static_cast<double>(i % rows) * 22;
    out += fmt::format(
        "<g class=\"legend-item\" transform=\"translate({:.0f},{:.0f})\">{}<text x=\"36\" y=\"11\" "
        "font-size=\"12\">{}</text></g>\n",
        ix, iy, items[i].symbol, xml_escape(items[i].text));
  }
  out += "</g>\n";
  double row = y + 24 + static_cast<double>(rows) * 22 + 14;
  if (!drawing.steps.empty()) {
    out += "<g id=\"step-list\" class=\"step-list\">\n";
    out += fmt::format("<text x=\"{:.0f}\" y=\"{:.0f}\" font-size=\"13\" font-weight=\"bold\">Steps</text>\n", x,
                       row + 12);
    row += 34;
    bool after_failure = false, noted = false;
    for (const auto& s : drawing.steps) {
      const bool ok = s.status == "feasible" || s.status == "no motion";
      std::string text = s.label + ": " + s.status;
      if (!ok && !s.reason.empty()) text += " \u2014 " + s.reason;
      const auto lines = wrap(text, width - 40, 12, " ");
      const std::string num = std::to_string(s.number);
      const double bw = std::max(18.0, text_width(num, 11) + 8);
      out += fmt::format(
          "<g class=\"list-step {}\" data-step=\"{}\"><rect x=\"{:.0f}\" y=\"{:.0f}\" width=\"{:.0f}\" "
          "height=\"18\" rx=\"9\" fill=\"{}\"/><text x=\"{:.1f}\" y=\"{:.0f}\" fill=\"#fff\" "
          "font-size=\"11\" font-weight=\"bold\" text-anchor=\"middle\">{}</text>",
          xml_escape(s.status), s.number, x, row - 13, bw, status_colour(s.status), x + bw / 2, row, num);
      out += fmt::format("<text x=\"{:.0f}\" font-size=\"12\" fill=\"{}\">", x + bw + 8,
                         ok ? "#222" : status_colour(s.status));
      for (std::size_t k = 0; k < lines.size(); ++k)
        out += fmt::format("<tspan x=\"{:.0f}\" y=\"{:.0f}\">{}</tspan>", x + bw + 8, row + 16.0 * k,
                           xml_escape(lines[k]));
      out += "</text></g>\n";
      row += 16.0 * static_cast<double>(lines.size()) + 6;
      after_failure = after_failure || s.status == "infeasible" || s.status == "unknown";
      if (after_failure && &s != &drawing.steps.back() && !noted) noted = true;
    }
    if (noted) {
      out += fmt::format(
          "<text class=\"note\" x=\"{:.0f}\" y=\"{:.0f}\" font-size=\"12\" fill=\"#555\">The steps "
          "after a step without a path are checked as if it had happened (in its symbolic "
          "state).</text>\n",
          x, row + 6);
      row += 22;
    }
    out += "</g>\n";
  }
  height = row - y;
  return out;
}

}  // namespace t2r::translators::scene_svg
