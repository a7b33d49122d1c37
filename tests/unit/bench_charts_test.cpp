// Charts: every chart says what it shows (title, caption with suite, backend and n), keeps 18 methods apart in its
// legend and bars, draws a zero visibly and labels bars when there are few.
#include <catch2/catch.hpp>

#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "t2r/bench/charts.hpp"
#include "t2r/bench/metrics.hpp"
#include "t2r/bench/record.hpp"

namespace {

using t2r::bench::EpisodeRecord;

const std::vector<std::string> k_eighteen = {"text2reaction",
                                             "no-problem",
                                             "no-constraint",
                                             "no-demos",
                                             "one-step",
                                             "answer-only",
                                             "no-consequence",
                                             "no-adjust",
                                             "no-cause-consequence",
                                             "ours-no-online",
                                             "ours-err-offline",
                                             "innermono",
                                             "progprompt",
                                             "cape",
                                             "tot",
                                             "strips",
                                             "strips-full",
                                             "learned"};

const char* k_oracle = "oracle (symbolic: A* with LM-cut writing the requested format)";

// Two episodes per method (one obstructive, one facilitative), in two task groups; `cape` fails both.
std::vector<EpisodeRecord> records(const std::vector<std::string>& methods) {
  std::vector<EpisodeRecord> out;
  for (const auto& m : methods) {
    for (int k = 0; k < 2; ++k) {
      EpisodeRecord r;
      r.method = m;
      r.variant = k ? "place1.r1" : "walk.r1";
      r.group = k ? "Place1" : "Walk-Place";
      r.type = k ? "facilitative" : "obstructive";
      r.seen = k == 0;
      r.success = m != "cape";
      r.executable = r.success;
      r.actions = 5;
      r.l_gt = 5;
      out.push_back(r);
    }
  }
  return out;
}

t2r::bench::ChartOptions options() { return {"alfred20", k_oracle, 0}; }

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Every element named `tag` with class `cls`: its attributes as a map.
std::vector<std::map<std::string, std::string>> elements(const std::string& svg, const std::string& tag,
                                                         const std::string& cls) {
  std::vector<std::map<std::string, std::string>> out;
  const std::regex element("<" + tag + "\\s([^>]*)>"), attr("([a-z-]+)=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), element); it != std::sregex_iterator(); ++it) {
    std::map<std::string, std::string> a;
    const std::string inside = (*it)[1];
    for (auto jt = std::sregex_iterator(inside.begin(), inside.end(), attr); jt != std::sregex_iterator(); ++jt)
      a[(*jt)[1]] = (*jt)[2];
    if (a["class"] == cls) out.push_back(a);
  }
  return out;
}

// Tags nest and close.
bool well_formed(const std::string& svg) {
  std::vector<std::string> open;
  const std::regex tag("<(/?)([a-zA-Z]+)[^>]*?(/?)>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), tag); it != std::sregex_iterator(); ++it) {
    if ((*it)[3] == "/") continue;
    if ((*it)[1] == "/") {
      if (open.empty() || open.back() != (*it)[2]) return false;
      open.pop_back();
    } else {
      open.push_back((*it)[2]);
    }
  }
  return open.empty();
}

}  // namespace

TEST_CASE("an 18-method chart has a title, a caption, a legend and a distinct fill for every method",
          "[bench][charts]") {
  auto m = t2r::bench::compute_metrics(records(k_eighteen), k_eighteen);
  const std::string svg = t2r::bench::render_bar_chart_svg(m, "SR", options());
  INFO(svg);
  CHECK(well_formed(svg));
  CHECK(svg.find("<title>Success rate (SR) per interference type (Table I)</title>") != std::string::npos);
  CHECK(svg.find("class=\"chart-title\"") != std::string::npos);
  const std::string caption =
      std::string("Suite alfred20 \u00b7 LLM backend: ") + k_oracle + " \u00b7 n = 2 episodes per method (1 per type)";
  CHECK(svg.find("<desc>" + caption + "</desc>") != std::string::npos);

  // The legend names every method once, each with its own fill; the bars use the legend's fills.
  auto swatches = elements(svg, "rect", "swatch");
  REQUIRE(swatches.size() == 18);
  std::set<std::string> fills;
  for (const auto& s : swatches) fills.insert(s.at("fill"));
  CHECK(fills.size() == 18);
  CHECK(count(svg, "class=\"legend-label\"") == 18);
  for (const auto& name : k_eighteen) CHECK(svg.find(">" + name + "</text>") != std::string::npos);
  auto bars = elements(svg, "rect", "bar-rect");
  REQUIRE(bars.size() == 36);  // 18 methods x 2 interference types
  for (std::size_t i = 0; i < bars.size(); ++i) CHECK(bars[i].at("fill") == swatches[i % 18].at("fill"));

  // cape's zero is a thin bar with a label; 36 bars are too many to label the others.
  CHECK(count(svg, "<g class=\"bar zero\" data-series=\"cape\"") == 2);
  for (const auto& b : bars) CHECK(std::stod(b.at("height")) >= 2.0);
  CHECK(count(svg, ">0.00</text>") == 2 + 1);  // cape's two zeros and the axis' tick
  CHECK(count(svg, ">1.00</text>") == 1);      // the tick only
}

TEST_CASE("the palette keeps 20 methods apart and text2reaction's ablations in one hue family", "[bench][charts]") {
  auto names = k_eighteen;
  names.push_back("my-method");
  names.push_back("another");
  auto styles = t2r::bench::method_styles(names);
  REQUIRE(styles.size() == 20);
  std::set<std::pair<std::string, bool>> looks;
  std::set<std::string> fills;
  for (const auto& s : styles) {
    looks.insert({s.fill, s.hatched});
    fills.insert(s.fill);
    CHECK(s.stroke != s.fill);
  }
  CHECK(fills.size() == 20);
  // The ablations are blues (b the largest channel), one lighter than the other; hatching alternates.
  for (std::size_t i = 0; i < 9; ++i) {
    const auto& f = styles[i].fill;
    int r = std::stoi(f.substr(1, 2), nullptr, 16), g = std::stoi(f.substr(3, 2), nullptr, 16),
        b = std::stoi(f.substr(5, 2), nullptr, 16);
    CHECK(b > r);
    CHECK(b > g);
    CHECK(styles[i].hatched == (i % 2 == 1));
  }
}

TEST_CASE("few bars carry their values; an empty cell says n/a; an incomplete run says so", "[bench][charts]") {
  std::vector<std::string> methods = {"text2reaction", "cape"};
  auto rs = records(methods);
  rs.pop_back();  // cape has no facilitative episode
  auto m = t2r::bench::compute_metrics(rs, methods);
  auto o = options();
  o.expected_episodes = 4;
  const std::string svg = t2r::bench::render_bar_chart_svg(m, "SPL", o);
  INFO(svg);
  CHECK(well_formed(svg));
  CHECK(svg.find("<title>Success weighted by path length (SPL) per interference type (Table I)</title>") !=
        std::string::npos);
  CHECK(svg.find("INCOMPLETE: 3 of 4 episodes") != std::string::npos);
  CHECK(svg.find("n = 1\u20132 episodes per method") != std::string::npos);
  CHECK(count(svg, "class=\"value\"") == 3);  // 1.00, 1.00 and cape's 0.00
  CHECK(count(svg, "class=\"value missing\"") == 1);
  CHECK(svg.find(">n/a</text>") != std::string::npos);
  // No LLM: the caption says so instead of naming a backend.
  o.backend_label = "none";
  CHECK(t2r::bench::render_bar_chart_svg(m, "SR", o).find("no LLM backend (planners only)") != std::string::npos);
}

TEST_CASE("the Table IV chart counts successful rounds per task, the Table III chart SSR and USR", "[bench][charts]") {
  std::vector<std::string> methods = {"text2reaction", "cape", "strips"};
  auto rs = records(methods);
  for (auto& r : rs)
    if (r.method == "strips" && r.group == "Place1") r.success = false;
  auto m = t2r::bench::compute_metrics(rs, methods);
  auto o = options();
  o.suite = "realworld";

  const std::string per_task = t2r::bench::render_per_task_chart_svg(m, o);
  INFO(per_task);
  CHECK(well_formed(per_task));
  CHECK(per_task.find("<title>Successful rounds per task (Table IV)</title>") != std::string::npos);
  CHECK(per_task.find("Suite realworld") != std::string::npos);
  CHECK(per_task.find("n = 1 rounds per task and method") != std::string::npos);
  CHECK(per_task.find("class=\"group-label\"") != std::string::npos);
  CHECK(per_task.find(">Place1</text>") != std::string::npos);
  CHECK(per_task.find(">Walk-Place</text>") != std::string::npos);
  CHECK(per_task.find("data-series=\"strips\" data-group=\"Place1\" data-value=\"0\"") != std::string::npos);
  CHECK(per_task.find("data-series=\"strips\" data-group=\"Walk-Place\" data-value=\"1\"") != std::string::npos);
  CHECK(count(per_task, "class=\"value\"") == 6);
  CHECK(count(per_task, "class=\"swatch\"") == 3);

  const std::string su = t2r::bench::render_seen_unseen_chart_svg(m, o);
  INFO(su);
  CHECK(well_formed(su));
  CHECK(su.find("<title>Success rates on seen and unseen tasks, SSR and USR (Table III)</title>") != std::string::npos);
  CHECK(su.find(">SSR (seen)</text>") != std::string::npos);
  CHECK(su.find(">USR (unseen)</text>") != std::string::npos);
  CHECK(su.find("n = 1 seen + 1 unseen episodes per method") != std::string::npos);
  CHECK(su.find("data-series=\"cape\" data-group=\"SSR\" data-value=\"0.00\"") != std::string::npos);
  CHECK(su.find("data-series=\"strips\" data-group=\"USR\" data-value=\"0.00\"") != std::string::npos);
  CHECK(su.find("data-series=\"strips\" data-group=\"SSR\" data-value=\"1.00\"") != std::string::npos);
  CHECK(count(su, "class=\"bar zero\"") == 3);
}

TEST_CASE("render_charts writes the charts the suite's tables call for", "[bench][charts]") {
  using t2r::bench::TableKind;
  auto m = t2r::bench::compute_metrics(records({"strips"}), {"strips"});
  auto files = [&](std::vector<TableKind> tables) {
    std::vector<std::string> out;
    for (const auto& c : t2r::bench::render_charts(m, tables, options())) out.push_back(c.file);
    return out;
  };
  CHECK(files({TableKind::ByType}) == std::vector<std::string>{"sr.svg", "spl.svg"});
  CHECK(files({TableKind::PerTask, TableKind::ByType}) ==
        std::vector<std::string>{"sr.svg", "spl.svg", "per_task.svg"});
  CHECK(files({TableKind::SeenUnseen}) == std::vector<std::string>{"sr.svg", "spl.svg", "seen_unseen.svg"});
}
