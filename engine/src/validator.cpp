#include "t2r/engine/validator.hpp"

#include <algorithm>
#include <functional>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "t2r/domain/formula.hpp"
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

namespace {

// Why an ADL formula is false in a state, in the verifier's words: the false literals it comes down to, with the
// objects a quantifier was at ("blocked(s1) (for ?p = plane2)") and the alternatives none of which holds ("either
// clear(b) or holding(b)").
class FormulaExplainer {
 public:
  FormulaExplainer(const GroundedTask& task, const State& s, std::vector<ObjectId> binding)
      : m_task(task), m_s(s), m_binding(std::move(binding)) {}

  bool holds(const domain::Formula& f) {
    using FK = domain::Formula::Kind;
    switch (f.kind) {
      case FK::Literal: return literal_holds(f.literal);
      case FK::And: return std::all_of(f.parts.begin(), f.parts.end(), [&](const auto& p) { return holds(p); });
      case FK::Or: return std::any_of(f.parts.begin(), f.parts.end(), [&](const auto& p) { return holds(p); });
      case FK::Forall:
      case FK::Exists: {
        bool all = true, any = false;
        each_binding(f, [&] {
          const bool h = holds(f.parts[0]);
          all = all && h;
          any = any || h;
          return f.kind == FK::Forall ? all : !any;  // go on while undecided
        });
        return f.kind == FK::Forall ? all : any;
      }
    }
    return false;
  }

  // The reasons `f` (false) is false, appended to `out`; the false literals of a conjunction also to `literals`
  // (what would have to change; a disjunction has no single repair).
  void explain(const domain::Formula& f, const std::string& where, std::vector<std::string>& out,
               std::vector<GroundLiteral>* literals) {
    using FK = domain::Formula::Kind;
    switch (f.kind) {
      case FK::Literal:
        out.push_back(literal_text(f.literal) + where);
        if (literals && f.literal.kind == domain::Literal::Kind::Atom &&
            !m_task.domain().predicate(f.literal.predicate).derived)  // only the axioms make it hold
          literals->push_back(domain::ground_literal(f.literal, m_binding));
        return;
      case FK::And:
        for (const auto& p : f.parts)
          if (!holds(p)) explain(p, where, out, literals);
        return;
      case FK::Or: {
        // Alternatives only the task's static facts rule out cannot be made to hold: the others are the reason
        // (`(imply (includes ?o ?p) (made ?p))` fails for want of made(p2), not of not includes(o1, p2)).
        std::vector<const domain::Formula*> open;
        for (const auto& p : f.parts)
          if (!fixed(p)) open.push_back(&p);
        if (open.empty())
          for (const auto& p : f.parts) open.push_back(&p);
        if (open.size() == 1) return explain(*open.front(), where, out, literals);
        std::vector<std::string> alts;
        for (const auto* p : open) {
          std::vector<std::string> reasons;
          explain(*p, "", reasons, nullptr);
          alts.push_back(fmt::format("{}", fmt::join(reasons, " and ")));
        }
        out.push_back(alts.empty() ? "an empty 'or'" + where : fmt::format("({}){}", fmt::join(alts, " or "), where));
        return;
      }
      case FK::Forall: {
        std::size_t failing = 0;
        std::vector<std::string> first;
        std::string bound;
        each_binding(f, [&] {
          if (holds(f.parts[0])) return true;
          if (failing++ == 0) {
            bound = bound_text(f);
            explain(f.parts[0], "", first, literals);
          }
          return true;
        });
        const std::string at = fmt::format(
            " (for {}{})", bound,
            failing > 1 ? fmt::format(", and for {} other {}", failing - 1, f.vars.size() == 1 ? "object" : "binding")
                        : std::string());
        for (auto& r : first) out.push_back(r + at + where);
        return;
      }
      case FK::Exists: {
        std::vector<std::string> names;
        for (const auto& v : f.vars)
          names.push_back(fmt::format("?{} - {}", v.name, m_task.domain().type(v.type).name));
        std::size_t count = 0;
        each_binding(f, [&] {
          ++count;
          return true;
        });
        if (count == 0) {
          out.push_back(
              fmt::format("{} for some {} (there is no such object){}", body_text(f), fmt::join(names, ", "), where));
          return;
        }
        out.push_back(fmt::format("{} for some {} (false for each of the {}){}", body_text(f), fmt::join(names, ", "),
                                  count, where));
        return;
      }
    }
  }

 private:
  // Calls f() with each binding of the quantifier's variables (appended to m_binding) until it returns false.
  template <class F>
  void each_binding(const domain::Formula& q, F&& f) {
    const std::size_t base = m_binding.size();
    m_binding.resize(base + q.vars.size());
    bool go_on = true;
    std::function<void(std::size_t)> rec = [&](std::size_t i) {
      if (i == q.vars.size()) {
        go_on = f();
        return;
      }
      for (ObjectId o : m_task.task().objects_of(q.vars[i].type)) {
        m_binding[base + i] = o;
        rec(i + 1);
        if (!go_on) return;
      }
    };
    rec(0);
    m_binding.resize(base);
  }

  bool literal_holds(const domain::Literal& l) const {
    if (l.kind == domain::Literal::Kind::Equality) return (value(l.args[0]) == value(l.args[1])) != l.negated;
    return m_task.holds(domain::ground_literal(l, m_binding), m_s);
  }

  ObjectId value(const Term& t) const { return t.is_variable() ? m_binding[t.index] : t.object(); }

  std::string literal_text(const domain::Literal& l) const {
    if (l.kind == domain::Literal::Kind::Equality)
      return fmt::format("{} {} {}", m_task.task().object(value(l.args[0])).name, l.negated ? "!=" : "=",
                         m_task.task().object(value(l.args[1])).name);
    return shown_literal(m_task, domain::ground_literal(l, m_binding));
  }

  // "?p = plane2": the quantifier's variables as each_binding has bound them now.
  std::string bound_text(const domain::Formula& q) const {
    std::vector<std::string> parts;
    const std::size_t base = m_binding.size() - q.vars.size();
    for (std::size_t i = 0; i < q.vars.size(); ++i)
      parts.push_back(fmt::format("?{} = {}", q.vars[i].name, m_task.task().object(m_binding[base + i]).name));
    return fmt::format("{}", fmt::join(parts, ", "));
  }

  // Whether only static facts and equalities decide f: no action can change its truth.
  bool fixed(const domain::Formula& f) const {
    if (f.kind != domain::Formula::Kind::Literal)
      return std::all_of(f.parts.begin(), f.parts.end(), [&](const auto& p) { return fixed(p); });
    return f.literal.kind == domain::Literal::Kind::Equality || m_task.is_static_predicate(f.literal.predicate);
  }

  // The body of a quantifier in words, its own variables by name: "at(?b, rooma)".
  std::string body_text(const domain::Formula& q) const {
    std::vector<std::string> names;
    for (const auto& v : q.vars) names.push_back("?" + v.name);
    return formula_text(q.parts[0], m_binding.size(), names);
  }

  std::string formula_text(const domain::Formula& f, std::size_t bound, std::vector<std::string>& names) const {
    using FK = domain::Formula::Kind;
    switch (f.kind) {
      case FK::Literal: {
        const auto& l = f.literal;
        auto term = [&](const Term& t) {
          if (!t.is_variable()) return m_task.task().object(t.object()).name;
          if (t.index < bound) return m_task.task().object(m_binding[t.index]).name;
          return t.index - bound < names.size() ? names[t.index - bound] : std::string("?");
        };
        if (l.kind == domain::Literal::Kind::Equality)
          return fmt::format("{} {} {}", term(l.args[0]), l.negated ? "!=" : "=", term(l.args[1]));
        std::vector<std::string> args;
        for (const Term& t : l.args) args.push_back(term(t));
        return fmt::format("{}{}({})", l.negated ? "not " : "", m_task.domain().predicate(l.predicate).name,
                           fmt::join(args, ", "));
      }
      case FK::And:
      case FK::Or: {
        std::vector<std::string> parts;
        for (const auto& p : f.parts) parts.push_back(formula_text(p, bound, names));
        return fmt::format("({})", fmt::join(parts, f.kind == FK::And ? " and " : " or "));
      }
      case FK::Forall:
      case FK::Exists: {
        std::vector<std::string> vars;
        for (const auto& v : f.vars) {
          names.push_back("?" + v.name);
          vars.push_back("?" + v.name);
        }
        std::string body = formula_text(f.parts[0], bound, names);
        names.resize(names.size() - f.vars.size());
        return fmt::format("({} {}: {})", f.kind == FK::Forall ? "for all" : "for some", fmt::join(vars, ", "), body);
      }
    }
    return "";
  }

  const GroundedTask& m_task;
  const State& m_s;
  std::vector<ObjectId> m_binding;
};

}  // namespace

std::string shown_literal(const GroundedTask& task, const GroundLiteral& l) {
  std::string s = task.task().to_string(l);
  if (task.domain().predicate(l.atom.predicate).derived) s += " (derived)";
  return s;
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
      text.push_back(shown_literal(task, g));
      if (!task.domain().predicate(g.atom.predicate).derived) literals.push_back(std::move(g));  // axioms decide it
    }
  }
  if (schema.precondition.formulas.empty() || call.args.size() != schema.params.size()) return;
  FormulaExplainer explainer(task, s, call.args);
  for (const auto& f : schema.precondition.formulas)
    if (!explainer.holds(f)) explainer.explain(f, "", text, &literals);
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
    if (!task.holds(l, s)) out.push_back(shown_literal(task, l));
  }
  return out;
}

namespace {

// The simulation over any plan with size() and operator[] (a call per step); id(i) is step i's ground action as the
// plan was resolved (the first of its variants), none when the grounding does not have it.
template <class PlanT, class IdOf>
ValidationResult simulate(const GroundedTask& task, const State& start, const PlanT& plan, IdOf id_of,
                          const ValidationOptions& options) {
  ValidationResult r;
  r.steps = plan.size();
  State cur = start;
  State next = start;
  Schedule schedule(options.interferences);
  for (std::size_t i = 0; i < plan.size(); ++i) {
    schedule.fire(task, i, options.first_step + i, cur, r.changes);
    ActionId a = id_of(i);
    if (a.valid() && !task.is_applicable(a, cur)) a = task.find_action(plan[i].schema, plan[i].args, cur);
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
      task.apply(ga, cur, cur);
      r.cost += ga.cost;
      ++r.executed;
      continue;
    }
    next = cur;
    task.apply(ga, cur, next);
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

}  // namespace

ValidationResult validate_plan(const GroundedTask& task, const State& start, const std::vector<ActionCall>& plan,
                               const ValidationOptions& options) {
  // Resolve every step first so the simulation is only bit operations.
  std::vector<ActionId> ids(plan.size());
  for (std::size_t i = 0; i < plan.size(); ++i) ids[i] = task.find_action(plan[i].schema, plan[i].args);
  return simulate(
      task, start, plan, [&](std::size_t i) { return ids[i]; }, options);
}

ValidationResult validate_plan(const GroundedTask& task, const State& start, const IndexedPlan& plan,
                               const ValidationOptions& options) {
  std::vector<ActionId> ids(plan.calls.size());
  for (std::size_t c = 0; c < plan.calls.size(); ++c)
    ids[c] = task.find_action(plan.calls[c].schema, plan.calls[c].args);
  return simulate(
      task, start, plan, [&](std::size_t i) { return ids[plan.steps[i]]; }, options);
}

}  // namespace t2r::engine
