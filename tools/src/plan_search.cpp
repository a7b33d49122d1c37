#include "t2r/tools/plan_search.hpp"

#include <algorithm>
#include <iostream>
#include <optional>

#include <fmt/format.h>

#include "t2r/engine/grounding.hpp"
#include "t2r/tools/start_state.hpp"

namespace t2r::tools {

namespace se = engine::search;

namespace {

nlohmann::json motion_json(const Outcome& o) {
  if (o.scene_path.empty()) return nullptr;
  const auto& m = o.motion;
  return {{"checked", true},
          {"scene", o.scene_path},
          {"queries", m.queries},
          {"cache_hits", m.cache_hits},
          {"feasible", m.feasible},
          {"infeasible", m.infeasible},
          {"unknown", m.unknown},
          {"refused_actions", o.result.statistics.filtered},
          {"planning_ms", m.planning_ms}};
}

nlohmann::json statistics_json(const se::SearchStatistics& s) {
  return {{"expanded", s.expanded},
          {"generated", s.generated},
          {"evaluated", s.evaluated},
          {"reevaluated", s.reevaluated},
          {"reopened", s.reopened},
          {"filtered", s.filtered},
          {"pruned", s.pruned},
          {"registered_states", s.registered_states},
          {"symmetry_classes", s.symmetry_classes},
          {"symmetric_objects", s.symmetric_objects},
          {"search_seconds", s.search_seconds},
          {"state_memory_bytes", s.state_memory_bytes},
          {"peak_memory_kb", s.peak_memory_kb},
          {"initial_h", s.initial_h}};
}

// The search status of a limit grounding stopped at (E502 time, E503 memory); none for other errors.
std::optional<se::SearchStatus> grounding_limit(const domain::Diagnostics& ds) {
  for (const auto& d : ds) {
    if (d.code == "E502") return se::SearchStatus::TimeLimit;
    if (d.code == "E503") return se::SearchStatus::MemoryLimit;
  }
  return std::nullopt;
}

}  // namespace

nlohmann::json plan_json(const Outcome& out, const se::SearchOptions& opt, const domain::Task& task,
                         nlohmann::json unit_cost) {
  const se::SearchResult& r = out.result;
  nlohmann::json j;
  j["status"] = std::string(se::to_string(r.status));
  j["reason"] = r.status == se::SearchStatus::Unsolvable ? nlohmann::json(std::string(se::to_string(r.reason)))
                                                         : nlohmann::json(nullptr);
  j["message"] = r.message(opt);
  j["search"] = std::string(se::to_string(opt.algorithm));
  std::string heuristics(se::to_string(opt.heuristic));
  for (se::HeuristicKind k : opt.more_heuristics) heuristics += "," + std::string(se::to_string(k));
  j["heuristic"] = heuristics;
  j["task"] = task.name();
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& st : out.plan.steps) {
    translators::Plan one{{st}};
    std::string line = translators::write_plan_pddl(task, one);
    steps.push_back(line.substr(0, line.find('\n')));
  }
  j["plan"] = steps;
  j["cost"] = r.solved() ? nlohmann::json(r.cost) : nlohmann::json(nullptr);
  j["unit_cost"] = std::move(unit_cost);
  j["optimal"] = r.optimal;
  j["statistics"] = statistics_json(r.statistics);
  j["motion"] = motion_json(out);
  j["total_seconds"] = out.total_seconds;
  return j;
}

nlohmann::json plan_error_json(const se::SearchOptions& opt) {
  return {{"status", "error"},
          {"reason", nullptr},
          {"message", nullptr},
          {"search", std::string(se::to_string(opt.algorithm))},
          {"heuristic", std::string(se::to_string(opt.heuristic))},
          {"task", nullptr},
          {"plan", nlohmann::json::array()},
          {"cost", nullptr},
          {"unit_cost", nullptr},
          {"optimal", false},
          {"statistics", nullptr},
          {"motion", nullptr},
          {"total_seconds", 0}};
}

bool search_options(const Args& args, const ParsedFlags& f, se::SearchOptions& opt, std::ostream& usage) {
  if (f.has("--search")) {
    auto alg = se::parse_search_algorithm(f.get("--search"));
    if (!alg) {
      usage << args.program << ": " << domain::unknown_choice("search", f.get("--search"), se::search_algorithm_names())
            << "\n";
      return false;
    }
    opt.algorithm = *alg;
  }
  opt.heuristic = opt.algorithm == se::SearchAlgorithm::AStar ? se::HeuristicKind::LmCut : se::HeuristicKind::FF;
  if (f.has("--heuristic")) {
    // A comma-separated list: greedy search alternates between the heuristics (ff,lmcount is LAMA's pair).
    std::vector<se::HeuristicKind> kinds;
    const std::string list = f.get("--heuristic");
    for (const std::string& name : comma_items(list)) {
      auto h = se::parse_heuristic_kind(name);
      if (!h) {
        usage << args.program << ": " << domain::unknown_choice("heuristic", name, se::heuristic_kind_names()) << "\n";
        return false;
      }
      kinds.push_back(*h);
    }
    if (kinds.size() > 1 && opt.algorithm != se::SearchAlgorithm::GBFS) {
      usage << args.program << ": several heuristics ('" << list << "') need --search gbfs\n";
      return false;
    }
    if (kinds.size() > se::max_gbfs_heuristics) {
      usage << args.program << ": at most " << se::max_gbfs_heuristics << " heuristics, got " << kinds.size() << "\n";
      return false;
    }
    opt.heuristic = kinds.front();
    opt.more_heuristics.assign(kinds.begin() + 1, kinds.end());
  }
  auto weight = number_flag(args, f, "--weight", 2, 1, 1000, usage);
  auto time_limit = number_flag(args, f, "--time-limit", 0, 0, 1e9, usage);
  auto node_limit = number_flag(args, f, "--node-limit", 0, 0, 1e15, usage);
  auto memory_limit = number_flag(args, f, "--memory-limit", 0, 0, 1e9, usage);
  if (!weight || !time_limit || !node_limit || !memory_limit) return false;
  if (*weight != static_cast<double>(static_cast<int>(*weight))) {
    usage << args.program << ": option '--weight' needs a whole number, got '" << f.get("--weight") << "'\n";
    return false;
  }
  opt.weight = static_cast<int>(*weight);
  opt.symmetry = !f.has("--no-symmetry");
  opt.stubborn_sets = !f.has("--no-stubborn-sets");
  opt.incremental_heuristic = !f.has("--no-incremental");
  opt.time_limit_seconds = *time_limit;
  opt.node_limit = static_cast<std::uint64_t>(*node_limit);
  opt.memory_limit_mb = static_cast<std::size_t>(*memory_limit);

  return true;
}

std::chrono::steady_clock::time_point deadline_of(const se::SearchOptions& opt,
                                                  std::chrono::steady_clock::time_point t0) {
  if (opt.time_limit_seconds <= 0) return std::chrono::steady_clock::time_point::max();
  return t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                  std::chrono::duration<double>(opt.time_limit_seconds));
}

int reading_limit_answer(const std::string& program, const se::SearchOptions& opt, ReadWatchdog::Limit limit,
                         std::chrono::steady_clock::time_point t0, Answer& answer) {
  const bool time = limit == ReadWatchdog::Limit::Time;
  domain::Diagnostics ds;
  if (time)
    ds.error("E504",
             fmt::format("reading the task did not finish within the time limit of {}s", opt.time_limit_seconds));
  else
    ds.error("E505", fmt::format("reading the task took more than the memory limit of {} MB", opt.memory_limit_mb));
  answer.report(ds);
  se::SearchResult r;
  r.status = time ? se::SearchStatus::TimeLimit : se::SearchStatus::MemoryLimit;
  std::cerr << program << ": " << r.message(opt) << "\n";
  nlohmann::json doc = plan_error_json(opt);
  doc["status"] = std::string(se::to_string(r.status));
  doc["message"] = r.message(opt);
  doc["total_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return answer.finish(std::move(doc), exit_no);
}

int plan_search(const domain::TaskPtr& task, const StartFlags& flags, const std::string& domain_path,
                const MotionChooser& choose, const se::SearchOptions& options, std::chrono::steady_clock::time_point t0,
                const std::string& program, Answer& answer, std::ostream& err, Outcome& out, nlohmann::json& doc) {
  se::SearchOptions opt = options;
  doc = plan_error_json(opt);
  // Atoms the state file or the task's interferences may set become fluent, so any such state has an id.
  engine::GroundingOptions gopt;
  gopt.may_change = task->interference_atoms();
  gopt.may_change.insert(gopt.may_change.end(), flags.may_change.begin(), flags.may_change.end());
  // The limits hold from the start of the command: grounding stops at them too (E502, E503), and the search gets
  // the time that is left.
  gopt.deadline = deadline_of(opt, t0);
  gopt.memory_limit_bytes = opt.memory_limit_mb << 20;
  auto grounded = engine::ground(task, gopt);
  const bool grounding_failed = answer.report(grounded.diagnostics());
  if (!grounded || grounding_failed) {
    const auto limit = grounding_limit(grounded.diagnostics());
    if (!limit) return exit_usage;
    out.result.status = *limit;
    out.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    err << program << ": " << out.result.message(opt) << "\n";
    doc = plan_json(out, opt, *task, nullptr);
    return exit_no;
  }
  const engine::GroundedTask& g = grounded.value();

  MotionSetup motion;
  auto choice = choose();
  if (!choice) return exit_usage;
  domain::Diagnostics motion_ds;
  const int motion_rc = setup_motion(*choice, domain_path, g, motion, motion_ds);
  if (answer.report(motion_ds) || motion_rc != exit_ok) return exit_usage;
  if (motion.checker) opt.action_filter = engine::make_action_filter(*motion.checker, g);

  // The prefix as the search would take it: a motion verdict left undecided by the budget does not refuse a step.
  Start start;
  domain::Diagnostics prefix_ds;
  const bool start_ok = make_start(g, flags, motion_step_check(motion, g), start, prefix_ds);
  if (answer.report(prefix_ds) || !start_ok) return exit_usage;

  se::SearchOptions search_opt = opt;
  if (opt.time_limit_seconds > 0) {
    const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    search_opt.time_limit_seconds = std::max(opt.time_limit_seconds - spent, 1e-6);
  }
  out.searched = true;
  out.result = se::plan_from(g, start.state, search_opt);
  for (domain::ActionId a : out.result.plan) out.plan.steps.push_back({g.action(a).schema, g.action(a).args, {}});
  out.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.scene_path = motion.scene_path;
  if (motion.checker) out.motion = motion.checker->stats();
  if (!out.result.solved()) err << program << ": " << out.result.message(opt) << "\n";
  doc = plan_json(out, opt, *task, se::is_unit_cost(g));
  return out.result.solved() ? exit_ok : exit_no;
}

}  // namespace t2r::tools
