// `t2r plan DOMAIN PROBLEM`: the STRIPS planner on the command line, with Fast Downward's output shape.
#include <algorithm>
#include <chrono>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/engine/grounding.hpp"
#include "t2r/engine/motion/feasibility.hpp"
#include "t2r/engine/search/search.hpp"
#include "t2r/tools/command.hpp"
#include "t2r/tools/flags.hpp"
#include "t2r/tools/motion_flags.hpp"
#include "t2r/tools/output.hpp"
#include "t2r/translators/load.hpp"
#include "t2r/translators/plan.hpp"
#include "t2r/translators/state_text.hpp"

namespace t2r::tools {
namespace {

namespace se = engine::search;

constexpr const char* k_usage =
    "usage: t2r plan DOMAIN PROBLEM [--search astar|gbfs|wastar] [--heuristic H[,H...]] [--weight W]\n"
    "                [--no-symmetry] [--no-stubborn-sets] [--no-incremental] [--time-limit S]\n"
    "                [--node-limit N] [--memory-limit MB] [--from-state FILE] [--prefix PLAN] [--json]\n"
    "                [-o PLANFILE] [--force] [--scene FILE] [--no-motion] [--motion-budget-ms N]\n"
    "\n"
    "Plans for a task (native .t2r/.task or PDDL). Defaults: A* with LM-cut (optimal); gbfs and wastar default to\n"
    "h_FF. A* and wastar store one state per orbit of the task's interchangeable objects (the balls of gripper):\n"
    "plans stay optimal, and far fewer states are searched where objects are interchangeable; --no-symmetry\n"
    "searches every state. They also expand only the actions of a strong stubborn set (partial-order\n"
    "reduction: interleavings of independent actions are tried once; plans stay optimal);\n"
    "--no-stubborn-sets expands every applicable action. LM-cut in A* and wastar evaluates a successor from the\n"
    "landmarks of the state expanded that do not contain the action taken (incremental LM-cut; still admissible);\n"
    "--no-incremental computes every state's landmarks from scratch.\n"
    "--heuristic is blind, hmax, lmcut, ff or lmcount (the landmark count of LAMA); with --search gbfs a\n"
    "comma-separated list alternates between them (ff,lmcount is LAMA's pair). Greedy search takes a state's\n"
    "successors in the order of how they fit h_FF's relaxed plan (what they undo of it first, then what they enable).\n"
    "--from-state FILE starts from the true atoms listed in FILE (`in(Lettuce, Fridge)` per line; static facts\n"
    "come from the task); --prefix PLAN first executes a plan prefix. The plan is printed as Fast Downward does\n"
    "(`(pick ball1 rooma left)` lines, `; cost = N (unit cost)`) followed by the search statistics; -o writes the\n"
    "plan to PLANFILE instead (checked before the search: an existing PLANFILE is kept unless --force).\n"
    "--time-limit, --node-limit and --memory-limit end the search cleanly; 0, the default, sets no limit.\n"
    "Motion feasibility is checked as in `t2r validate`: when the task has a scene (--scene FILE, or\n"
    "scenes/<domain>.json beside the domain's folder), actions without a collision-free base or arm path are\n"
    "inapplicable where they are infeasible (checked at expansion, cached); --no-motion turns that off and\n"
    "--motion-budget-ms N sets the budget of one motion query (default 50). Heuristics ignore motion, so an optimal\n"
    "plan is optimal among the motion-feasible ones.\n"
    "Exit 0 plan found, 1 unsolvable or a limit reached (the reason is printed), 2 bad input.\n";

struct Outcome {
  se::SearchResult result;
  translators::Plan plan;
  double total_seconds = 0;
  std::string scene_path;  // empty: motion not checked
  engine::MotionStats motion;
};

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

// The JSON report; unit_cost is null when grounding stopped before the search.
nlohmann::json result_json(const Outcome& out, const se::SearchOptions& opt, const domain::Task& task,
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

// The search status of a limit grounding stopped at (E502 time, E503 memory); none for other errors.
std::optional<se::SearchStatus> grounding_limit(const domain::Diagnostics& ds) {
  for (const auto& d : ds) {
    if (d.code == "E502") return se::SearchStatus::TimeLimit;
    if (d.code == "E503") return se::SearchStatus::MemoryLimit;
  }
  return std::nullopt;
}

std::string statistics_text(const Outcome& o) {
  const auto& s = o.result.statistics;
  std::string out = fmt::format("Expanded {} state(s).\nGenerated {} state(s).\nEvaluated {} state(s).\n", s.expanded,
                                s.generated, s.evaluated);
  out += fmt::format("Search time: {:.6f}s\nTotal time: {:.6f}s\nPeak memory: {} KB\n", s.search_seconds,
                     o.total_seconds, s.peak_memory_kb);
  if (o.result.solved()) out += fmt::format("Plan length: {} step(s).\n", o.result.plan.size());
  if (s.symmetry_classes != 0)
    out += fmt::format("Symmetry: {} interchangeable object(s) in {} class(es); one state stored per orbit.\n",
                       s.symmetric_objects, s.symmetry_classes);
  if (s.pruned != 0) out += fmt::format("Stubborn sets: {} applicable action(s) not expanded.\n", s.pruned);
  if (s.reevaluated != 0)
    out +=
        fmt::format("Incremental LM-cut: {} expanded state(s) evaluated again (landmarks not kept).\n", s.reevaluated);
  if (!o.scene_path.empty()) {
    const auto& m = o.motion;
    out += fmt::format(
        "Motion: checked in {}: {} quer{}, {} cache hit(s); planned {} feasible, {} infeasible, {} unknown; {} "
        "action(s) refused.\n",
        o.scene_path, m.queries, m.queries == 1 ? "y" : "ies", m.cache_hits, m.feasible, m.infeasible, m.unknown,
        o.result.statistics.filtered);
  }
  return out;
}

// Executes the prefix from `s`; every step must exist in the grounding and be applicable, and motion-feasible when
// `motion` is given (an unknown verdict is allowed, as in the search).
bool run_prefix(const engine::GroundedTask& g, const translators::Plan& prefix, engine::State& s,
                engine::FeasibilityChecker* motion, domain::Diagnostics& ds) {
  for (std::size_t i = 0; i < prefix.steps.size(); ++i) {
    const auto& st = prefix.steps[i];
    domain::ActionId a = g.find_action(st.schema, st.args);
    std::string name = g.domain().schema(st.schema).name + "(";
    for (std::size_t k = 0; k < st.args.size(); ++k) name += (k ? ", " : "") + g.task().object(st.args[k]).name;
    name += ")";
    if (!a.valid() || !g.is_applicable(a, s)) {
      auto& d = ds.error("E410", fmt::format("prefix step {} {} is not applicable", i + 1, name), st.range);
      if (a.valid()) {
        for (auto p : g.action(a).pre_pos)
          if (!s.test(p)) d.note(fmt::format("precondition {} is false", g.atom_name(p)));
        for (auto p : g.action(a).pre_neg)
          if (s.test(p)) d.note(fmt::format("precondition not {} is false", g.atom_name(p)));
      } else {
        d.note("its static preconditions never hold in this task");
      }
      return false;
    }
    if (motion) {
      engine::MotionVerdict v = motion->check(g, s, a);
      if (v.status == engine::MotionStatus::Infeasible) {
        ds.error("E410", fmt::format("prefix step {} {} is motion-infeasible", i + 1, name), st.range).note(v.reason);
        return false;
      }
    }
    s = g.successor(s, a);
  }
  return true;
}

int run_plan(const Args& args) {
  if (wants_help(args)) {
    std::cout << k_usage;
    return exit_ok;
  }
  const auto t0 = std::chrono::steady_clock::now();
  FlagSpec spec{{"--search", true},
                {"--heuristic", true},
                {"--weight", true},
                {"--time-limit", true},
                {"--node-limit", true},
                {"--memory-limit", true},
                {"--from-state", true},
                {"--prefix", true},
                {"--json", false},
                {"--output", true, "-o"},
                {"--force", false},
                {"--no-symmetry", false},
                {"--no-stubborn-sets", false},
                {"--no-incremental", false}};
  spec.insert(spec.end(), motion_flag_spec().begin(), motion_flag_spec().end());
  ParsedFlags f;
  if (!parse_flags(args, spec, f, std::cerr)) return exit_usage;
  if (f.positional.size() != 2) {
    std::cerr << args.program << ": expected DOMAIN and PROBLEM\n" << k_usage;
    return exit_usage;
  }
  se::SearchOptions opt;
  if (f.has("--search")) {
    auto alg = se::parse_search_algorithm(f.get("--search"));
    if (!alg) {
      std::cerr << args.program << ": unknown search '" << f.get("--search") << "' (astar, gbfs, wastar)\n";
      return exit_usage;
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
        std::cerr << args.program << ": unknown heuristic '" << name << "' (blind, hmax, lmcut, ff, lmcount)\n";
        return exit_usage;
      }
      kinds.push_back(*h);
    }
    if (kinds.size() > 1 && opt.algorithm != se::SearchAlgorithm::GBFS) {
      std::cerr << args.program << ": several heuristics ('" << list << "') need --search gbfs\n";
      return exit_usage;
    }
    if (kinds.size() > se::max_gbfs_heuristics) {
      std::cerr << args.program << ": at most " << se::max_gbfs_heuristics << " heuristics, got " << kinds.size()
                << "\n";
      return exit_usage;
    }
    opt.heuristic = kinds.front();
    opt.more_heuristics.assign(kinds.begin() + 1, kinds.end());
  }
  auto weight = number_flag(args, f, "--weight", 2, 1, 1000, std::cerr);
  auto time_limit = number_flag(args, f, "--time-limit", 0, 0, 1e9, std::cerr);
  auto node_limit = number_flag(args, f, "--node-limit", 0, 0, 1e15, std::cerr);
  auto memory_limit = number_flag(args, f, "--memory-limit", 0, 0, 1e9, std::cerr);
  if (!weight || !time_limit || !node_limit || !memory_limit) return exit_usage;
  if (*weight != static_cast<double>(static_cast<int>(*weight))) {
    std::cerr << args.program << ": option '--weight' needs a whole number, got '" << f.get("--weight") << "'\n";
    return exit_usage;
  }
  opt.weight = static_cast<int>(*weight);
  opt.symmetry = !f.has("--no-symmetry");
  opt.stubborn_sets = !f.has("--no-stubborn-sets");
  opt.incremental_heuristic = !f.has("--no-incremental");
  opt.time_limit_seconds = *time_limit;
  opt.node_limit = static_cast<std::uint64_t>(*node_limit);
  opt.memory_limit_mb = static_cast<std::size_t>(*memory_limit);

  // Before the search, which may take a while, so a refusal loses no plan.
  if (f.has("--output") && !check_output_file(args.program, f.get("--output"), f.has("--force"))) return exit_usage;

  auto problem = translators::load_problem(f.positional[0], f.positional[1]);
  report(problem.diagnostics());
  if (!problem) return exit_usage;
  const auto& task = problem->task;

  // Atoms the state file or the task's interferences may set become fluent, so any such state has an id.
  engine::GroundingOptions gopt;
  gopt.may_change = task->interference_atoms();
  std::vector<domain::GroundAtom> from_atoms;
  if (f.has("--from-state")) {
    auto src = translators::read_source(f.get("--from-state"));
    if (!src) {
      report(src.diagnostics());
      return exit_usage;
    }
    auto atoms = translators::read_state_atoms(src.value(), *task);
    report(atoms.diagnostics());
    if (!atoms) return exit_usage;
    from_atoms = std::move(atoms.value());
    gopt.may_change.insert(gopt.may_change.end(), from_atoms.begin(), from_atoms.end());
  }
  // The limits hold from the start of the command: grounding stops at them too (E502, E503), and the search gets
  // the time that is left.
  if (opt.time_limit_seconds > 0)
    gopt.deadline = t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double>(opt.time_limit_seconds));
  gopt.memory_limit_bytes = opt.memory_limit_mb << 20;
  auto grounded = engine::ground(task, gopt);
  report(grounded.diagnostics());
  if (!grounded) {
    const auto limit = grounding_limit(grounded.diagnostics());
    if (!limit) return exit_usage;
    Outcome out;
    out.result.status = *limit;
    out.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (f.has("--json")) std::cout << result_json(out, opt, *task, nullptr).dump(2) << "\n";
    std::cerr << args.program << ": " << out.result.message(opt) << "\n";
    return exit_no;
  }
  const engine::GroundedTask& g = grounded.value();

  engine::State start = g.initial_state();
  if (f.has("--from-state")) {
    start = g.make_state();
    domain::Diagnostics ds;
    for (const auto& a : from_atoms) {
      domain::AtomId id = g.find_atom(a);
      if (id.valid())
        start.set(id);
      else if (!g.is_static_fact(a))
        ds.error("E244", fmt::format("'{}' is a static fact that is false in task '{}'; a state cannot make it true",
                                     task->to_string(a), task->name()));
    }
    if (report(ds)) return exit_usage;
  }
  MotionSetup motion;
  if (int rc = setup_motion(args, f, f.positional[0], g, motion); rc != exit_ok) return rc;
  if (motion.checker) opt.action_filter = engine::make_action_filter(*motion.checker, g);

  if (f.has("--prefix")) {
    auto prefix = translators::load_plan(f.get("--prefix"), *task);
    report(prefix.diagnostics());
    if (!prefix) return exit_usage;
    domain::Diagnostics ds;
    if (!run_prefix(g, prefix.value(), start, motion.checker.get(), ds)) {
      report(ds);
      return exit_usage;
    }
  }

  Outcome out;
  se::SearchOptions search_opt = opt;
  if (opt.time_limit_seconds > 0) {
    const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    search_opt.time_limit_seconds = std::max(opt.time_limit_seconds - spent, 1e-6);
  }
  out.result = se::plan_from(g, start, search_opt);
  for (domain::ActionId a : out.result.plan) out.plan.steps.push_back({g.action(a).schema, g.action(a).args, {}});
  out.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.scene_path = motion.scene_path;
  if (motion.checker) out.motion = motion.checker->stats();
  const se::SearchResult& r = out.result;
  const std::string plan_text = r.solved() ? translators::write_plan_pddl(*task, out.plan) : std::string();

  if (f.has("--output") && r.solved()) {
    if (!write_output_file(args.program, f.get("--output"), plan_text, f.has("--force"))) return exit_usage;
  }
  if (f.has("--json")) {
    std::cout << result_json(out, opt, *task, se::is_unit_cost(g)).dump(2) << "\n";
  } else {
    if (r.solved() && !f.has("--output")) std::cout << plan_text;
    std::cout << statistics_text(out);
  }
  if (r.solved()) return exit_ok;
  std::cerr << args.program << ": " << r.message(opt) << "\n";
  return exit_no;
}

const Registration reg{
    {"plan", "find a plan (A*, greedy best-first, weighted A*) and print it like Fast Downward", run_plan}};

}  // namespace
}  // namespace t2r::tools
