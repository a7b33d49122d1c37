// Comparing benchmark runs side by side: one report, one labelled column group per run (the paper's Table III puts
// two models next to each other; Tables I and IV the same).
//
// Overview: `t2r report --compare DIR DIR ...` reads each run (its shards merged, merge_runs), checks that they are
// runs of the same suite, and renders the suite's tables with one column group per run, each group's header naming
// what made it (backend and model, temperature and seed as its label says, the seed and repair rounds of the run,
// n episodes). Runs are never mixed: a method missing from a run is shown as "—".
//
//   std::vector<ComparedRun> runs = {{"results/oracle", *merge_runs({"results/oracle"})}, ...};
//   auto md = render_comparison(runs, suite);   // Expected<std::string>: E274 when the suites differ
#pragma once

#include <string>
#include <vector>

#include "t2r/bench/runner.hpp"
#include "t2r/bench/suite.hpp"
#include "t2r/domain/diagnostic.hpp"

namespace t2r::bench {

struct ComparedRun {
  std::string dir;
  MergedRuns run;
};

// The comparison report (Markdown). `suite` gives the tables to show and the variants' labels.
std::string render_comparison(const std::vector<ComparedRun>& runs, const Suite& suite);

// "oracle", "openai gpt-4o-mini", "replay gpt-4o-mini", "oracle+mistakes(mild, seed 7)": a run's label, short.
std::string short_label(const std::string& backend_label);

}  // namespace t2r::bench
