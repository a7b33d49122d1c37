#include "t2r/engine/plan_verifier.hpp"

#include <fmt/format.h>

namespace t2r::engine {

namespace {

std::string with_groups(const domain::Domain& d, domain::TypeId t) {
  std::vector<std::string> gs;
  for (domain::TypeId g : d.groups_of(t)) gs.push_back(d.type(g).name);
  return gs.empty() ? d.type(t).name : fmt::format("{} ({})", d.type(t).name, fmt::join(gs, ", "));
}

std::vector<std::string> declaring_groups(const domain::Domain& d, SchemaId op) {
  std::vector<std::string> out;
  for (const auto& decl : d.declarations()) {
    for (SchemaId s : decl.operations) {
      if (s == op) out.push_back(d.type(decl.group).name);
    }
  }
  return out;
}

}  // namespace

const char* to_string(VerifyVerdict v) {
  switch (v) {
    case VerifyVerdict::Valid: return "valid";
    case VerifyVerdict::Undeclared: return "operation not declared";
    case VerifyVerdict::StepFailed: return "step not executable";
    case VerifyVerdict::GoalNotSatisfied: return "goal not satisfied";
  }
  return "?";
}

const char* verdict_id(VerifyVerdict v) {
  switch (v) {
    case VerifyVerdict::Valid: return "valid";
    case VerifyVerdict::Undeclared: return "undeclared";
    case VerifyVerdict::StepFailed: return "step_failed";
    case VerifyVerdict::GoalNotSatisfied: return "goal_not_satisfied";
  }
  return "?";
}

namespace {

template <class PlanT>
std::string describe(const GroundedTask& task, const PlanT& plan, const ValidationResult& r) {
  switch (r.verdict) {
    case PlanVerdict::Valid:
      return fmt::format("Plan valid: {} step{}, cost {}, the goal holds.", r.steps, r.steps == 1 ? "" : "s", r.cost);
    case PlanVerdict::StepFailed: {
      const StepFailure& f = r.failure;
      std::string action = f.action.empty() && f.step < plan.size() ? call_name(task, plan[f.step]) : f.action;
      std::string s = fmt::format("Plan failed to execute: step {}, {}, ", f.step + 1, action);
      if (!f.unsatisfied.empty()) {
        s += "is not executable: " + unsatisfied_text(f.unsatisfied);
        if (!f.repair.empty()) {
          std::vector<std::string> advice;
          for (const auto& l : f.repair) {
            GroundLiteral want = l;
            advice.push_back(
                fmt::format("{} to {}", task.task().to_string(want.atom), want.negated ? "false" : "true"));
          }
          s += fmt::format(" (it needs: set {})", fmt::join(advice, ", set "));
        }
        s += ".";
      } else if (!f.undefined_cost.empty()) {
        s += fmt::format("cannot be applied: its cost {} has no value in the task.", f.undefined_cost);
      } else if (!f.check_reason.empty()) {
        s += fmt::format("cannot be carried out: {}.", f.check_reason);
      } else {
        s += "is not executable.";
      }
      return s;
    }
    case PlanVerdict::GoalNotSatisfied:
      return fmt::format("Goal not satisfied after {} step{}: {}.", r.steps, r.steps == 1 ? "" : "s",
                         unsatisfied_text(r.unmet_goals));
  }
  return "";
}

}  // namespace

std::string describe_validation(const GroundedTask& task, const std::vector<ActionCall>& plan,
                                const ValidationResult& r) {
  return describe(task, plan, r);
}

std::string describe_validation(const GroundedTask& task, const IndexedPlan& plan, const ValidationResult& r) {
  return describe(task, plan, r);
}

std::vector<std::string> describe_changes(const std::vector<FiredChange>& changes, std::size_t steps,
                                          std::string_view step_word) {
  std::vector<std::string> out;
  for (const FiredChange& c : changes) {
    std::string at = c.before_step < steps ? fmt::format("before {} {}", step_word, c.before_step + 1)
                     : steps > 0           ? fmt::format("after {} {}", step_word, steps)
                                           : std::string("at the start");
    out.push_back(fmt::format("Change {}: {}", at, c.text));
  }
  return out;
}

namespace {

template <class PlanT, class RangeOf>
Verification verify(const GroundedTask& task, const State& start, const PlanT& plan, const VerifyOptions& options,
                    RangeOf range_of) {
  Verification v;
  const domain::Domain& d = task.domain();
  std::vector<std::string> lines;
  if (options.require_declared) {
    for (std::size_t i = 0; i < plan.size(); ++i) {
      const ActionCall& c = plan[i];
      if (c.args.empty()) continue;
      domain::TypeId t = task.task().object(c.args[0]).type;
      if (d.operation_declared_for(c.schema, t)) continue;
      std::vector<std::string> gs = declaring_groups(d, c.schema);
      std::string msg = fmt::format("step {}, {}: '{}' is not declared for {}, which is {}", i + 1, call_name(task, c),
                                    d.schema(c.schema).name, task.task().object(c.args[0]).name, with_groups(d, t));
      auto& diag = v.diagnostics.error("E403", msg, range_of(i));
      diag.note(gs.empty()
                    ? fmt::format("no operation declaration names '{}'", d.schema(c.schema).name)
                    : fmt::format("the domain declares '{}' for {}", d.schema(c.schema).name, fmt::join(gs, ", ")));
      lines.push_back(fmt::format("Operation not allowed: {} ({}).", msg, diag.notes.back().message));
      v.verdict = VerifyVerdict::Undeclared;
    }
  }
  v.validation = validate_plan(task, start, plan, options.validation);
  const ValidationResult& r = v.validation;
  std::string verdict = describe(task, plan, r);
  if (r.verdict == PlanVerdict::StepFailed) {
    v.diagnostics.error("E401", verdict, range_of(r.failure.step));
    if (v.verdict == VerifyVerdict::Valid) v.verdict = VerifyVerdict::StepFailed;
  } else if (r.verdict == PlanVerdict::GoalNotSatisfied) {
    v.diagnostics.error("E402", verdict, plan.empty() ? domain::SourceRange{} : range_of(plan.size() - 1));
    if (v.verdict == VerifyVerdict::Valid) v.verdict = VerifyVerdict::GoalNotSatisfied;
  }
  if (v.verdict != VerifyVerdict::Valid || r.verdict == PlanVerdict::Valid) lines.push_back(verdict);
  if (v.verdict == VerifyVerdict::Undeclared && r.verdict == PlanVerdict::Valid) {
    lines.back() = "Apart from that, the plan executes and reaches the goal.";
  }
  v.text = fmt::format("{}", fmt::join(lines, "\n"));
  return v;
}

}  // namespace

Verification verify_plan(const GroundedTask& task, const State& start, const std::vector<ActionCall>& plan,
                         const VerifyOptions& options, const std::vector<domain::SourceRange>* step_ranges) {
  return verify(task, start, plan, options, [&](std::size_t i) {
    return step_ranges && i < step_ranges->size() ? (*step_ranges)[i] : domain::SourceRange{};
  });
}

Verification verify_plan(const GroundedTask& task, const State& start, const IndexedPlan& plan,
                         const VerifyOptions& options, const std::function<domain::SourceRange(std::size_t)>& step_range) {
  return verify(task, start, plan, options,
                [&](std::size_t i) { return step_range ? step_range(i) : domain::SourceRange{}; });
}

}  // namespace t2r::engine
