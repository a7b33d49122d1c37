// t2r validate DOMAIN PROBLEM PLAN: simulate a plan and explain the first failure, like VAL but clearer.
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "t2r/engine/grounding.hpp"
#include "t2r/engine/validator.hpp"
#include "t2r/tools/command.hpp"
#include "t2r/tools/flags.hpp"
#include "t2r/tools/motion_flags.hpp"
#include "t2r/tools/output.hpp"
#include "t2r/translators/load.hpp"

namespace t2r::tools {
namespace {

constexpr const char* usage =
    "usage: t2r validate DOMAIN PROBLEM PLAN [--verbose] [--json] [--format auto|pddl|paper|json]\n"
    "\n"
    "Simulates PLAN from the initial state of PROBLEM. DOMAIN and PROBLEM are native (.t2r/.task) or PDDL files,\n"
    "detected by content. PLAN is in PDDL plan format `(pick apple table)`, the paper's notation `Pick(Apple, Table)`\n"
    "or a JSON list.\n"
    "  -v, --verbose   print the state change of every step\n"
    "      --json      print the verdict as a JSON document\n"
    "      --format F  the plan's format (default: detected)\n"
    "      --scene FILE          check motion feasibility of every step in this scene (default: scenes/<domain>.json\n"
    "                            beside the domain's folder, when it exists)\n"
    "      --no-motion           no motion checks\n"
    "      --motion-budget-ms N  time budget of one motion query (default 50)\n"
    "Exit codes: 0 valid, 1 invalid (a step fails or the goal is not reached), 2 bad input.\n";

std::string step_location(const translators::Plan& plan, std::size_t i) {
  return i < plan.steps.size() ? domain::location_string(plan.steps[i].range) : std::string{};
}

nlohmann::json to_json(const engine::GroundedTask& g, const translators::Plan& plan,
                       const engine::ValidationResult& r) {
  nlohmann::json j;
  j["valid"] = r.valid();
  j["verdict"] = r.verdict == engine::PlanVerdict::Valid        ? "valid"
                 : r.verdict == engine::PlanVerdict::StepFailed ? "step_failed"
                                                                : "goal_not_satisfied";
  j["steps"] = r.steps;
  j["executed"] = r.executed;
  j["cost"] = r.cost;
  if (r.verdict == engine::PlanVerdict::StepFailed) {
    nlohmann::json f;
    f["step"] = r.failure.step + 1;
    f["action"] = r.failure.action;
    f["location"] = step_location(plan, r.failure.step);
    f["unsatisfied"] = r.failure.unsatisfied;
    nlohmann::json repair = nlohmann::json::array();
    for (const auto& l : r.failure.repair)
      repair.push_back({{"atom", g.task().to_string(l.atom)}, {"set_to", l.negated ? false : true}});
    f["repair"] = repair;
    if (!r.failure.check_reason.empty()) f["motion"] = r.failure.check_reason;
    if (!r.failure.undefined_cost.empty()) f["undefined_cost"] = r.failure.undefined_cost;
    j["failure"] = f;
  }
  j["unmet_goals"] = r.unmet_goals;
  if (!r.trace.empty()) {
    nlohmann::json t = nlohmann::json::array();
    for (const auto& s : r.trace) {
      nlohmann::json step;
      step["action"] = s.action;
      step["added"] = nlohmann::json::array();
      step["deleted"] = nlohmann::json::array();
      for (auto a : s.added) step["added"].push_back(g.atom_name(a));
      for (auto a : s.deleted) step["deleted"].push_back(g.atom_name(a));
      t.push_back(step);
    }
    j["trace"] = t;
  }
  return j;
}

void print_text(const engine::GroundedTask& g, const translators::Plan& plan, const engine::ValidationResult& r,
                bool verbose) {
  if (verbose) {
    for (std::size_t i = 0; i < r.trace.size(); ++i) {
      std::cout << fmt::format("step {}: {}\n", i + 1, r.trace[i].action);
      for (auto a : r.trace[i].added) std::cout << "  + " << g.atom_name(a) << "\n";
      for (auto a : r.trace[i].deleted) std::cout << "  - " << g.atom_name(a) << "\n";
    }
  }
  switch (r.verdict) {
    case engine::PlanVerdict::Valid:
      std::cout << fmt::format("Plan valid: {} step(s), cost {}; goal reached.\n", r.steps, r.cost);
      break;
    case engine::PlanVerdict::StepFailed: {
      std::cout << fmt::format("Plan failed to execute at step {} (1-based): {}\n", r.failure.step + 1,
                               r.failure.action);
      std::string where = step_location(plan, r.failure.step);
      if (!where.empty()) std::cout << "  at " << where << "\n";
      for (const auto& u : r.failure.unsatisfied) std::cout << "  unsatisfied precondition: " << u << "\n";
      for (const auto& l : r.failure.repair)
        std::cout << fmt::format("  repair: set {} to {}\n", g.task().to_string(l.atom), l.negated ? "false" : "true");
      if (!r.failure.undefined_cost.empty())
        std::cout << "  its cost " << r.failure.undefined_cost << " has no value in the initial state\n";
      if (!r.failure.check_reason.empty())
        std::cout << (r.failure.check_unknown ? "  motion undecided: " : "  motion infeasible: ")
                  << r.failure.check_reason << "\n";
      break;
    }
    case engine::PlanVerdict::GoalNotSatisfied:
      std::cout << fmt::format("Goal not satisfied after {} step(s):\n", r.executed);
      for (const auto& u : r.unmet_goals) std::cout << "  unmet goal: " << u << "\n";
      break;
  }
}

int run_validate(const Args& args) {
  if (wants_help(args)) {
    std::cout << usage;
    return exit_ok;
  }
  FlagSpec spec{{"--verbose", false, "-v"}, {"--json", false}, {"--format", true}};
  spec.insert(spec.end(), motion_flag_spec().begin(), motion_flag_spec().end());
  ParsedFlags f;
  if (!parse_flags(args, spec, f, std::cerr)) return exit_usage;
  if (f.positional.size() != 3) {
    std::cerr << args.program << ": expected DOMAIN PROBLEM PLAN\n" << usage;
    return exit_usage;
  }
  translators::PlanFormat format = translators::PlanFormat::Auto;
  std::string fs = f.get("--format", "auto");
  if (fs == "pddl")
    format = translators::PlanFormat::Pddl;
  else if (fs == "paper")
    format = translators::PlanFormat::Paper;
  else if (fs == "json")
    format = translators::PlanFormat::Json;
  else if (fs != "auto") {
    std::cerr << args.program << ": unknown plan format '" << fs << "' (auto, pddl, paper, json)\n";
    return exit_usage;
  }

  auto problem = translators::load_problem(f.positional[0], f.positional[1]);
  if (report(problem.diagnostics())) return exit_usage;
  auto plan = translators::load_plan(f.positional[2], *problem->task, format);
  if (report(plan.diagnostics())) return exit_usage;

  engine::GroundingOptions gopt;
  gopt.may_change = problem->task->interference_atoms();
  auto grounded = engine::ground(problem->task, gopt);
  if (report(grounded.diagnostics())) return exit_usage;

  std::vector<engine::ActionCall> calls;
  for (const auto& s : plan->steps) calls.push_back({s.schema, s.args});
  MotionSetup motion;
  if (int rc = setup_motion(args, f, f.positional[0], grounded.value(), motion); rc != exit_ok) return rc;
  engine::ValidationOptions vopt;
  vopt.trace = f.has("--verbose");
  if (motion.checker) {
    const engine::GroundedTask& g = grounded.value();
    vopt.check = [&](const engine::State& s, engine::ActionId a) {
      engine::MotionVerdict v = motion.checker->check(g, s, a);
      using S = engine::StepCheckResult::Status;
      S st = v.status == engine::MotionStatus::Feasible     ? S::Ok
             : v.status == engine::MotionStatus::Infeasible ? S::Failed
                                                            : S::Unknown;
      return engine::StepCheckResult{st, v.reason};
    };
  }
  auto result = engine::validate_plan(grounded.value(), grounded->initial_state(), calls, vopt);
  if (f.has("--json")) {
    auto j = to_json(grounded.value(), plan.value(), result);
    j["motion"] = motion.scene_path.empty() ? nlohmann::json(nullptr) : nlohmann::json(motion.scene_path);
    std::cout << j.dump(2) << "\n";
  } else {
    print_text(grounded.value(), plan.value(), result, f.has("--verbose"));
    if (!motion.scene_path.empty()) {
      std::cout << "Motion checked in " << motion.scene_path;
      if (result.unknown_checks) std::cout << "; " << result.unknown_checks << " step(s) undecided within the budget";
      std::cout << ".\n";
    }
  }
  return result.valid() ? exit_ok : exit_no;
}

const Registration reg{{"validate", "simulate a plan and explain why it fails", run_validate}};

}  // namespace
}  // namespace t2r::tools
