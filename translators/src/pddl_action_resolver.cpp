// The body of a PDDL action resolved into its schema: parameters, precondition, effects (forall, when) and cost.
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "literal_resolver.hpp"
#include "pddl_formula.hpp"
#include "pddl_resolve.hpp"
#include "t2r/domain/names.hpp"

namespace t2r::translators::pddl {

using domain::Diagnostic;
using domain::Diagnostics;
using domain::Domain;
using domain::Effect;
using domain::FunctionId;
using domain::Literal;
using domain::ObjectId;
using domain::Parameter;
using domain::PredicateId;
using domain::Schema;
using domain::to_lower;
using domain::TypeId;
using K = Formula::Kind;

namespace {

// Schema literals and cost functions: the PDDL reader's note at the declaration.
const Wording k_wording{.declared_note = "declared here"};

bool same_vars(const std::vector<Parameter>& a, const std::vector<Parameter>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](const Parameter& x, const Parameter& y) { return x.name == y.name && x.type == y.type; });
}

// Variables in scope: the schema's parameters, then the variables of the enclosing foralls.
struct Scope {
  std::vector<Parameter> vars;

  std::optional<std::uint32_t> find(std::string_view name) const {
    for (std::size_t i = vars.size(); i-- > 0;) {
      if (to_lower(vars[i].name) == to_lower(name)) return static_cast<std::uint32_t>(i);
    }
    return std::nullopt;
  }
};

class ActionResolver {
 public:
  ActionResolver(const Action& a, Schema& s, const ActionContext& c)
      : m_a(a), m_s(s), m_c(c), m_lits(c.builder.partial(), c.builder.diagnostics(), k_wording) {}

  void run() {
    report(m_a.findings, diags());
    report(m_a.params.findings, diags());
    Scope scope;
    for (const auto& tn : m_a.params.names) {
      TypeId t = resolve_type(tn.type);
      if (!t.valid()) t = Domain::object_type();  // reported; keep going to find more errors
      if (scope.find(tn.name.text.substr(1)))
        diags().error("E201", fmt::format("duplicate parameter '{}' of '{}'", tn.name.text, m_s.name), tn.name.range);
      scope.vars.push_back(Parameter{tn.name.text.substr(1), t});
    }
    if (m_a.precondition) {
      retype_by_type_predicates(*m_a.precondition, scope, 0);
      condition(*m_a.precondition, scope, m_s.precondition, m_a.precondition_word);
    }
    m_s.params = scope.vars;
    if (m_a.effect) {
      std::vector<Effect> effects;
      effect(*m_a.effect, scope, {}, {}, effects, m_s, true);
      m_s.effects = std::move(effects);
    }
    if (!m_saw_cost && m_c.costs_declared) m_s.cost = 0;  // PDDL: without an increase it costs nothing
  }

 private:
  Diagnostics& diags() { return m_c.builder.diagnostics(); }
  const Domain& d() const { return m_c.builder.partial(); }
  TypeId resolve_type(const pddl::TypeRef& t) { return pddl::resolve_type(d(), t, diags()); }

  // `(is-sliceable ?x)` written by write_pddl_domain for a group that the PDDL type tree cannot express: the
  // variable gets the group back as its type and the literal is dropped (see literal()).
  void retype_by_type_predicates(const Formula& c, Scope& scope, std::size_t first_var) {
    if (m_c.type_predicates.empty()) return;
    if (c.kind == K::And) {
      for (const Formula& p : c.parts) retype_by_type_predicates(p, scope, first_var);
      return;
    }
    if (!c.has_head() || c.items != 2 || c.args[0].list) return;
    auto it = m_c.type_predicates.find(to_lower(c.head.text));
    if (it == m_c.type_predicates.end()) return;
    const std::string& arg = c.args[0].name.text;
    auto v = scope.find(arg.size() > 1 ? arg.substr(1) : std::string());
    if (arg[0] == '?' && v && *v >= first_var) scope.vars[*v].type = it->second;
  }

  std::optional<std::pair<domain::Term, TypeId>> term(const Term& e, const Scope& scope) {
    if (e.list) {
      diags().error("E153", fmt::format("expected a variable or constant, found {}", shown(e)), e.name.range);
      return std::nullopt;
    }
    const std::string& text = e.name.text;
    if (text[0] == '?') {
      auto v = scope.find(text.substr(1));
      if (!v) {
        auto& diag = diags().error("E207", fmt::format("undefined variable '{}'", text), e.name.range);
        std::vector<std::string> names;
        for (const auto& p : scope.vars) names.push_back(fmt::format("?{}", p.name));
        note_did_you_mean(diag, text, names);
        return std::nullopt;
      }
      return std::make_pair(domain::Term::variable(*v), scope.vars[*v].type);
    }
    ObjectId c = d().find_constant(text);
    if (!c.valid()) {
      auto& diag = diags().error(
          "E207", fmt::format("unknown constant '{}' (a domain may only name its :constants)", text), e.name.range);
      std::vector<std::string> names;
      for (const auto& k : d().constants()) names.push_back(k.name);
      note_did_you_mean(diag, text, names);
      return std::nullopt;
    }
    return std::make_pair(domain::Term::constant(c), d().constants()[c.index()].type);
  }

  // `(p t...)`, `(= a b)` and their negations. Returns false when the literal was dropped or is wrong.
  bool literal(const Formula& e, const Scope& scope, bool negated, Literal& out, const char* where, bool in_effect) {
    if (e.kind == K::Not) {
      if (e.items != 2 || !e.parts[0].is_list()) {
        diags().error("E153", "'not' takes exactly one literal", e.range);
        return false;
      }
      return literal(e.parts[0], scope, !negated, out, where, in_effect);
    }
    if (!e.has_head()) {
      diags().error("E153",
                    fmt::format("expected a literal such as '(at ?b ?r)' in the {}, found {}", where, e.shown()),
                    e.range);
      return false;
    }
    std::vector<std::pair<domain::Term, TypeId>> args;
    bool ok = true;
    for (const auto& a : e.args) {
      auto t = term(a, scope);
      if (!t) {
        ok = false;
        continue;
      }
      args.push_back(*t);
    }
    if (e.kind == K::Equal) {
      if (in_effect) {
        diags().error("E209", "an effect cannot be an equality", e.range);
        return false;
      }
      if (e.items != 3) {
        diags().error("E205", fmt::format("'=' takes 2 arguments, {} given", e.items - 1), e.range);
        return false;
      }
      if (!ok) return false;
      out = Literal{Literal::Kind::Equality, negated, PredicateId::none(), {args[0].first, args[1].first}};
      return true;
    }
    if (m_c.type_predicates.count(to_lower(e.head.text))) return false;  // handled by retype_by_type_predicates
    Diagnostic* unknown = nullptr;
    PredicateId p = m_lits.predicate(e.head.text, e.head.range, &unknown);
    if (!p.valid()) {
      if (d().find_type(e.head.text).valid())
        unknown->note(fmt::format("'{}' is a type; use a typed parameter instead of a type predicate", e.head.text));
      return false;
    }
    const Signature sig = m_lits.of(p);
    if (!m_lits.arity_fits(sig, e.args.size(), e.range)) return false;
    if (!ok) return false;
    std::vector<Argument> typed;
    for (std::size_t i = 0; i < args.size(); ++i)
      typed.push_back({args[i].second, e.args[i].name.text, e.args[i].name.range});
    if (!m_lits.arguments_fit(sig, typed, TypeMatch::Possible)) return false;
    std::vector<domain::Term> terms;
    for (const auto& a : args) terms.push_back(a.first);
    out = Literal{Literal::Kind::Atom, negated, p, std::move(terms)};
    return true;
  }

  // A condition: its literals, and (ADL) its other conjuncts as formulas in negation normal form.
  void condition(const Formula& c, const Scope& scope, domain::Condition& out, const char* where) {
    Scope inner = scope;
    FormulaContext cx{diags(), inner.vars, [&](const TypeRef& t) { return variable_type(t); },
                      [&](const Formula& e, bool negated) -> std::optional<domain::Formula> {
                        Literal l;
                        if (literal(e, inner, negated, l, where, false))
                          return domain::Formula{domain::Formula::Kind::Literal, std::move(l), {}, {}};
                        if (e.has_head() && m_c.type_predicates.count(to_lower(e.head.text)))
                          return domain::Formula{domain::Formula::Kind::And, {}, {}, {}};  // a retyping, true
                        return std::nullopt;
                      },
                      where};
    auto f = to_nnf(c, cx);
    if (f) add_conjunct(std::move(*f), out);
  }

  TypeId variable_type(const TypeRef& t) {
    TypeId id = resolve_type(t);
    return id.valid() ? id : Domain::object_type();  // reported; keep going to find more errors
  }

  void forall_effect(const Formula& e, Scope& scope, const std::vector<Literal>& when, std::vector<Effect>& out,
                     Schema& s) {
    if (e.items != 3 || !e.parts[0].is_list()) {
      diags().error("E153", "expected '(forall (?x - type ...) effect)'", e.range);
      return;
    }
    report(e.vars->findings, diags());
    Scope inner = scope;
    for (const auto& tn : e.vars->names) {
      TypeId t = resolve_type(tn.type);
      if (!t.valid()) t = Domain::object_type();
      inner.vars.push_back(Parameter{tn.name.text.substr(1), t});
    }
    std::size_t first = scope.vars.size();
    // Type predicates of the forall's own variables sit in its when-condition.
    const Formula& body = e.parts[1];
    if (body.kind == K::When && body.items == 3) retype_by_type_predicates(body.parts[0], inner, first);
    std::vector<Parameter> vars(inner.vars.begin() + static_cast<std::ptrdiff_t>(s.params.size()), inner.vars.end());
    std::size_t saved = m_forall_start;
    m_forall_start = out.size();
    effect(body, inner, vars, when, out, s, false);
    m_forall_start = saved;
  }

  // Flattens an effect into the model's Effects: consecutive plain literals share one unconditional Effect; each
  // `when` (under its foralls) is an Effect of its own.
  void effect(const Formula& e, Scope& scope, const std::vector<Parameter>& forall, const std::vector<Literal>& when,
              std::vector<Effect>& out, Schema& s, bool top) {
    if (e.kind == K::Empty) return;
    if (e.kind == K::And) {
      for (const Formula& p : e.parts) effect(p, scope, forall, when, out, s, top);
      return;
    }
    if (e.kind == K::Forall) {
      forall_effect(e, scope, when, out, s);
      return;
    }
    if (e.kind == K::When) {
      if (e.items != 3) {
        diags().error("E153", "expected '(when condition effect)'", e.range);
        return;
      }
      if (!when.empty()) {
        diags().error("E155", "a 'when' inside a 'when' is not supported", e.head.range);
        return;
      }
      domain::Condition cond;
      condition(e.parts[0], scope, cond, "effect condition");
      Effect eff{forall, std::move(cond), {}};
      conditional_body(e.parts[1], scope, eff.literals);
      out.push_back(std::move(eff));
      return;
    }
    if (e.kind == K::Increase) {
      cost(e, scope, top && forall.empty(), s);
      return;
    }
    for (const char* k : {"or", "exists", "imply", "assign", "decrease", "scale-up", "scale-down"}) {
      if (e.head_is(k)) {
        diags().error("E155", fmt::format("'{}' in an effect is not supported", e.head.text), e.head.range);
        return;
      }
    }
    Literal l;
    if (!literal(e, scope, false, l, "effect", true)) return;
    if (!forall.empty()) {
      // `(forall (?x) (and l1 l2))` without a condition: one Effect per forall.
      if (out.size() <= m_forall_start || !same_vars(out.back().forall, forall) || !out.back().when.empty())
        out.push_back(Effect{forall, {}, {}});
      out.back().literals.push_back(std::move(l));
      return;
    }
    if (out.empty() || out.back().conditional()) out.push_back(Effect{});
    out.back().literals.push_back(std::move(l));
  }

  void conditional_body(const Formula& e, const Scope& scope, std::vector<Literal>& out) {
    if (e.kind == K::Empty) return;
    if (e.kind == K::And) {
      for (const Formula& p : e.parts) conditional_body(p, scope, out);
      return;
    }
    if (e.kind == K::Forall || e.kind == K::When) {
      diags().error("E155", fmt::format("'{}' inside a 'when' is not supported", e.head.text), e.head.range);
      return;
    }
    if (e.kind == K::Increase) {
      diags().error("E155", "conditional costs are not supported", e.head.range);
      return;
    }
    Literal l;
    if (literal(e, scope, false, l, "effect", true)) out.push_back(std::move(l));
  }

  // `(increase (total-cost) N)` or `(increase (total-cost) (f t...))` with a function the task gives values.
  void cost(const Formula& e, const Scope& scope, bool allowed, Schema& s) {
    if (e.items != 3 || !e.parts[0].head_is("total-cost") || e.parts[0].items != 1) {
      if (e.items == 3 && e.parts[0].has_head() && d().find_function(e.parts[0].head.text).valid()) {
        diags().error("E155",
                      fmt::format("function '{}' is changed by an action; functions may only give action costs",
                                  e.parts[0].head.text),
                      e.parts[0].range);
        return;
      }
      diags().error("E155", "only '(increase (total-cost) N)' or '(increase (total-cost) (f ?x ...))' is supported",
                    e.range);
      return;
    }
    if (!allowed) {
      diags().error("E155", "action costs inside 'forall' or 'when' are not supported", e.range);
      return;
    }
    if (!m_c.costs_declared)
      diags().warning("W152", "action cost without ':action-costs' or '(total-cost)' in :functions", e.range);
    if (m_saw_cost) diags().error("E153", "more than one '(increase (total-cost) ...)' in the action", e.range);
    m_saw_cost = true;
    const Formula& n = e.parts[1];
    if (n.is_list()) {
      function_cost(n, scope, s);
      return;
    }
    auto v = pddl::whole_number(n.head.text);
    if (!v) {
      diags().error("E153", fmt::format("expected a non-negative integer cost, found '{}'", n.head.text), n.range);
      return;
    }
    s.cost = *v;
  }

  void function_cost(const Formula& n, const Scope& scope, Schema& s) {
    if (!n.has_head()) {
      diags().error("E153", fmt::format("expected a cost such as '(road-length ?a ?b)', found {}", n.shown()), n.range);
      return;
    }
    for (const char* op : {"+", "-", "*", "/"}) {
      if (is_word(n.head, op)) {
        diags().error("E155", "only a number or one function such as '(road-length ?a ?b)' is supported as a cost",
                      n.range);
        return;
      }
    }
    FunctionId f = m_lits.function(n.head.text, n.head.range);
    if (!f.valid()) return;
    const Signature sig = m_lits.of(f);
    if (!m_lits.arity_fits(sig, n.args.size(), n.range)) return;
    std::vector<domain::Term> args;
    for (std::size_t i = 0; i < n.args.size(); ++i) {
      auto t = term(n.args[i], scope);
      if (!t) return;
      if (!m_lits.argument_fits(sig, i, {t->second, n.args[i].name.text, n.args[i].name.range}, TypeMatch::Possible))
        return;
      args.push_back(t->first);
    }
    s.cost_function = f;
    s.cost_args = std::move(args);
  }

  const Action& m_a;
  Schema& m_s;
  const ActionContext& m_c;
  LiteralResolver m_lits;
  bool m_saw_cost = false;
  std::size_t m_forall_start = 0;
};

}  // namespace

void resolve_action(const Action& a, Schema& s, const ActionContext& context) { ActionResolver(a, s, context).run(); }

}  // namespace t2r::translators::pddl
