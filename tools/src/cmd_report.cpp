// `t2r report DIR...`: the report of one benchmark run, or of several shards merged.
#include <algorithm>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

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
    "\n"
    "Reads the journals of one or more `t2r bench` runs (for example the directories of the shards of one run),\n"
    "merges them and writes results.json, results.csv, report.md, charts/*.svg and episodes/*.html into OUT\n"
    "(default: DIR when there is one). An OUT that holds another report is replaced only with --force.\n";

int run_report(const tools::Args& args) {
  if (tools::wants_help(args)) {
    std::cout << k_help;
    return tools::exit_ok;
  }
  tools::FlagSpec spec{{"--out", true, "-o"}, {"--force", false}};
  tools::ParsedFlags f;
  if (!tools::parse_flags(args, spec, f, std::cerr)) return tools::exit_usage;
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
  bench::ReportOptions ro;
  ro.methods = merged->methods;
  ro.backend_label = merged->backend_label;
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
