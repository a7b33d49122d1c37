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
#include "t2r/tools/plan_search.hpp"
#include "t2r/tools/read_watchdog.hpp"
#include "t2r/tools/start_state.hpp"
#include "t2r/tools/verdict_output.hpp"
#include "t2r/translators/load.hpp"
#include "t2r/translators/plan.hpp"

namespace t2r::tools {
namespace {

namespace se = engine::search;

// The usage text, with the heuristics listed from engine's table (se::heuristics()) between its two parts.
constexpr const char* k_usage_head =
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
    "--no-incremental computes every state's landmarks from scratch.\n";
constexpr const char* k_usage_tail =
    "; with --search gbfs a\n"
    "comma-separated list alternates between them (ff,lmcount is LAMA's pair). Greedy search takes a state's\n"
    "successors in the order of how they fit h_FF's relaxed plan (what they undo of it first, then what they enable).\n"
    "--from-state FILE starts from the true atoms listed in FILE (`in(Lettuce, Fridge)` per line; static facts\n"
    "come from the task); --prefix PLAN first executes a plan prefix. The plan is printed as Fast Downward does\n"
    "(`(pick ball1 rooma left)` lines, `; cost = N (unit cost)`) followed by the search statistics; -o writes the\n"
    "plan to PLANFILE instead (checked before the search: an existing PLANFILE is kept unless --force).\n"
    "--time-limit, --node-limit and --memory-limit end the search cleanly; 0, the default, sets no limit. The\n"
    "time and memory limits hold from the start of the command: reading and grounding the task stop at them too.\n"
    "Motion feasibility is checked as in `t2r validate`: when the task has a scene (--scene FILE, or\n"
    "scenes/<domain>.json beside the domain's folder), actions without a collision-free base or arm path are\n"
    "inapplicable where they are infeasible (checked at expansion, cached); --no-motion turns that off and\n"
    "--motion-budget-ms N sets the budget of one motion query (default 50). Heuristics ignore motion, so an optimal\n"
    "plan is optimal among the motion-feasible ones.\n"
    "Exit 0 plan found, 1 unsolvable or a limit reached (the reason is printed), 2 bad input.\n";

std::string usage_text() {
  return std::string(k_usage_head) + "--heuristic is " + se::heuristic_choices_text() + k_usage_tail;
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

int run_plan(const Args& args) {
  if (wants_help(args)) {
    std::cout << usage_text();
    return exit_ok;
  }
  const auto t0 = std::chrono::steady_clock::now();
  Answer answer(args);
  FlagSpec spec{{"--search", true},       {"--heuristic", true},         {"--weight", true},
                {"--time-limit", true},   {"--node-limit", true},        {"--memory-limit", true},
                {"--json", false},        {"--output", true, "-o"},      {"--force", false},
                {"--no-symmetry", false}, {"--no-stubborn-sets", false}, {"--no-incremental", false}};
  spec.insert(spec.end(), start_flag_spec().begin(), start_flag_spec().end());
  spec.insert(spec.end(), motion_flag_spec().begin(), motion_flag_spec().end());
  ParsedFlags f;
  se::SearchOptions opt;
  auto fail = [&](int rc) { return answer.finish(plan_error_json(opt), rc); };
  if (!parse_flags(args, spec, f, answer.usage())) return fail(exit_usage);
  if (f.positional.size() != 2) {
    answer.usage() << args.program << ": expected DOMAIN and PROBLEM\n" << usage_text();
    return fail(exit_usage);
  }
  if (!search_options(args, f, opt, answer.usage())) return fail(exit_usage);

  // Before the search, which may take a while, so a refusal loses no plan.
  if (f.has("--output") && !check_output_file(args.program, f.get("--output"), f.has("--force"), answer.usage()))
    return fail(exit_usage);

  // The limits hold from the start of the command, reading included.
  ReadWatchdog watch(deadline_of(opt, t0), opt.memory_limit_mb << 20, [&](ReadWatchdog::Limit limit) {
    return reading_limit_answer(args.program, opt, limit, t0, answer);
  });
  auto problem = translators::load_problem(f.positional[0], f.positional[1]);
  if (answer.report(problem.diagnostics())) return watch.finished(), fail(exit_usage);
  const auto& task = problem->task;

  StartFlags start_flags;
  domain::Diagnostics start_ds;
  const bool started = read_start_flags(f, *task, start_flags, start_ds);
  watch.finished();
  if (answer.report(start_ds) || !started) return fail(exit_usage);
  Outcome out;
  nlohmann::json doc;
  auto choose = [&] { return motion_choice(args, f, answer.usage()); };
  const int search_rc =
      plan_search(task, start_flags, f.positional[0], choose, opt, t0, args.program, answer, std::cerr, out, doc);
  if (search_rc == exit_usage || !out.searched) return answer.finish(std::move(doc), search_rc);
  const se::SearchResult& r = out.result;
  const std::string plan_text = r.solved() ? translators::write_plan_pddl(*task, out.plan) : std::string();

  if (f.has("--output") && r.solved()) {
    if (!write_output_file(args.program, f.get("--output"), plan_text, f.has("--force"), answer.usage()))
      return fail(exit_usage);
  }
  if (answer.json()) return answer.finish(std::move(doc), search_rc);
  if (r.solved() && !f.has("--output")) std::cout << plan_text;
  std::cout << statistics_text(out);
  return search_rc;
}

const Registration reg{
    {"plan", "find a plan (A*, greedy best-first, weighted A*) and print it like Fast Downward", run_plan}};

}  // namespace
}  // namespace t2r::tools
