// The parts of a scene picture that are not the map itself: text width estimates, the label placer
// that keeps labels apart, the header above the map, and the legend and step list drawn under it (scene_svg.cpp
// draws the map and its labels).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "t2r/domain/text.hpp"
#include "t2r/translators/scene_svg.hpp"

namespace t2r::translators::scene_svg {

using domain::xml_escape;

// An estimate of the rendered width of sans-serif text: code points times a mean advance.
double text_width(const std::string& s, double font_size);

struct Box {
  double x = 0, y = 0, w = 0, h = 0;
  bool overlaps(const Box& o) const { return x < o.x + o.w && o.x < x + w && y < o.y + o.h && o.y < y + h; }
  double cx() const { return x + w / 2; }
  double cy() const { return y + h / 2; }
};

// Places boxes so that none covers another or a blocked area: the first free position around an anchor, trying the
// anchor itself (when allowed), then eight directions at growing distances. Keeps what it placed.
class LabelPlacer {
 public:
  explicit LabelPlacer(Box bounds) : m_bounds(bounds) {}
  void block(const Box& b) { m_taken.push_back(b); }
  // The box of size w x h for an anchor; `on_anchor`: it may be centred on the anchor (a marker), otherwise it sits
  // beside it (a label of a dot). When nothing around is free, the least covered candidate.
  Box place(double ax, double ay, double w, double h, bool on_anchor);

 private:
  Box m_bounds;
  std::vector<Box> m_taken;
};

// Greedy line breaking at `separator` (kept at the end of a line) for lines of at most `width` px.
std::vector<std::string> wrap(const std::string& text, double width, double font_size, const std::string& separator);

const char* status_colour(const std::string& status);
// True when door i is open before the first step or the plan opens it.
bool opens_during(const SceneDrawing& drawing, std::size_t door);

// The title, the subtitle and a summary of the steps, from x across `width`; returns the SVG and sets `height` to
// where the map below it starts.
std::string render_header(const std::string& title, const SceneDrawing& drawing, double x, double width,
                          double& height);

// The legend and the list of steps, drawn from (x, y) across `width`; returns the SVG and sets `height`.
std::string render_panel(const domain::Scene& scene, const SceneDrawing& drawing, double x, double y, double width,
                         double& height);

}  // namespace t2r::translators::scene_svg
