// `t2r bench`: run a suite with several methods, journalled and resumable, and write the report.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "bench_common.hpp"
#include "t2r/bench/methods.hpp"
#include "t2r/bench/report.hpp"
#include "t2r/bench/runner.hpp"
#include "t2r/bench/suite.hpp"
#include "t2r/llm/backend_config.hpp"
#include "t2r/llm/mistakes_backend.hpp"
#include "t2r/tools/command.hpp"
#include "t2r/tools/flags.hpp"
#include "t2r/tools/interrupt.hpp"
#include "t2r/tools/output.hpp"

namespace {

using namespace t2r;

const char* k_help =
    "usage: t2r bench --suite S --methods a,b,... --out DIR [--jobs N] [--shard k/n] [--resume | --force]\n"
    "                 [--llm oracle|openai|ollama|replay ...] [--learned-model FILE] [--seed N] [--quiet]\n"
    "                 [--no-motion] [--motion-budget-ms N] [--repair-rounds N] [--allow-undeclared]\n"
    "\n"
    "Runs every variant of suite S (a name such as alfred20, or a suite file) with each method, N episodes at a\n"
    "time. Every finished episode is appended to DIR/journal.jsonl at once; --resume continues a run that was\n"
    "stopped, --force replaces a previous run in DIR. --shard k/n runs every n-th episode starting at the k-th (merge\n"
    "the shards' directories with `t2r report`). Writes DIR/results.json, results.csv, report.md, charts/*.svg and\n"
    "episodes/<method>/<variant>.html. `learned` uses the model of --learned-model (t2r learn) or, without it, is\n"
    "trained in memory from the suite's training variants. Variants whose task has a scene run with motion checks\n"
    "(--no-motion turns them off). --seed N seeds ours-err-offline's error, --mistakes and the model's sampling;\n"
    "--repair-rounds N (default 2) is how often a rejected plan goes back to the model before the episode ends as\n"
    "rejected (0: the paper's behaviour, the plan runs unverified). --allow-undeclared accepts operations the\n"
    "domain does not declare for their object's group (E403), as in `t2r validate`. docs/benchmark.md explains it.\n";

std::string duration(double s) {
  auto t = static_cast<long>(s + 0.5);
  return t >= 3600 ? fmt::format("{}:{:02}:{:02}", t / 3600, t / 60 % 60, t % 60)
                   : fmt::format("{}:{:02}", t / 60, t % 60);
}

// The command line of a run: the suite, the methods and the runner's options, checked before anything runs.
struct BenchCommand {
  std::optional<bench::Suite> suite;
  std::vector<const bench::MethodInfo*> methods;
  bench::BenchOptions options;
  bool quiet = false;
};

// False after printing why not.
bool read_bench_command(const tools::Args& args, BenchCommand& out) {
  tools::FlagSpec spec{{"--suite", true}, {"--methods", true}, {"--out", true},    {"--jobs", true, "-j"},
                       {"--shard", true}, {"--resume", false}, {"--force", false}, {"--quiet", false}};
  for (const auto& x : tools::episode_flag_spec()) spec.push_back(x);
  llm::BackendConfig config;
  tools::Args own;
  tools::ParsedFlags f;
  if (!tools::parse_with_llm_flags(args, spec, config, own, f)) return false;
  if (!f.positional.empty()) {
    std::cerr << args.program << ": unexpected argument '" << f.positional.front() << "'\n";
    return false;
  }
  for (const char* required : {"--suite", "--methods", "--out"}) {
    if (!f.has(required)) {
      std::cerr << args.program << ": " << required << " is required\n" << k_help;
      return false;
    }
  }
  if (f.has("--resume") && f.has("--force")) {
    std::cerr << args.program << ": --resume and --force exclude each other\n";
    return false;
  }
  auto jobs = tools::number_flag(own, f, "--jobs", 1, 1, 256, std::cerr);
  tools::EpisodeFlags ef;
  if (!jobs || !tools::read_episode_flags(own, f, ef)) return false;

  auto suite = tools::load_suite_flag(args, f.get("--suite"));
  if (!suite) return false;
  out.suite = std::move(*suite);
  auto methods = bench::parse_method_list(f.get("--methods"));
  if (!methods) {
    tools::report(methods.diagnostics());
    return false;
  }
  out.methods = *methods;

  bench::BenchOptions& o = out.options;
  o.out_dir = f.get("--out");
  for (const auto* m : out.methods) o.methods.push_back(m->name);
  o.jobs = static_cast<std::size_t>(*jobs);
  o.resume = f.has("--resume");
  o.force = f.has("--force");
  o.learned_model_path = ef.learned_model;
  o.motion = ef.motion;
  o.seed = ef.seed;
  o.repair_rounds = ef.repair_rounds;
  o.require_declared = ef.require_declared;
  if (f.has("--shard")) {
    auto shard = bench::parse_shard(f.get("--shard"));
    if (!shard) {
      tools::report(shard.diagnostics());
      return false;
    }
    o.shard_index = shard->first;
    o.shard_count = shard->second;
  }
  std::vector<std::pair<std::string, std::string>> known;
  for (const auto& v : out.suite->variants) known.emplace_back(v.domain_path, v.task_path);
  if (!tools::make_backend_for(out.methods, config, known, o.backend)) return false;
  if (o.backend) o.backend_label = o.backend->describe();
  out.quiet = f.has("--quiet");
  return true;
}

// On a terminal a progress bar with the time left, else one line per episode as it ends; nothing with --quiet.
std::function<void(const bench::Progress&)> progress_printer(bool tty, bool quiet) {
  return [tty, quiet](const bench::Progress& p) {
    if (quiet) return;
    if (tty) {
      const int width = 30;
      int filled = p.total ? static_cast<int>(width * p.done / p.total) : width;
      double eta = 0;
      if (p.done > 0 && p.total > p.done)
        eta = p.elapsed_seconds / static_cast<double>(p.done) * static_cast<double>(p.total - p.done);
      std::cerr << fmt::format("\r[{}{}] {}/{} {:3}%  elapsed {}  ETA {}   ", std::string(filled, '#'),
                               std::string(width - filled, '.'), p.done, p.total,
                               p.total ? 100 * p.done / p.total : 100, duration(p.elapsed_seconds), duration(eta))
                << std::flush;
    } else if (p.last) {
      std::cout << fmt::format("[{}/{}] {} {}: {} (L={}, L_gt={})\n", p.done, p.total, p.last->method, p.last->variant,
                               p.last->success ? "success" : "failure", p.last->actions, p.last->l_gt)
                << std::flush;
    }
  };
}

// The mistakes the model of LLM mistakes made in this run, against the replies where each kind was possible; empty
// for any other backend.
std::string mistakes_line(const std::shared_ptr<llm::LlmBackend>& backend) {
  auto m = std::dynamic_pointer_cast<llm::MistakesBackend>(backend);
  if (!m) return "";
  auto c = m->counts();
  std::string line = fmt::format("mistakes made in {} replies:", c.replies);
  for (std::size_t k = 0; k < llm::mistake_kinds; ++k)
    line += fmt::format(" {} {}/{}", llm::to_string(static_cast<llm::MistakeKind>(k)), c.made[k], c.possible[k]);
  return line;
}

// What the report says made its numbers: suite, methods, backend, seed, options, the command.
bench::ReportOptions report_options(const tools::Args& args, const BenchCommand& cmd,
                                    const bench::BenchOutcome& outcome, const std::string& mistakes) {
  const bench::BenchOptions& o = cmd.options;
  bench::ReportOptions ro;
  ro.suite = cmd.suite->name;
  ro.description = cmd.suite->description;
  ro.tables = cmd.suite->tables;
  ro.methods = o.methods;
  ro.backend_label = o.backend_label;
  ro.notes.push_back(fmt::format("seed {}; repair rounds {} (LLM methods)", o.seed, o.repair_rounds));
  ro.command = tools::command_line(args);
  if (!outcome.learned_source.empty()) ro.notes.push_back("learned: " + outcome.learned_source);
  if (!mistakes.empty()) ro.notes.push_back(mistakes);
  if (!o.motion.enabled) ro.notes.push_back("motion checks: off (--no-motion)");
  if (!o.require_declared) ro.notes.push_back("undeclared operations accepted (--allow-undeclared)");
  std::size_t per_shard = 0;
  for (std::size_t i = 0; i < cmd.suite->variants.size() * o.methods.size(); ++i)
    if (i % o.shard_count == o.shard_index) ++per_shard;
  ro.expected_episodes = per_shard;
  return ro;
}

// The run's summary on stdout: episodes, each method's ER/SR/SPL, where the time went.
void print_summary(const bench::BenchOutcome& outcome, const std::vector<std::string>& methods) {
  auto m = bench::compute_metrics(outcome.records, methods);
  std::cout << fmt::format("{} episodes ({} run now, {} from the journal) in {:.2f} s\n", outcome.records.size(),
                           outcome.ran, outcome.resumed, outcome.seconds);
  for (const auto& mm : m.methods)
    std::cout << fmt::format("  {:<22} ER {:.2f}  SR {:.2f}  SPL {:.2f}  ({} episodes)\n", mm.method, mm.all.er(),
                             mm.all.sr(), mm.all.spl(), mm.all.n);
  // Where the episodes' time went (docs/performance.md quotes this line), every second once (bench::time_shares).
  bench::TimeShares t = bench::time_shares(outcome.records);
  if (outcome.ran > 0 && outcome.seconds > 0 && t.total > 0)
    std::cout << fmt::format(
        "time: {:.1f} episodes/s; of the episodes' time {:.0f}% planning, {:.0f}% motion checks, "
        "{:.0f}% prompting, {:.0f}% verification, {:.0f}% classifying changes, {:.0f}% other\n",
        static_cast<double>(outcome.ran) / outcome.seconds, 100 * t.planning / t.total, 100 * t.motion / t.total,
        100 * t.prompting / t.total, 100 * t.verification / t.total, 100 * t.classification / t.total,
        100 * t.other() / t.total);
}

// Stopped by SIGINT/SIGTERM: how far the run got and the command that continues it; the signal's exit code.
int interrupted(const tools::Args& args, int sig, std::size_t journaled, std::size_t expected) {
  std::string again = args.program;  // the same command, continuing this run
  for (const auto& a : args.argv)
    if (a != "--force" && a != "--resume") again += " " + a;
  std::cerr << fmt::format(
      "{}: interrupted by {}: {} of {} episodes are in the journal; continue with:\n  {} --resume\n", args.program,
      sig == SIGTERM ? "SIGTERM" : "SIGINT", journaled, expected, again);
  return tools::InterruptGuard::exit_code(sig == 0 ? SIGINT : sig);
}

int run_bench_command(const tools::Args& args) {
  if (tools::wants_help(args)) {
    std::cout << k_help << "\nMethods (--methods):\n";
    for (const auto& m : bench::methods()) std::cout << fmt::format("  {:<22}{}\n", m.name, m.summary);
    std::cout << "\nLLM flags:\n" << llm::backend_flags_help();
    return tools::exit_ok;
  }
  BenchCommand cmd;
  if (!read_bench_command(args, cmd)) return tools::exit_usage;
  bench::BenchOptions& o = cmd.options;
  const bool tty = ::isatty(::fileno(stderr)) != 0;
  o.on_progress = progress_printer(tty, cmd.quiet);
  tools::InterruptGuard interrupt;  // SIGINT/SIGTERM: no new episode starts, the running ones are journaled
  o.interrupt = &interrupt.flag();
  auto outcome = bench::run_bench(*cmd.suite, o);
  if (tty && !cmd.quiet) std::cerr << "\n";
  if (!outcome) {
    // An --out that cannot be created or written is a usage error (2), as for every command that writes a file.
    tools::report(outcome.diagnostics());
    return tools::exit_usage;
  }
  tools::report(outcome.diagnostics());  // warnings: damaged journal lines skipped on --resume

  const std::string mistakes = mistakes_line(o.backend);
  bench::ReportOptions ro = report_options(args, cmd, *outcome, mistakes);
  auto files = bench::write_report(outcome->records, ro, o.out_dir);
  if (!files) {
    tools::report(files.diagnostics());
    return tools::exit_internal;
  }
  print_summary(*outcome, o.methods);
  if (!outcome->learned_source.empty()) std::cout << "learned: " << outcome->learned_source << "\n";
  if (!mistakes.empty()) std::cout << mistakes << "\n";
  std::cout << "report: " << files->report_md << "\n";
  if (outcome->interrupted) return interrupted(args, interrupt.signal(), outcome->records.size(), ro.expected_episodes);
  bool external = false;
  for (const auto& r : outcome->records) external = external || r.external_error;
  if (external) {
    std::cerr << args.program << ": some episodes ended with an external error (LLM endpoint); see the report\n";
    return tools::exit_external;
  }
  return tools::exit_ok;
}

const tools::Registration reg{
    {"bench", "run a benchmark suite with several methods and write the report", run_bench_command}};

}  // namespace
