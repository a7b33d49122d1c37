#include "bench_common.hpp"
#include <algorithm>

#include <filesystem>
#include <iostream>

#include "t2r/llm/oracle_backend.hpp"
#include "t2r/tools/output.hpp"

namespace t2r::tools {

namespace {

namespace fs = std::filesystem;

// Suites are looked up beside the binary's build or install tree too, so `t2r bench --suite alfred20` works from
// any directory.
std::vector<std::string> search_roots() {
  std::vector<std::string> roots;
  std::error_code ec;
  auto exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    roots.push_back(exe.parent_path().parent_path().string());
    roots.push_back(exe.parent_path().parent_path().parent_path().string());
  }
  return roots;
}

}  // namespace

const FlagSpec& motion_run_flag_spec() {
  static const FlagSpec spec{{"--no-motion", false}, {"--motion-budget-ms", true}};
  return spec;
}

bool read_motion_run_flags(const Args& args, const ParsedFlags& f, bench::MotionSettings& out) {
  auto budget = number_flag(args, f, "--motion-budget-ms", out.budget_ms, 0.01, 600000, std::cerr);
  if (!budget) return false;
  out.budget_ms = *budget;
  out.enabled = !f.has("--no-motion");
  return true;
}

const FlagSpec& episode_flag_spec() {
  static const FlagSpec spec = [] {
    FlagSpec s = motion_run_flag_spec();
    s.push_back({"--learned-model", true});
    s.push_back({"--seed", true});
    s.push_back({"--repair-rounds", true});
    s.push_back({"--allow-undeclared", false});
    return s;
  }();
  return spec;
}

bool read_episode_flags(const Args& args, const ParsedFlags& f, EpisodeFlags& out) {
  auto seed = number_flag(args, f, "--seed", 1, 0, 4294967295.0, std::cerr);
  if (!seed || !read_motion_run_flags(args, f, out.motion)) return false;
  out.seed = static_cast<std::uint64_t>(*seed);
  out.learned_model = f.get("--learned-model");
  auto rounds = number_flag(args, f, "--repair-rounds", 2, 0, 10, std::cerr);
  if (!rounds) return false;
  out.repair_rounds = static_cast<std::size_t>(*rounds);
  out.require_declared = !f.has("--allow-undeclared");
  return true;
}

std::optional<bench::Suite> load_suite_flag(const Args& args, const std::string& name_or_path) {
  auto file = bench::find_suite_file(name_or_path, search_roots());
  if (!file) {
    std::cerr << args.program << ": no suite '" << name_or_path << "' (neither a file nor tasks/suites/<name>.json)\n";
    return std::nullopt;
  }
  auto suite = bench::load_suite(*file);
  if (report(suite.diagnostics())) return std::nullopt;
  return std::move(suite.value());
}

bool parse_with_llm_flags(const Args& args, const FlagSpec& spec, llm::BackendConfig& config, Args& own,
                          ParsedFlags& f) {
  std::vector<std::string> rest = args.argv;
  auto parsed = llm::parse_backend_flags(rest);
  if (!parsed) {
    report(parsed.diagnostics());
    return false;
  }
  config = parsed.value();
  // One --seed for the run: the model's sampling seed and the episodes' (ours-err-offline's error, --mistakes).
  if (config.seed &&
      std::find_if(spec.begin(), spec.end(), [](const auto& s) { return s.name == "--seed"; }) != spec.end()) {
    rest.push_back("--seed");
    rest.push_back(std::to_string(*config.seed));
  }
  own = Args{args.program, rest};
  return parse_flags(own, spec, f, std::cerr);
}

bool make_backend_for(const std::vector<const bench::MethodInfo*>& methods, llm::BackendConfig config,
                      const std::vector<std::pair<std::string, std::string>>& known_tasks,
                      std::shared_ptr<llm::LlmBackend>& out) {
  bool needed = false;
  for (const auto* m : methods) needed = needed || m->uses_llm;
  if (!needed) return true;
  config.oracle_tasks.insert(config.oracle_tasks.end(), known_tasks.begin(), known_tasks.end());
  auto backend = llm::make_backend(config, llm::make_oracle_backend);
  if (!backend) {
    report(backend.diagnostics());
    return false;
  }
  out = backend.value();
  return true;
}

std::string command_line(const Args& args) {
  std::string cmd = args.program;
  for (const auto& a : args.argv) {
    cmd += ' ';
    cmd += a;
  }
  return cmd;
}

}  // namespace t2r::tools
