#include "t2r/engine/validator.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "t2r/engine/episode/interference.hpp"

namespace t2r::engine {

using domain::Literal;
using domain::Term;

namespace {

// The options' scheduled changes, each firing at most once (as in the executor's episode).
class Schedule {
 public:
  explicit Schedule(const std::vector<domain::Interference>& changes) : m_changes(changes), m_fired(changes.size()) {}

  // Fires, before plan step `k`, every change whose trigger holds in `s`; all are judged before any is applied.
  void fire(const GroundedTask& task, std::size_t k, std::size_t executed, State& s, std::vector<FiredChange>& out) {
    std::vector<std::size_t> firing;
    for (std::size_t i = 0; i < m_changes.size(); ++i)
      if (!m_fired[i] && trigger_fires(task, m_changes[i], executed, s)) firing.push_back(i);
    for (std::size_t i : firing) {
      m_fired[i] = true;
      FiredChange c{k, m_changes[i].name, describe_change(task, m_changes[i]), {}};
      c.ignored = apply_interference(task, m_changes[i], s);
      out.push_back(std::move(c));
    }
  }

 private:
  const std::vector<domain::Interference>& m_changes;
  std::vector<char> m_fired;
};

}  // namespace

std::string call_name(const GroundedTask& task, const ActionCall& call) {
  std::string s = task.domain().schema(call.schema).name + "(";
  for (std::size_t i = 0; i < call.args.size(); ++i) {
    if (i) s += ", ";
    s += task.task().object(call.args[i]).name;
  }
  return s + ")";
}

void unsatisfied_preconditions(const GroundedTask& task, const ActionCall& call, const State& s,
                               std::vector<std::string>& text, std::vector<GroundLiteral>& literals) {
  const auto& schema = task.domain().schema(call.schema);
  auto resolve = [&](const Term& t) { return t.is_variable() ? call.args[t.index] : t.object(); };
  for (const Literal& l : schema.precondition.literals) {
    if (l.kind == Literal::Kind::Equality) {
      ObjectId a = resolve(l.args[0]), b = resolve(l.args[1]);
      if ((a == b) == l.negated) {
        text.push_back(
            fmt::format("{} {} {}", task.task().object(a).name, l.negated ? "!=" : "=", task.task().object(b).name));
      }
      continue;
    }
    GroundLiteral g{l.negated, GroundAtom{l.predicate, {}}};
    for (const Term& t : l.args) g.atom.args.push_back(resolve(t));
    if (!task.holds(g, s)) {
      text.push_back(task.task().to_string(g));
      literals.push_back(std::move(g));
    }
  }
}

std::string unsatisfied_text(const std::vector<std::string>& literals) {
  constexpr std::size_t shown = 10;
  if (literals.size() <= shown)
    return fmt::format("{} {} not hold", fmt::join(literals, ", "), literals.size() == 1 ? "does" : "do");
  return fmt::format("{} and {} more do not hold", fmt::join(literals.begin(), literals.begin() + shown, ", "),
                     literals.size() - shown);
}

std::string cost_term(const domain::Task& task, const ActionCall& call) {
  const auto& schema = task.domain().schema(call.schema);
  if (!schema.cost_function.valid()) return "";
  std::string term = "(" + task.domain().function(schema.cost_function).name;
  for (const Term& t : schema.cost_args)
    term += " " + task.object(t.is_variable() ? call.args[t.index] : t.object()).name;
  return term + ")";
}

std::vector<std::string> unmet_goals(const GroundedTask& task, const State& s) {
  std::vector<std::string> out;
  for (const auto& l : task.task().goal()) {
    if (!task.holds(l, s)) out.push_back(task.task().to_string(l));
  }
  return out;
}

ValidationResult validate_plan(const GroundedTask& task, const State& start, const std::vector<ActionCall>& plan,
                               const ValidationOptions& options) {
  ValidationResult r;
  r.steps = plan.size();
  // Resolve every step first so the loop below is only bit operations.
  std::vector<ActionId> ids(plan.size());
  for (std::size_t i = 0; i < plan.size(); ++i) ids[i] = task.find_action(plan[i].schema, plan[i].args);

  State cur = start;
  State next = start;
  Schedule schedule(options.interferences);
  for (std::size_t i = 0; i < plan.size(); ++i) {
    schedule.fire(task, i, options.first_step + i, cur, r.changes);
    ActionId a = ids[i];
    if (!a.valid() || !task.is_applicable(a, cur)) {
      r.verdict = PlanVerdict::StepFailed;
      r.failure.step = i;
      r.failure.action = call_name(task, plan[i]);
      unsatisfied_preconditions(task, plan[i], cur, r.failure.unsatisfied, r.failure.repair);
      // Not grounded although applicable: its cost function may have no value here.
      if (!a.valid() && plan[i].args.size() == task.domain().schema(plan[i].schema).params.size() &&
          !task.task().action_cost(plan[i].schema, plan[i].args))
        r.failure.undefined_cost = cost_term(task.task(), plan[i]);
      r.final_state = std::move(cur);
      return r;
    }
    StepCheckResult check;
    if (options.check) {
      check = options.check(cur, a);
      if (check.status == StepCheckResult::Status::Failed ||
          (check.status == StepCheckResult::Status::Unknown && options.unknown_is_failure)) {
        r.verdict = PlanVerdict::StepFailed;
        r.failure.step = i;
        r.failure.action = call_name(task, plan[i]);
        r.failure.check_reason = check.reason;
        r.failure.check_unknown = check.status == StepCheckResult::Status::Unknown;
        r.final_state = std::move(cur);
        return r;
      }
      if (check.status == StepCheckResult::Status::Unknown) ++r.unknown_checks;
    }
    const GroundAction& ga = task.action(a);
    if (!options.trace) {
      GroundedTask::apply(ga, cur, cur);
      r.cost += ga.cost;
      ++r.executed;
      continue;
    }
    next = cur;
    GroundedTask::apply(ga, cur, next);
    {
      StepTrace t;
      t.action = task.action_name(a);
      t.check = std::move(check);
      const auto& before = cur.words();
      const auto& after = next.words();
      for (std::size_t w = 0; w < before.size(); ++w) {
        std::uint64_t added = after[w] & ~before[w], deleted = before[w] & ~after[w];
        for (std::size_t b = 0; b < 64; ++b) {
          auto id = AtomId{static_cast<std::uint32_t>(w * 64 + b)};
          if ((added >> b) & 1u) t.added.push_back(id);
          if ((deleted >> b) & 1u) t.deleted.push_back(id);
        }
      }
      r.trace.push_back(std::move(t));
    }
    r.cost += ga.cost;
    ++r.executed;
    cur = next;
  }
  if (options.fire_after_last_step) schedule.fire(task, plan.size(), options.first_step + plan.size(), cur, r.changes);
  if (!task.is_goal(cur)) {
    r.verdict = PlanVerdict::GoalNotSatisfied;
    r.unmet_goals = unmet_goals(task, cur);
  }
  r.final_state = std::move(cur);
  return r;
}

}  // namespace t2r::engine
