// Reports: the markdown tables, CSV, JSON, SVG charts and HTML episode pages render and are well-formed.
#include <unistd.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "t2r/bench/metrics.hpp"
#include "t2r/bench/record.hpp"
#include "t2r/bench/report.hpp"

namespace {

using t2r::bench::EpisodeRecord;

// Checks that tags nest and close (a small XML well-formedness check: the SVG and our XHTML-style HTML).
std::string xml_problem(const std::string& text) {
  std::vector<std::string> open;
  std::size_t i = 0;
  while ((i = text.find('<', i)) != std::string::npos) {
    auto end = text.find('>', i);
    if (end == std::string::npos) return "unterminated tag at " + std::to_string(i);
    std::string tag = text.substr(i + 1, end - i - 1);
    i = end + 1;
    if (tag.empty()) return "empty tag";
    if (tag[0] == '!' || tag[0] == '?') continue;  // doctype, comments, declarations
    if (tag.back() == '/') continue;               // self-closing
    if (tag[0] == '/') {
      std::string name = tag.substr(1);
      if (open.empty() || open.back() != name)
        return "</" + name + "> closes <" + (open.empty() ? std::string("nothing") : open.back()) + ">";
      open.pop_back();
      continue;
    }
    open.push_back(tag.substr(0, tag.find_first_of(" \t\n")));
  }
  if (!open.empty()) return "<" + open.back() + "> is never closed";
  // Text outside tags must not hold a raw '&' that starts no entity.
  for (std::size_t a = text.find('&'); a != std::string::npos; a = text.find('&', a + 1)) {
    auto semi = text.find(';', a);
    if (semi == std::string::npos || semi - a > 8) return "raw & at " + std::to_string(a);
  }
  return "";
}

std::vector<EpisodeRecord> sample_records() {
  EpisodeRecord a;
  a.variant = "wash_lettuce.obstructive";
  a.group = "wash_lettuce";
  a.directive = "Put washed lettuce in the refrigerator.";
  a.type = "obstructive";
  a.method = "strips";
  a.backend = "symbolic";
  a.example = true;
  a.interferences = {"make_lettuce_dirty_again"};
  a.success = true;
  a.actions = 16;
  a.l_gt = 16;
  a.base_length = 11;
  a.changes = {
      {"make_lettuce_dirty_again", "Someone made the lettuce dirty again.", "obstructive", "obstructive", 9, false}};
  a.plans = {{0, "start", {"GoTo(Fridge)", "Open(Fridge)", "Put(Lettuce, Fridge)"}, {}},
             {2, "change: make_lettuce_dirty_again", {"GoTo(SinkBasin)", "Put(Lettuce, Fridge)"}, {}}};
  a.trace = {{"plan", 0, "start", true, {}, {{"off-planner", "P & C < D", "a \"reply\""}}},
             {"step", 0, "GoTo(Fridge)", true, {}, {}},
             {"change", 2, "Someone made the lettuce dirty again.", true, {"dirty(Lettuce)"}, {}},
             {"step", 2, "Put(Lettuce, Fridge)", false, {"near(Fridge)"}, {}},
             {"end", 3, "goal reached", true, {}, {}}};
  EpisodeRecord b = a;
  b.method = "learned";
  b.success = false;
  b.executable = false;
  b.actions = 5;
  b.changes[0].engine_label = "facilitative";
  EpisodeRecord c = a;
  c.variant = "wash_lettuce.none-impactful";
  c.type = "none-impactful";
  c.seen = true;
  c.actions = 11;
  c.l_gt = 11;
  return {a, b, c};
}

t2r::bench::ReportOptions options() {
  t2r::bench::ReportOptions o;
  o.suite = "alfred20";
  o.tables = {t2r::bench::TableKind::ByType, t2r::bench::TableKind::Examples, t2r::bench::TableKind::SeenUnseen,
              t2r::bench::TableKind::PerTask};
  o.methods = {"strips", "learned"};
  o.backend_label = "oracle";
  o.expected_episodes = 4;
  return o;
}

}  // namespace

TEST_CASE("report.md has the paper-shaped tables with method rows", "[bench][report]") {
  auto rs = sample_records();
  auto m = t2r::bench::compute_metrics(rs, {"strips", "learned"});
  auto md = t2r::bench::render_markdown(m, rs, options());
  CHECK(md.find("# Benchmark report: alfred20") != std::string::npos);
  CHECK(md.find("- episodes: 3 of 4 (INCOMPLETE") != std::string::npos);
  CHECK(md.find("## Table I: executability, success and SPL per interference type\n\n| Method | None-Impactful ER | "
                "None-Impactful SR | None-Impactful SPL | Obstructive ER | Obstructive SR | Obstructive SPL |") !=
        std::string::npos);
  CHECK(md.find("| strips | 1.00 | 1.00 | 1.00 | 1.00 | 1.00 | 1.00 |") != std::string::npos);
  CHECK(md.find("| learned | - | - | - | 0.00 | 0.00 | 0.00 |") != std::string::npos);
  CHECK(md.find("| Put washed lettuce in the refrigerator. | 11 | make_lettuce_dirty_again | +5 | 16 ✓ | 5 ✗ |") !=
        std::string::npos);
  CHECK(md.find("| strips | 1.000 | 1.000 | 1 | 1 |") != std::string::npos);
  CHECK(md.find("| strips | 2/2 |") != std::string::npos);
  CHECK(md.find("| learned | 0/1 |") != std::string::npos);
  CHECK(md.find("- `wash_lettuce.obstructive` / `make_lettuce_dirty_again`: suite says obstructive, engine says "
                "facilitative (with `learned`'s plan)") != std::string::npos);
  CHECK(md.find("[wash_lettuce.obstructive](episodes/strips/wash_lettuce.obstructive.html)") != std::string::npos);
}

TEST_CASE("results.csv and results.json carry every episode", "[bench][report]") {
  auto rs = sample_records();
  auto csv = t2r::bench::render_results_csv(rs);
  std::istringstream in(csv);
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  REQUIRE(lines.size() == 4);
  CHECK(lines[0].rfind("variant,group,type,seen,method,success,executable,L,L_gt,", 0) == 0);
  CHECK(lines[1].rfind("wash_lettuce.obstructive,wash_lettuce,obstructive,0,strips,1,1,16,16,11,1.0000,", 0) == 0);
  auto m = t2r::bench::compute_metrics(rs, {"strips", "learned"});
  auto j = nlohmann::json::parse(t2r::bench::render_results_json(m, rs, options()));
  CHECK(j["complete"] == false);
  CHECK(j["methods"][0]["method"] == "strips");
  CHECK(j["methods"][0]["by_type"]["obstructive"]["spl"] == 1.0);
  CHECK(j["methods"][1]["classification"]["accuracy"] == 0.0);
  CHECK(j["episodes_list"].size() == 3);
}

// The SVG charts are checked in bench_charts_test.cpp.
TEST_CASE("HTML episode pages are well-formed", "[bench][report]") {
  auto rs = sample_records();
  auto html = t2r::bench::render_episode_html(rs[0]);
  INFO(html);
  CHECK(xml_problem(html) == "");
  CHECK(html.find("<h3>P1 after 2 actions: change: make_lettuce_dirty_again</h3>") != std::string::npos);
  // P0 minus the two executed steps is [Put(Lettuce, Fridge)]; P1 adds the way to the sink before it.
  CHECK(html.find("<div> <span class=\"a add\">GoTo(SinkBasin)</span> <span class=\"a keep\">Put(Lettuce, "
                  "Fridge)</span></div>") != std::string::npos);
  CHECK(html.find("<pre>P &amp; C &lt; D</pre><pre>a &quot;reply&quot;</pre>") != std::string::npos);
  CHECK(html.find("<span class=\"a fail\">Put(Lettuce, Fridge)</span> near(Fridge);") != std::string::npos);
}

TEST_CASE("write_report puts every file in place", "[bench][report]") {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("t2r_bench_report_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  auto files = t2r::bench::write_report(sample_records(), options(), dir.string());
  REQUIRE(files.ok());
  CHECK(fs::exists(dir / "results.json"));
  CHECK(fs::exists(dir / "results.csv"));
  CHECK(fs::exists(dir / "report.md"));
  CHECK(fs::exists(dir / "charts" / "sr.svg"));
  CHECK(fs::exists(dir / "charts" / "spl.svg"));
  CHECK(fs::exists(dir / "charts" / "per_task.svg"));     // the suite has Table IV ...
  CHECK(fs::exists(dir / "charts" / "seen_unseen.svg"));  // ... and Table III
  CHECK(files->charts.size() == 4);
  CHECK(fs::exists(dir / "episodes" / "learned" / "wash_lettuce.obstructive.html"));
  CHECK(files->episode_pages.size() == 3);
  fs::remove_all(dir);
}

TEST_CASE("journal lines round-trip, and damaged lines are rejected", "[bench][report]") {
  auto rs = sample_records();
  auto line = t2r::bench::to_json_line(rs[0]);
  CHECK(line.find('\n') == std::string::npos);
  auto back = t2r::bench::record_from_json_line(line);
  REQUIRE(back.has_value());
  CHECK(t2r::bench::same_outcome(*back, rs[0]));
  CHECK(back->trace[0].exchanges[0].prompt == "P & C < D");
  CHECK_FALSE(t2r::bench::record_from_json_line(line.substr(0, line.size() / 2)).has_value());
  CHECK_FALSE(t2r::bench::record_from_json_line("{\"variant\": 3}").has_value());
  auto slower = rs[0];
  slower.seconds = 99;
  CHECK(t2r::bench::same_outcome(slower, rs[0]));
  auto other = rs[0];
  other.actions = 17;
  CHECK_FALSE(t2r::bench::same_outcome(other, rs[0]));
}
