// Charts of a benchmark run as standalone SVG documents: SR and SPL per interference type (Table I), successful
// rounds per real-world task (Table IV), seen and unseen success rates (Table III).
//
// Overview: a chart pasted into a slide must still say what it shows, so every chart has a title and a caption naming
// the suite, the LLM backend (with its model, or `oracle+mistakes(...)`) and n, the episodes behind each bar. Methods
// keep their colour in every chart of a run: text2reaction and its eight Re-planning Prompt ablations are one blue
// family in lightness steps (every other one hatched), the planners without an LLM are greys, every other method or
// family gets a hue of its own; up to 20 methods stay distinct. A zero is a thin bar labelled "0.00", a cell without
// episodes is labelled "n/a", and bars carry their values when there are few of them (kMaxLabelledBars).
//
//   ChartOptions co{"alfred20", "oracle (symbolic ...)", 0};
//   for (const auto& c : render_charts(metrics, suite.tables, co)) write(dir / "charts" / c.file, c.svg);
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "t2r/bench/metrics.hpp"
#include "t2r/bench/suite.hpp"

namespace t2r::bench {

struct ChartOptions {
  std::string suite;                  // "alfred20"
  std::string backend_label;          // the run's LLM backend; "none" or "" without LLM methods
  std::size_t expected_episodes = 0;  // all methods together; 0: unknown, else the caption marks an incomplete run
};

// Bars with value labels when a chart has at most this many.
inline constexpr std::size_t kMaxLabelledBars = 24;

struct MethodStyle {
  std::string fill;    // "#rrggbb", distinct for every method of a palette
  std::string stroke;  // a darker shade of the fill: light bars and zero bars stay visible
  bool hatched = false;
};
// One style per method, in the given order (see the overview for the families).
std::vector<MethodStyle> method_styles(const std::vector<std::string>& methods);

// metric: "SR" or "SPL". Grouped bars: one group per interference type, one bar per method (Table I).
std::string render_bar_chart_svg(const Metrics& m, const std::string& metric, const ChartOptions& o = {});
// Successful rounds per task group (MethodMetrics::by_group), one bar per method (Table IV).
std::string render_per_task_chart_svg(const Metrics& m, const ChartOptions& o = {});
// SSR and USR per method, one row per method (Table III's ablation study).
std::string render_seen_unseen_chart_svg(const Metrics& m, const ChartOptions& o = {});

struct ChartFile {
  std::string file;  // "sr.svg"
  std::string svg;
};
// The charts a suite's tables call for: sr.svg and spl.svg always, per_task.svg with the per-task table,
// seen_unseen.svg with the seen/unseen table.
std::vector<ChartFile> render_charts(const Metrics& m, const std::vector<TableKind>& tables, const ChartOptions& o);

}  // namespace t2r::bench
