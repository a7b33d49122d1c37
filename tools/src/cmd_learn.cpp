// `t2r learn --suite S --out model.json`: train the learned baseline from the optimal planner's episodes on the
// suite's training variants and write its model file.
#include <iostream>

#include <fmt/format.h>

#include "bench_common.hpp"
#include "t2r/bench/learned.hpp"
#include "t2r/bench/suite.hpp"
#include "t2r/tools/command.hpp"
#include "t2r/tools/flags.hpp"
#include "t2r/tools/output.hpp"
#include "t2r/translators/learned_model_json.hpp"

namespace {

using namespace t2r;

const char* k_help =
    "usage: t2r learn --suite S --out FILE [--epochs N] [--force] [--no-motion] [--motion-budget-ms N]\n"
    "\n"
    "Trains the learned baseline: runs the optimal planner (strips-full) on each training variant of suite S (those\n"
    "marked \"training\", else those marked \"seen\") and fits the policy to its decisions. Training is "
    "deterministic:\n"
    "the same suite gives a byte-identical FILE. An existing FILE is replaced only with --force. Use the model with\n"
    "`t2r bench --methods learned --learned-model FILE`; docs/benchmark.md explains it.\n";

int run_learn(const tools::Args& args) {
  if (tools::wants_help(args)) {
    std::cout << k_help;
    return tools::exit_ok;
  }
  tools::FlagSpec spec{{"--suite", true}, {"--out", true, "-o"}, {"--epochs", true}, {"--force", false}};
  for (const auto& f : tools::motion_run_flag_spec()) spec.push_back(f);
  tools::ParsedFlags f;
  if (!tools::parse_flags(args, spec, f, std::cerr)) return tools::exit_usage;
  if (!f.positional.empty()) {
    std::cerr << args.program << ": unexpected argument '" << f.positional.front() << "'\n";
    return tools::exit_usage;
  }
  for (const char* required : {"--suite", "--out"}) {
    if (!f.has(required)) {
      std::cerr << args.program << ": " << required << " is required\n" << k_help;
      return tools::exit_usage;
    }
  }
  const std::string out = f.get("--out");
  if (!tools::check_output_file(args.program, out, f.has("--force"))) return tools::exit_usage;  // before training
  auto epochs = tools::number_flag(args, f, "--epochs", 12, 1, 1000, std::cerr);
  bench::MotionSettings motion;
  if (!epochs || !tools::read_motion_run_flags(args, f, motion)) return tools::exit_usage;
  auto suite = tools::load_suite_flag(args, f.get("--suite"));
  if (!suite) return tools::exit_usage;

  engine::TrainingOptions to;
  to.epochs = static_cast<std::size_t>(*epochs);
  auto trained = bench::train_learned(*suite, to, motion);
  if (tools::report(trained.diagnostics())) return tools::exit_usage;
  if (!tools::write_output_file(args.program, out, translators::write_learned_model(trained->file), true))
    return tools::exit_internal;
  std::cout << fmt::format("trained on {} variant{} of {} ({} decisions, {} still wrong after {} epochs), {} weights\n",
                           trained->file.training_variants.size(),
                           trained->file.training_variants.size() == 1 ? "" : "s", suite->name, trained->file.examples,
                           trained->file.final_mistakes, trained->file.epochs, trained->file.weights.size());
  std::cout << "model: " << out << "\n";
  return tools::exit_ok;
}

const tools::Registration reg{
    {"learn", "train the learned baseline on a suite's training variants and write its model", run_learn}};

}  // namespace
