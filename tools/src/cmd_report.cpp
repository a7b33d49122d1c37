// `t2r report DIR...`: the report of one benchmark run, or of several shards merged.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <fmt/format.h>

#include "t2r/bench/compare.hpp"
#include "t2r/bench/report.hpp"
#include "t2r/bench/runner.hpp"
#include "t2r/bench/suite.hpp"
#include "t2r/tools/command.hpp"
#include "t2r/tools/flags.hpp"
#include "t2r/tools/output.hpp"

namespace {

namespace fs = std::filesystem;
using namespace t2r;

const char* k_help =
    "usage: t2r report DIR... [--out OUT] [--force]\n"
    "       t2r report --compare RUN RUN... --out OUT [--force]\n"
    "\n"
    "Reads the journals of the directories of one `t2r bench` run (for example the shards of one run), merges them\n"
    "and writes results.json, results.csv, report.md, charts/*.svg and episodes/*.html into OUT (default: DIR when\n"
    "there is one). Directories of different runs (another suite, backend, model, temperature, seed or number of\n"
    "repair rounds), a directory given twice or an episode in two directories are refused (exit 2, E274).\n"
    "--compare lays different runs of one suite side by side instead: OUT/report.md has the suite's tables with one\n"
    "labelled column group per run (each RUN is a run directory). An OUT that holds another report is replaced only\n"
    "with --force. Exit codes: 0 written, 2 usage or a refused merge, 4 a file cannot be written.\n";

int run_compare(const tools::Args& args, const tools::ParsedFlags& f) {
  std::string out = f.get("--out");
  if (out.empty() || f.positional.size() < 2) {
    std::cerr << args.program << ": --compare needs two or more run directories and --out OUT\n";
    return tools::exit_usage;
  }
  std::error_code ec;
  if (fs::exists(fs::path(out) / "report.md", ec) && !f.has("--force")) {
    std::cerr << args.program << ": '" << out << "' holds another report; pass --force to replace it\n";
    return tools::exit_usage;
  }
  std::vector<bench::ComparedRun> runs;
  for (const auto& d : f.positional) {
    for (const auto& r : runs) {
      if (fs::equivalent(r.dir, d, ec)) {
        std::cerr << args.program << ": error[E274]: '" << d << "' is given twice\n";
        return tools::exit_usage;
      }
    }
    auto merged = bench::merge_runs({d});
    if (!merged) {
      tools::report(merged.diagnostics());
      return tools::exit_usage;
    }
    tools::report(merged.diagnostics());
    if (!runs.empty() && merged->suite_path != runs.front().run.suite_path) {
      std::cerr << args.program << ": error[E274]: '" << d << "' is a run of " << merged->suite_path << ", '"
                << runs.front().dir << "' of " << runs.front().run.suite_path
                << ": only runs of one suite can be compared\n";
      return tools::exit_usage;
    }
    runs.push_back({d, std::move(merged.value())});
  }
  auto suite = bench::load_suite(runs.front().run.suite_path);
  if (tools::report(suite.diagnostics())) return tools::exit_usage;
  std::string md = bench::render_comparison(runs, *suite);
  fs::create_directories(out, ec);
  std::ofstream file(fs::path(out) / "report.md", std::ios::binary | std::ios::trunc);
  file << md;
  if (!file) {
    std::cerr << args.program << ": cannot write '" << (fs::path(out) / "report.md").string() << "'\n";
    return tools::exit_internal;
  }
  std::cout << fmt::format("{} runs compared\nreport: {}\n", runs.size(), (fs::path(out) / "report.md").string());
  return tools::exit_ok;
}

int run_report(const tools::Args& args) {
  if (tools::wants_help(args)) {
    std::cout << k_help;
    return tools::exit_ok;
  }
  tools::FlagSpec spec{{"--out", true, "-o"}, {"--force", false}, {"--compare", false}};
  tools::ParsedFlags f;
  if (!tools::parse_flags(args, spec, f, std::cerr)) return tools::exit_usage;
  if (f.has("--compare")) return run_compare(args, f);
  if (f.positional.empty()) {
    std::cerr << args.program << ": no run directory given\n" << k_help;
    return tools::exit_usage;
  }
  std::string out = f.get("--out");
  if (out.empty()) {
    if (f.positional.size() != 1) {
      std::cerr << args.program << ": several directories need --out for the merged report\n";
      return tools::exit_usage;
    }
    out = f.positional.front();
  }
  std::error_code ec;
  bool is_input = false;
  for (const auto& d : f.positional) is_input = is_input || fs::equivalent(d, out, ec);
  if (!is_input && fs::exists(fs::path(out) / "results.json", ec) && !f.has("--force")) {
    std::cerr << args.program << ": '" << out << "' holds another report; pass --force to replace it\n";
    return tools::exit_usage;
  }
  auto merged = bench::merge_runs(f.positional);
  if (!merged) {
    tools::report(merged.diagnostics());
    return tools::exit_usage;
  }
  tools::report(merged.diagnostics());  // warnings: damaged journal lines skipped
  bench::ReportOptions ro;
  ro.methods = merged->methods;
  ro.backend_label = merged->backend_label;
  if (merged->seed || merged->repair_rounds)
    ro.notes.push_back(fmt::format("seed {}; repair rounds {} (LLM methods)",
                                   merged->seed ? std::to_string(*merged->seed) : "?",
                                   merged->repair_rounds ? std::to_string(*merged->repair_rounds) : "?"));
  ro.suite = "(suite unknown)";
  if (!merged->suite_path.empty()) {
    auto suite = bench::load_suite(merged->suite_path);
    if (suite) {
      ro.suite = suite->name;
      ro.description = suite->description;
      ro.tables = suite->tables;
      ro.expected_episodes = suite->variants.size() * merged->methods.size();
    }
  }
  std::string cmd = "t2r report";
  for (const auto& a : args.argv) {
    cmd += ' ';
    cmd += a;
  }
  ro.command = cmd;
  auto files = bench::write_report(merged->records, ro, out);
  if (!files) {
    tools::report(files.diagnostics());
    return tools::exit_internal;
  }
  std::cout << fmt::format("{} episodes from {} run director{}\n", merged->records.size(), f.positional.size(),
                           f.positional.size() == 1 ? "y" : "ies");
  if (ro.expected_episodes && merged->records.size() != ro.expected_episodes)
    std::cout << fmt::format("incomplete: {} of {} episodes of the suite\n", merged->records.size(),
                             ro.expected_episodes);
  std::cout << "report: " << files->report_md << "\n";
  return tools::exit_ok;
}

const tools::Registration reg{{"report", "merge benchmark runs (shards) and write their report", run_report}};

}  // namespace
