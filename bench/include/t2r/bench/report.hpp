// Reports of a benchmark run: results.json, results.csv, report.md with tables shaped like the paper's Tables I-IV,
// the SVG charts of charts.hpp, and one HTML page per episode showing the plan evolving across re-planning steps with
// the diff of each step.
//
// Overview: everything is computed from episode records (record.hpp) and the metrics over them, so a report of a
// merged set of shards is the report of the unsharded run. The render_* functions return text and are what the tests
// check; write_report puts the files into a directory.
//
//   ReportOptions ro;
//   ro.suite = "alfred20";
//   ro.tables = {TableKind::ByType, TableKind::Examples};
//   ro.methods = {"text2reaction", "strips"};
//   auto files = write_report(records, ro, "results/alfred20");   // Expected<ReportFiles>
//   std::cout << files->report_md << "\n";
#pragma once

#include <string>
#include <vector>

#include "t2r/bench/charts.hpp"
#include "t2r/bench/metrics.hpp"
#include "t2r/bench/record.hpp"
#include "t2r/bench/suite.hpp"
#include "t2r/domain/diagnostic.hpp"

namespace t2r::bench {

struct ReportOptions {
  std::string suite;
  std::string description;
  std::vector<TableKind> tables = {TableKind::ByType};
  std::vector<std::string> methods;   // row order
  std::string backend_label;          // the LLM backend the run used ("none" without LLM methods)
  std::string command;                // how the run was made, printed in the report
  std::vector<std::string> notes;     // more lines for the report's header (where `learned` got its policy, ...)
  std::size_t expected_episodes = 0;  // 0: unknown; otherwise the report says when records are missing
};

std::string render_results_json(const Metrics& m, const std::vector<EpisodeRecord>& records, const ReportOptions& o);
std::string render_results_csv(const std::vector<EpisodeRecord>& records);
std::string render_markdown(const Metrics& m, const std::vector<EpisodeRecord>& records, const ReportOptions& o);
std::string render_episode_html(const EpisodeRecord& r);
// "episodes/<method>/<variant>.html", safe as a file name.
std::string episode_page_path(const EpisodeRecord& r);

struct ReportFiles {
  std::string results_json, results_csv, report_md;
  std::vector<std::string> charts, episode_pages;
};
// Writes the files into `dir` (created if needed), replacing earlier reports there. E271 on I/O failure.
domain::Expected<ReportFiles> write_report(const std::vector<EpisodeRecord>& records, const ReportOptions& o,
                                           const std::string& dir);

// A readable text account of one episode (what `t2r run` prints).
std::string render_episode_text(const EpisodeRecord& r);

}  // namespace t2r::bench
