// `t2r run TASK --method M`: one episode, printed readably.
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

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

// The command line of one run, checked before anything is loaded.
struct RunFlags {
  llm::BackendConfig config;
  tools::ParsedFlags f;
  tools::EpisodeFlags episode;
  std::string task_path;
};

// False after printing why not.
bool read_run_flags(const tools::Args& args, RunFlags& out) {
  tools::FlagSpec spec{
      {"--method", true, "-m"}, {"--domain", true}, {"--interferences", true}, {"--no-interferences", false},
      {"--html", true},         {"--json", true},   {"--force", false}};
  for (const auto& x : tools::episode_flag_spec()) spec.push_back(x);
  tools::Args own;
  if (!tools::parse_with_llm_flags(args, spec, out.config, own, out.f)) return false;
  if (!tools::read_episode_flags(own, out.f, out.episode)) return false;
  if (out.f.positional.size() != 1 || !out.f.has("--method")) {
    std::cerr << args.program << ": expected one TASK file and --method\n" << k_help;
    return false;
  }
  // Before the episode, which may take a while (and a model server's time), so a refusal loses no result.
  for (const char* file : {"--html", "--json"})
    if (out.f.has(file) && !tools::check_output_file(args.program, out.f.get(file), out.f.has("--force"))) return false;
  out.task_path = out.f.positional.front();
  return true;
}

// --domain, else the domain file the task's `domain` line names; nullopt after printing why not.
std::optional<std::string> domain_of(const tools::Args& args, const RunFlags& r) {
  if (auto given = r.f.get("--domain"); !given.empty()) return given;
  auto guess = tools::domain_of_task(r.task_path);
  if (guess) return guess;
  auto readable = translators::read_source(r.task_path);
  if (tools::report(readable.diagnostics())) return std::nullopt;  // E001: why the task does not read
  std::cerr << args.program << ": cannot find the domain of '" << r.task_path << "'; pass --domain FILE\n";
  return std::nullopt;
}

// The interferences of the episode: those --interferences names (none with --no-interferences), else every one of
// the task.
std::vector<std::string> selected_interferences(const tools::ParsedFlags& f, const domain::Task& task) {
  std::vector<std::string> names;
  if (f.has("--interferences") || f.has("--no-interferences")) {
    for (auto& n : tools::comma_items(f.get("--interferences")))
      if (!n.empty()) names.push_back(std::move(n));
  } else {
    for (const auto& i : task.interferences()) names.push_back(i.name);
  }
  return names;
}

// One episode is a one-variant suite, so that it is prepared exactly as in `t2r bench`. Read as a suite file named
// run.json beside the task, so that a wrong interference name is reported like one in a suite (E262).
domain::Expected<bench::Suite> one_variant_suite(const std::string& task_path, const std::string& domain_path,
                                                 const std::vector<std::string>& interferences) {
  std::error_code ec;
  nlohmann::json variant = {{"id", fs::path(task_path).stem().string()},
                            {"task", fs::absolute(task_path, ec).string()},
                            {"interferences", interferences}};
  nlohmann::json suite = {{"suite", "run"},
                          {"domain", fs::absolute(domain_path, ec).string()},
                          {"variants", nlohmann::json::array({variant})}};
  return bench::parse_suite((fs::path(task_path).parent_path() / "run.json").string(), suite.dump());
}

struct Episode {
  engine::EpisodeResult result;
  bench::EpisodeRecord record;
  bench::GroundTruth truth;
  bool motion = false;  // run with motion checks
};

// Prepares the variant, makes the method and runs the episode; nullopt after printing why not.
std::optional<Episode> run_variant(const RunFlags& r, const bench::MethodInfo& method, const bench::Suite& suite) {
  const auto& variant = suite.variants.front();
  auto prepared = bench::prepare_variant(suite, variant);
  if (tools::report(prepared.diagnostics())) return std::nullopt;
  Episode e;
  e.truth = bench::measure_ground_truth(**prepared, r.episode.motion);
  std::shared_ptr<llm::LlmBackend> backend;
  if (!tools::make_backend_for({&method}, r.config, {{variant.domain_path, variant.task_path}}, backend))
    return std::nullopt;
  auto motion = bench::make_episode_motion(**prepared, r.episode.motion);
  bench::MethodContext ctx{.variant = **prepared,
                           .backend = backend,
                           .seed = r.episode.seed,
                           .learned_model_path = r.episode.learned_model,
                           .motion = motion.get(),
                           .repair_rounds = r.episode.repair_rounds,
                           .require_declared = r.episode.require_declared};
  auto made = method.make(ctx);
  if (!made) {
    tools::report(made.diagnostics());
    return std::nullopt;
  }
  e.result =
      engine::run_episode((*prepared)->world, **made,
                          bench::episode_options(**prepared, bench::k_classification_search_seconds, motion.get()));
  e.record = bench::make_record(variant, method.name, (*made)->describe(), e.truth.l_gt, e.truth.base_length,
                                (*prepared)->world, e.result);
  if (motion) e.record.motion_seconds = motion->seconds();
  e.motion = motion != nullptr;
  return e;
}

void print_episode(const Episode& e, const bench::Variant& variant) {
  std::cout << bench::render_episode_text(e.record);
  if (e.motion) std::cout << "motion checks: on (scene " << variant.scene_path << ")\n";
  if (!e.truth.solved)
    std::cout << "note: the optimal planner does not reach the goal either (" << e.truth.why << ")\n";
}

// --html and --json; false after printing why not.
bool write_episode_files(const tools::Args& args, const tools::ParsedFlags& f, const bench::EpisodeRecord& record) {
  if (f.has("--html") &&
      !tools::write_output_file(args.program, f.get("--html"), bench::render_episode_html(record), f.has("--force")))
    return false;
  return !f.has("--json") ||
         tools::write_output_file(args.program, f.get("--json"), bench::to_json_line(record) + "\n", f.has("--force"));
}

int run_one(const tools::Args& args) {
  if (tools::wants_help(args)) {
    std::cout << k_help << "\nLLM flags:\n" << llm::backend_flags_help();
    return tools::exit_ok;
  }
  RunFlags r;
  if (!read_run_flags(args, r)) return tools::exit_usage;
  auto domain_path = domain_of(args, r);
  if (!domain_path) return tools::exit_usage;
  const bench::MethodInfo* method = bench::find_method(r.f.get("--method"));
  if (!method) {
    auto m = bench::parse_method_list(r.f.get("--method"));
    tools::report(m.diagnostics());
    return tools::exit_usage;
  }
  // The task's own errors are reported against the task file, before it becomes a suite's variant.
  auto problem = translators::load_problem(*domain_path, r.task_path);
  if (tools::report(problem.diagnostics())) return tools::exit_usage;
  auto suite = one_variant_suite(r.task_path, *domain_path, selected_interferences(r.f, *problem->task));
  if (!suite) {  // the task has been loaded above, so this is about the suite's other parts (its warnings too)
    tools::report(suite.diagnostics());
    return tools::exit_usage;
  }
  auto episode = run_variant(r, *method, *suite);
  if (!episode) return tools::exit_usage;
  print_episode(*episode, suite->variants.front());
  if (!write_episode_files(args, r.f, episode->record)) return tools::exit_usage;
  if (episode->result.external_error) return tools::exit_external;
  return episode->result.success ? tools::exit_ok : tools::exit_no;
}

const tools::Registration reg{{"run", "run one episode of a method on a task and print it", run_one}};

}  // namespace
