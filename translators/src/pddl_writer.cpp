#include <algorithm>
#include <functional>
#include <string>
#include <unordered_set>
#include <vector>

#include <fmt/format.h>

#include "t2r/domain/names.hpp"
#include "t2r/translators/pddl.hpp"

namespace t2r::translators {

using domain::Domain;
using domain::Effect;
using domain::Literal;
using domain::Parameter;
using domain::Task;
using domain::Term;
using domain::to_lower;
using domain::TypeId;

namespace {

// Concatenation by append: `"literal" + std::string&&` trips a false -Wrestrict in GCC 12.
template <class... Parts>
std::string cat(const Parts&... parts) {
  std::string s;
  (s.append(parts), ...);
  return s;
}

// How the model's type DAG is written as a PDDL type tree. Each type's first group is its PDDL parent. A type whose
// members are all below it in that tree ("exact") is written as itself. Any other group G is written as the lowest
// tree type covering all its members, plus a static predicate that holds exactly for G's objects.
struct Layout {
  std::vector<TypeId> parent;
  std::vector<char> exact;
  std::vector<TypeId> cover;
  std::vector<std::string> type_predicate;  // non-empty for groups used as parameter types that are not exact
  bool typed = false;
  // The types in tree preorder (parents first, members in id order), without `object`. Everything per type is written
  // in this order: a reader numbers the types in it, so a second write gives the same text.
  std::vector<TypeId> preorder;
};

std::vector<TypeId> tree_chain(const Layout& l, TypeId t) {
  std::vector<TypeId> chain;
  for (TypeId c = t; c.valid(); c = l.parent[c.index()]) {
    chain.push_back(c);
    if (chain.size() > l.parent.size()) break;  // defensive: the model has no cycles
  }
  return chain;
}

Layout layout(const Domain& d) {
  const std::size_t n = d.types().size();
  Layout l;
  l.typed = n > 1;
  l.parent.assign(n, TypeId::none());
  for (std::size_t t = 1; t < n; ++t) {
    const auto& ps = d.types()[t].parents;
    l.parent[t] = ps.empty() ? Domain::object_type() : ps[0];
  }
  l.exact.assign(n, 1);
  l.cover.assign(n, TypeId::none());
  l.type_predicate.assign(n, "");
  std::vector<std::vector<TypeId>> chains(n);
  for (std::size_t t = 0; t < n; ++t) chains[t] = tree_chain(l, TypeId{static_cast<std::uint32_t>(t)});
  for (std::size_t g = 0; g < n; ++g) {
    TypeId gid{static_cast<std::uint32_t>(g)};
    std::vector<TypeId> common;  // the tree ancestors shared by every subtype seen so far, deepest first
    bool first = true;
    for (std::size_t u = 0; u < n; ++u) {
      TypeId uid{static_cast<std::uint32_t>(u)};
      if (!d.is_subtype(uid, gid)) continue;
      const auto& ch = chains[u];
      if (std::find(ch.begin(), ch.end(), gid) == ch.end()) l.exact[g] = 0;
      if (first) {
        common = ch;
        first = false;
      } else {
        std::vector<TypeId> kept;
        for (TypeId c : common) {
          if (std::find(ch.begin(), ch.end(), c) != ch.end()) kept.push_back(c);
        }
        common = std::move(kept);
      }
    }
    l.cover[g] = l.exact[g] || common.empty() ? gid : common.front();
  }
  std::vector<std::vector<TypeId>> members(n);
  for (std::size_t t = 1; t < n; ++t) members[l.parent[t].index()].push_back(TypeId{static_cast<std::uint32_t>(t)});
  std::vector<TypeId> stack(members[0].rbegin(), members[0].rend());
  while (!stack.empty()) {
    TypeId t = stack.back();
    stack.pop_back();
    l.preorder.push_back(t);
    stack.insert(stack.end(), members[t.index()].rbegin(), members[t.index()].rend());
  }
  std::unordered_set<std::string> taken;
  for (const auto& p : d.predicates()) taken.insert(to_lower(p.name));
  auto need = [&](TypeId t) {
    if (l.exact[t.index()] || !l.type_predicate[t.index()].empty()) return;
    std::string name = cat("is-", to_lower(d.type(t).name));
    while (taken.count(name)) name += "-type";
    taken.insert(name);
    l.type_predicate[t.index()] = name;
  };
  for (const auto& s : d.schemas()) {
    for (const auto& p : s.params) need(p.type);
    for (const auto& e : s.effects) {
      for (const auto& p : e.forall) need(p.type);
    }
  }
  return l;
}

class DomainWriter {
 public:
  explicit DomainWriter(const Domain& d) : m_d(d), m_l(layout(d)) { widen_predicate_types(); }

  std::string run() {
    std::string o;
    o += fmt::format("(define (domain {})\n", to_lower(m_d.name()));
    const bool costs = !m_d.unit_cost();
    o += "  (:requirements :strips";
    if (m_l.typed) o += " :typing";
    if (m_d.has_negative_preconditions()) o += " :negative-preconditions";
    if (m_d.has_equality()) o += " :equality";
    if (m_d.has_conditional_effects()) o += " :conditional-effects";
    if (m_d.has_formulas()) o += " :disjunctive-preconditions :quantified-preconditions";
    if (costs) o += " :action-costs";
    if (m_d.has_axioms()) o += " :derived-predicates";
    if (!m_d.has_formulas() && std::any_of(m_d.axioms().begin(), m_d.axioms().end(), [](const domain::Axiom& a) {
          return a.params.size() > a.arity;  // written back as an `exists`
        }))
      o += " :existential-preconditions";
    o += ")\n";
    if (m_l.typed) {
      o += "  (:types\n";
      for (TypeId t : m_l.preorder) o += fmt::format("    {} - {}\n", name(t), name(m_l.parent[t.index()]));
      o += "  )\n";
      // The further groups of a type, which the tree cannot show; VAL and Fast Downward read these as comments.
      for (TypeId t : m_l.preorder) {
        const auto& ps = m_d.type(t).parents;
        for (std::size_t k = 1; k < ps.size(); ++k) o += fmt::format("  ; t2r:also {} {}\n", name(t), name(ps[k]));
      }
    }
    if (!m_d.constants().empty()) {
      o += "  (:constants";
      for (const auto& c : m_d.constants()) o += fmt::format(" {}{}", to_lower(c.name), type_suffix(c.type, false));
      o += ")\n";
    }
    o += "  (:predicates\n";
    for (const auto& p : m_d.predicates()) {
      const auto& written = m_pred_types[&p - m_d.predicates().data()];
      bool sig = false;
      for (std::size_t k = 0; k < p.params.size(); ++k) sig = sig || written[k] != p.params[k].type;
      if (sig) {
        o += cat("    ; t2r:signature ", to_lower(p.name));
        for (const auto& x : p.params) o += cat(" ", name(x.type));
        o += "\n";
      }
      o += cat("    (", to_lower(p.name));
      for (std::size_t k = 0; k < p.params.size(); ++k)
        o += fmt::format(" ?{}{}", to_lower(p.params[k].name), type_suffix(written[k], false));
      o += ")\n";
    }
    for (TypeId tid : m_l.preorder) {
      std::size_t t = tid.index();
      if (!m_l.type_predicate[t].empty())
        o += fmt::format("    ({} ?x{})\n", m_l.type_predicate[t], type_suffix(m_l.cover[t], true));
    }
    o += "  )\n";
    for (TypeId tid : m_l.preorder) {
      std::size_t t = tid.index();
      if (!m_l.type_predicate[t].empty())
        o += fmt::format("  ; t2r:type-predicate {} {}\n", m_l.type_predicate[t],
                         name(TypeId{static_cast<std::uint32_t>(t)}));
    }
    if (costs) {
      o += "  (:functions (total-cost) - number";
      for (const auto& f : m_d.functions()) {
        std::vector<std::string> vn = var_names(f.params);
        o += cat("\n    (", to_lower(f.name));
        for (std::size_t k = 0; k < f.params.size(); ++k) o += cat(" ", vn[k], type_suffix(f.params[k].type, true));
        o += ") - number";
      }
      o += ")\n";
    }
    for (const auto& decl : m_d.declarations()) {
      o += cat("  ; t2r:declare ", name(decl.group));
      for (auto s : decl.operations) o += cat(" ", to_lower(m_d.schema(s).name));
      o += "\n";
    }
    for (const auto& s : m_d.schemas()) schema(o, s, costs);
    for (const auto& a : m_d.axioms()) axiom(o, a);
    o += ")\n";
    return o;
  }

 private:
  std::string name(TypeId t) const { return to_lower(m_d.type(t).name); }

  bool tree_below(TypeId sub, TypeId super) const {
    for (TypeId c = sub; c.valid(); c = m_l.parent[c.index()]) {
      if (c == super) return true;
    }
    return false;
  }
  TypeId tree_lca(TypeId a, TypeId b) const {
    for (TypeId c = b; c.valid(); c = m_l.parent[c.index()]) {
      if (tree_below(a, c)) return c;
    }
    return Domain::object_type();
  }
  TypeId written(TypeId t) const { return m_l.cover[t.index()]; }

  // A predicate's argument types as written: its own (or the covering type), widened in the tree until every
  // argument the schemas pass is below it, so that VAL's type check accepts each literal. The model's types are
  // kept in a `t2r:signature` comment when they differ.
  void widen_predicate_types() {
    m_pred_types.resize(m_d.predicates().size());
    for (std::size_t p = 0; p < m_d.predicates().size(); ++p) {
      for (const auto& x : m_d.predicates()[p].params) m_pred_types[p].push_back(written(x.type));
    }
    auto visit = [&](const Literal& l, const std::vector<Parameter>& vars) {
      if (l.kind != Literal::Kind::Atom) return;
      auto& ts = m_pred_types[l.predicate.index()];
      for (std::size_t i = 0; i < l.args.size() && i < ts.size(); ++i) {
        const Term& t = l.args[i];
        TypeId have = t.is_variable() ? (t.index < vars.size() ? written(vars[t.index].type) : Domain::object_type())
                                      : m_d.constants()[t.index].type;
        if (!tree_below(have, ts[i])) ts[i] = tree_lca(have, ts[i]);
      }
    };
    // A formula's literals, with its quantifiers' variables in scope.
    std::function<void(const domain::Formula&, std::vector<Parameter>&)> visit_formula =
        [&](const domain::Formula& f, std::vector<Parameter>& vars) {
          if (f.kind == domain::Formula::Kind::Literal) return visit(f.literal, vars);
          vars.insert(vars.end(), f.vars.begin(), f.vars.end());
          for (const auto& p : f.parts) visit_formula(p, vars);
          vars.resize(vars.size() - f.vars.size());
        };
    auto visit_condition = [&](const domain::Condition& c, std::vector<Parameter> vars) {
      for (const auto& l : c.literals) visit(l, vars);
      for (const auto& f : c.formulas) visit_formula(f, vars);
    };
    for (const auto& a : m_d.axioms()) {
      visit_condition(a.body, a.params);
      Literal head{Literal::Kind::Atom, false, a.head, {}};
      for (std::uint32_t i = 0; i < a.arity; ++i) head.args.push_back(Term::variable(i));
      visit(head, a.params);
    }
    for (const auto& s : m_d.schemas()) {
      visit_condition(s.precondition, s.params);
      for (const auto& e : s.effects) {
        std::vector<Parameter> vars = s.params;
        vars.insert(vars.end(), e.forall.begin(), e.forall.end());
        visit_condition(e.when, vars);
        for (const auto& l : e.literals) visit(l, vars);
      }
    }
  }
  bool exact(TypeId t) const { return m_l.exact[t.index()] != 0; }
  // ` - type` with the tree type standing for t (nothing in an untyped domain).
  std::string type_suffix(TypeId t, bool covered) const {
    if (!m_l.typed) return "";
    return cat(" - ", name(covered ? m_l.cover[t.index()] : t));
  }

  // Variable names, unique (case-insensitively) within the schema and the effect's forall.
  static std::vector<std::string> var_names(const std::vector<Parameter>& vars) {
    std::vector<std::string> out;
    std::unordered_set<std::string> used;
    for (std::size_t i = 0; i < vars.size(); ++i) {
      std::string base = to_lower(vars[i].name.empty() ? std::string("x") : vars[i].name);
      std::string v = base;
      for (int k = 2; used.count(v); ++k) v = fmt::format("{}{}", base, k);
      used.insert(v);
      out.push_back(cat("?", v));
    }
    return out;
  }

  std::string term(const Term& t, const std::vector<std::string>& vars) const {
    if (t.is_variable()) return t.index < vars.size() ? vars[t.index] : "?undefined";
    return to_lower(m_d.constants()[t.index].name);
  }

  std::string literal(const Literal& l, const std::vector<std::string>& vars) const {
    std::string a;
    if (l.kind == Literal::Kind::Equality) {
      a = fmt::format("(= {} {})", term(l.args[0], vars), term(l.args[1], vars));
    } else {
      a = cat("(", to_lower(m_d.predicate(l.predicate).name));
      for (const auto& t : l.args) a += cat(" ", term(t, vars));
      a += ")";
    }
    return l.negated ? cat("(not ", a, ")") : a;
  }

  // An ADL formula. Its quantifiers' variables get names unique in scope; their types are written as they are (a
  // PDDL domain's types form a tree, and only PDDL domains have formulas).
  std::string formula(const domain::Formula& f, std::vector<Parameter>& vars) const {
    using FK = domain::Formula::Kind;
    if (f.kind == FK::Literal) return literal(f.literal, var_names(vars));
    const std::size_t from = vars.size();
    vars.insert(vars.end(), f.vars.begin(), f.vars.end());
    std::string parts;
    for (const auto& p : f.parts) parts += cat(" ", formula(p, vars));
    std::string o;
    if (f.kind == FK::And || f.kind == FK::Or) {
      o = cat("(", f.kind == FK::And ? "and" : "or", parts, ")");
    } else {
      const std::vector<std::string> names = var_names(vars);
      o = cat("(", domain::connective_name(f.kind), " (", typed_vars(vars, from, names), ")", parts, ")");
    }
    vars.resize(from);
    return o;
  }

  std::string condition_formulas(const domain::Condition& c, const std::vector<Parameter>& scope) const {
    std::string o;
    std::vector<Parameter> vars = scope;
    for (const auto& f : c.formulas) o += cat(" ", formula(f, vars));
    return o;
  }

  std::string type_guards(const std::vector<Parameter>& vars, std::size_t from,
                          const std::vector<std::string>& names) const {
    std::string o;
    for (std::size_t i = from; i < vars.size(); ++i) {
      const std::string& p = m_l.type_predicate[vars[i].type.index()];
      if (!p.empty()) o += fmt::format(" ({} {})", p, names[i]);
    }
    return o;
  }

  std::string typed_vars(const std::vector<Parameter>& vars, std::size_t from,
                         const std::vector<std::string>& names) const {
    std::string o;
    for (std::size_t i = from; i < vars.size(); ++i) {
      if (i > from) o += " ";
      o += names[i] + type_suffix(vars[i].type, true);
    }
    return o;
  }

  // `5`, or `(road-length ?from ?to)`.
  std::string cost_text(const domain::Schema& s, const std::vector<std::string>& names) const {
    if (!s.cost_function.valid()) return std::to_string(s.cost);
    std::string o = cat("(", to_lower(m_d.function(s.cost_function).name));
    for (const Term& t : s.cost_args) o += cat(" ", term(t, names));
    return o + ")";
  }

  void schema(std::string& o, const domain::Schema& s, bool costs) const {
    std::vector<std::string> names = var_names(s.params);
    o += fmt::format("  (:action {}\n", to_lower(s.name));
    o += fmt::format("    :parameters ({})\n", typed_vars(s.params, 0, names));
    std::string pre = type_guards(s.params, 0, names);
    for (const auto& l : s.precondition.literals) pre += cat(" ", literal(l, names));
    pre += condition_formulas(s.precondition, s.params);
    o += cat("    :precondition (and", pre, ")\n");
    o += "    :effect (and";
    for (const auto& e : s.effects) {
      std::vector<Parameter> vars = s.params;
      vars.insert(vars.end(), e.forall.begin(), e.forall.end());
      std::vector<std::string> vn = var_names(vars);
      std::string lits;
      for (const auto& l : e.literals) lits += cat(" ", literal(l, vn));
      if (!e.conditional()) {
        o += lits;
        continue;
      }
      std::string cond = type_guards(vars, s.params.size(), vn);
      for (const auto& l : e.when.literals) cond += cat(" ", literal(l, vn));
      cond += condition_formulas(e.when, vars);
      std::string body = cond.empty() ? cat("(and", lits, ")") : cat("(when (and", cond, ") (and", lits, "))");
      if (!e.forall.empty()) body = cat("(forall (", typed_vars(vars, s.params.size(), vn), ") ", body, ")");
      o += cat("\n      ", body);
    }
    if (costs) o += cat(" (increase (total-cost) ", cost_text(s, names), ")");
    o += "))\n";
  }

  // `(:derived (head ?x - t) body)`; the variables the reader lifted out of an outermost `exists` go back into one.
  void axiom(std::string& o, const domain::Axiom& a) const {
    std::vector<std::string> names = var_names(a.params);
    const std::vector<Parameter> head(a.params.begin(), a.params.begin() + static_cast<std::ptrdiff_t>(a.arity));
    o += fmt::format("  (:derived ({} {}", to_lower(m_d.predicate(a.head).name), typed_vars(head, 0, names));
    std::string body = type_guards(head, 0, names);
    for (const auto& l : a.body.literals) body += cat(" ", literal(l, names));
    body += condition_formulas(a.body, a.params);
    body = cat("(and", body, ")");
    if (a.params.size() > a.arity)
      body = cat("(exists (", typed_vars(a.params, a.arity, names), ")", type_guards(a.params, a.arity, names), " ",
                 body, ")");
    o += cat(")\n    ", body, ")\n");
  }

  const Domain& m_d;
  Layout m_l;
  std::vector<std::vector<TypeId>> m_pred_types;
};

std::string one_line(const std::string& s) {
  std::string o;
  for (char c : s) o += (c == '\n' || c == '\r') ? ' ' : c;
  return o;
}

}  // namespace

std::string write_pddl_domain(const Domain& d) { return DomainWriter(d).run(); }

std::string write_pddl_problem(const Task& task) {
  const Domain& d = task.domain();
  Layout l = layout(d);
  const bool costs = !d.unit_cost();
  std::string o = fmt::format("(define (problem {})\n  (:domain {})\n", to_lower(task.name()), to_lower(d.name()));
  if (!task.directive().empty()) o += cat("  ; t2r:directive ", one_line(task.directive()), "\n");
  for (TypeId tid : l.preorder) {
    std::size_t t = tid.index();
    if (!l.type_predicate[t].empty())
      o += fmt::format("  ; t2r:type-predicate {} {}\n", l.type_predicate[t], to_lower(d.types()[t].name));
  }
  o += "  (:objects";
  for (std::size_t i = d.constants().size(); i < task.objects().size(); ++i) {
    const auto& ob = task.objects()[i];
    o += cat("\n    ", to_lower(ob.name));
    if (l.typed) o += cat(" - ", to_lower(d.type(ob.type).name));
  }
  o += ")\n  (:init";
  for (const auto& a : task.init()) {
    o += cat("\n    (", to_lower(d.predicate(a.predicate).name));
    for (auto x : a.args) o += cat(" ", to_lower(task.object(x).name));
    o += ")";
  }
  for (TypeId tid : l.preorder) {
    std::size_t t = tid.index();
    if (l.type_predicate[t].empty()) continue;
    for (auto x : task.objects_of(TypeId{static_cast<std::uint32_t>(t)}))
      o += fmt::format("\n    ({} {})", l.type_predicate[t], to_lower(task.object(x).name));
  }
  if (costs) o += "\n    (= (total-cost) 0)";
  if (costs) {
    for (const auto& v : task.function_values()) {
      o += cat("\n    (= (", to_lower(d.function(v.function).name));
      for (auto x : v.args) o += cat(" ", to_lower(task.object(x).name));
      o += fmt::format(") {})", v.value);
    }
  }
  o += ")\n  (:goal (and";
  for (const auto& g : task.goal()) {
    std::string a = cat("(", to_lower(d.predicate(g.atom.predicate).name));
    for (auto x : g.atom.args) a += cat(" ", to_lower(task.object(x).name));
    a += ")";
    o += cat("\n    ", g.negated ? cat("(not ", a, ")") : a);
  }
  o += "))\n";
  if (costs) o += "  (:metric minimize (total-cost))\n";
  o += ")\n";
  return o;
}

}  // namespace t2r::translators
