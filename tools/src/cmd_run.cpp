// `t2r run TASK --method M`: one episode, printed readably.
#include <filesystem>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bench_common.hpp"
#include "t2r/bench/methods.hpp"
#include "t2r/bench/record.hpp"
#include "t2r/bench/report.hpp"
#include "t2r/bench/runner.hpp"
#include "t2r/bench/suite.hpp"
#include "t2r/engine/episode/executor.hpp"
#include "t2r/llm/backend_config.hpp"
#include "t2r/tools/command.hpp"
#include "t2r/tools/flags.hpp"
#include "t2r/tools/output.hpp"
#include "t2r/tools/task_domain.hpp"
#include "t2r/translators/load.hpp"

namespace {

namespace fs = std::filesystem;
using namespace t2r;

const char* k_help =
    "usage: t2r run TASK --method M [--domain DOMAIN] [--interferences a,b | --no-interferences]\n"
    "               [--llm ...] [--learned-model FILE] [--seed N] [--repair-rounds N] [--no-motion]\n"
    "               [--motion-budget-ms N] [--allow-undeclared]\n"
    "               [--html FILE] [--json FILE] [--force]\n"
    "\n"
    "Runs one episode of method M on a native task file with its interferences (all of them unless selected) and\n"
    "prints the plans, the executed steps and the changes. The domain defaults to domains/<name>.t2r next to the\n"
    "task's folder, <name> being the task's `domain` line. A task with a scene (scenes/<name>.json beside the domains\n"
    "folder) runs with motion checks. `--method learned` needs --learned-model (t2r learn). --allow-undeclared lets\n"
    "the LLM methods' verifier accept operations the domain does not declare for their object's group (E403), as\n"
    "in `t2r validate`. Exit code 0 when the goal is reached, 1 when not.\n";

int run_one(const tools::Args& args) {
  if (tools::wants_help(args)) {
    std::cout << k_help << "\nLLM flags:\n" << llm::backend_flags_help();
    return tools::exit_ok;
  }
  tools::FlagSpec spec{
      {"--method", true, "-m"}, {"--domain", true}, {"--interferences", true}, {"--no-interferences", false},
      {"--html", true},         {"--json", true},   {"--force", false}};
  for (const auto& x : tools::episode_flag_spec()) spec.push_back(x);
  llm::BackendConfig config;
  tools::Args own;
  tools::ParsedFlags f;
  if (!tools::parse_with_llm_flags(args, spec, config, own, f)) return tools::exit_usage;
  tools::EpisodeFlags ef;
  if (!tools::read_episode_flags(own, f, ef)) return tools::exit_usage;
  if (f.positional.size() != 1 || !f.has("--method")) {
    std::cerr << args.program << ": expected one TASK file and --method\n" << k_help;
    return tools::exit_usage;
  }
  // Before the episode, which may take a while (and a model server's time), so a refusal loses no result.
  for (const char* out : {"--html", "--json"})
    if (f.has(out) && !tools::check_output_file(args.program, f.get(out), f.has("--force"))) return tools::exit_usage;
  const std::string task_path = f.positional.front();
  std::string domain_path = f.get("--domain");
  if (domain_path.empty()) {
    auto guess = tools::domain_of_task(task_path);
    if (!guess) {
      auto readable = translators::read_source(task_path);
      if (tools::report(readable.diagnostics())) return tools::exit_usage;  // E001: why the task does not read
      std::cerr << args.program << ": cannot find the domain of '" << task_path << "'; pass --domain FILE\n";
      return tools::exit_usage;
    }
    domain_path = *guess;
  }
  const bench::MethodInfo* method = bench::find_method(f.get("--method"));
  if (!method) {
    auto m = bench::parse_method_list(f.get("--method"));
    tools::report(m.diagnostics());
    return tools::exit_usage;
  }
  // The task's own errors are reported against the task file, before it becomes a suite's variant.
  auto problem = translators::load_problem(domain_path, task_path);
  if (tools::report(problem.diagnostics())) return tools::exit_usage;

  // One episode is a one-variant suite, so that it is prepared exactly as in `t2r bench`; by default with every
  // interference of the task.
  std::vector<std::string> names;
  if (f.has("--interferences") || f.has("--no-interferences")) {
    for (auto& n : tools::comma_items(f.get("--interferences")))
      if (!n.empty()) names.push_back(std::move(n));
  } else {
    for (const auto& i : problem->task->interferences()) names.push_back(i.name);
  }
  std::error_code ec;
  nlohmann::json variant = {{"id", fs::path(task_path).stem().string()},
                            {"task", fs::absolute(task_path, ec).string()},
                            {"interferences", names}};
  nlohmann::json suite_json = {{"suite", "run"},
                               {"domain", fs::absolute(domain_path, ec).string()},
                               {"variants", nlohmann::json::array({variant})}};
  auto parsed = bench::parse_suite((fs::path(task_path).parent_path() / "run.json").string(), suite_json.dump());
  if (!parsed) {  // the task has been loaded above, so this is about the suite's other parts (its warnings too)
    tools::report(parsed.diagnostics());
    return tools::exit_usage;
  }
  auto& suite = parsed.value();
  const auto& variant_ref = suite.variants.front();
  auto prepared = bench::prepare_variant(suite, variant_ref);
  if (tools::report(prepared.diagnostics())) return tools::exit_usage;
  auto truth = bench::measure_ground_truth(**prepared, ef.motion);

  std::shared_ptr<llm::LlmBackend> backend;
  if (!tools::make_backend_for({method}, config, {{variant_ref.domain_path, variant_ref.task_path}}, backend))
    return tools::exit_usage;
  auto motion = bench::make_episode_motion(**prepared, ef.motion);
  bench::MethodContext ctx{.variant = **prepared,
                           .backend = backend,
                           .seed = ef.seed,
                           .learned_model_path = ef.learned_model,
                           .motion = motion.get(),
                           .repair_rounds = ef.repair_rounds,
                           .require_declared = ef.require_declared};
  auto made = method->make(ctx);
  if (!made) {
    tools::report(made.diagnostics());
    return tools::exit_usage;
  }
  auto result =
      engine::run_episode((*prepared)->world, **made,
                          bench::episode_options(**prepared, bench::k_classification_search_seconds, motion.get()));
  auto record = bench::make_record(variant_ref, method->name, (*made)->describe(), truth.l_gt, truth.base_length,
                                   (*prepared)->world, result);
  if (motion) record.motion_seconds = motion->seconds();
  std::cout << bench::render_episode_text(record);
  if (motion) std::cout << "motion checks: on (scene " << variant_ref.scene_path << ")\n";
  if (!truth.solved) std::cout << "note: the optimal planner does not reach the goal either (" << truth.why << ")\n";
  if (f.has("--html") &&
      !tools::write_output_file(args.program, f.get("--html"), bench::render_episode_html(record), f.has("--force")))
    return tools::exit_usage;
  if (f.has("--json") &&
      !tools::write_output_file(args.program, f.get("--json"), bench::to_json_line(record) + "\n", f.has("--force")))
    return tools::exit_usage;
  if (result.external_error) return tools::exit_external;
  return result.success ? tools::exit_ok : tools::exit_no;
}

const tools::Registration reg{{"run", "run one episode of a method on a task and print it", run_one}};

}  // namespace
