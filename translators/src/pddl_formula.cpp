#include "pddl_formula.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "t2r/domain/names.hpp"

namespace t2r::translators::pddl {

namespace {

using DK = domain::Formula::Kind;
using K = Formula::Kind;

domain::Formula connective(DK k, std::vector<domain::Formula> parts) {
  return domain::Formula{k, {}, std::move(parts), {}};
}

// `(forall (?x - t ...) body)` / `(exists ...)`; negated, each turns into the other over the negated body.
std::optional<domain::Formula> quantifier(const Formula& c, FormulaContext& cx, bool negated) {
  if (c.items != 3 || !c.vars || !c.parts[0].is_list()) {
    cx.diags.error("E153", fmt::format("expected '({} (?x - type ...) condition)'", domain::to_lower(c.head.text)),
                   c.range);
    return std::nullopt;
  }
  report(c.vars->findings, cx.diags);
  std::vector<domain::Parameter> vars;
  for (const auto& tn : c.vars->names) vars.push_back(domain::Parameter{tn.name.text.substr(1), cx.type(tn.type)});
  if (vars.empty()) return to_nnf(c.parts[1], cx, negated);  // `(forall () p)` is p
  cx.vars.insert(cx.vars.end(), vars.begin(), vars.end());
  auto body = to_nnf(c.parts[1], cx, negated);
  cx.vars.resize(cx.vars.size() - vars.size());
  if (!body) return std::nullopt;
  const bool forall = (c.kind == K::Forall) != negated;
  domain::Formula q{forall ? DK::Forall : DK::Exists, {}, {}, std::move(vars)};
  q.parts.push_back(std::move(*body));
  return q;
}

}  // namespace

std::optional<domain::Formula> to_nnf(const Formula& c, FormulaContext& cx, bool negated) {
  const DK and_kind = negated ? DK::Or : DK::And;
  const DK or_kind = negated ? DK::And : DK::Or;
  switch (c.kind) {
    case K::Empty: return connective(and_kind, {});  // `()`: true
    case K::And:
    case K::Or: {
      std::vector<domain::Formula> parts;
      bool ok = true;
      for (const Formula& p : c.parts) {
        auto f = to_nnf(p, cx, negated);
        ok = ok && f;
        if (f) parts.push_back(std::move(*f));
      }
      if (!ok) return std::nullopt;
      return connective(c.kind == K::And ? and_kind : or_kind, std::move(parts));
    }
    case K::Not:
      if (c.items != 2 || !c.parts[0].is_list()) {
        cx.diags.error("E153", "'not' takes exactly one condition", c.range);
        return std::nullopt;
      }
      if (c.parts[0].kind == K::Atom || c.parts[0].kind == K::Equal) break;  // a literal
      return to_nnf(c.parts[0], cx, !negated);
    case K::Imply: {
      if (c.items != 3) {
        cx.diags.error("E153", "expected '(imply condition condition)'", c.range);
        return std::nullopt;
      }
      auto a = to_nnf(c.parts[0], cx, !negated);  // (imply a b) is (or (not a) b)
      auto b = to_nnf(c.parts[1], cx, negated);
      if (!a || !b) return std::nullopt;
      std::vector<domain::Formula> parts;
      parts.push_back(std::move(*a));
      parts.push_back(std::move(*b));
      return connective(or_kind, std::move(parts));
    }
    case K::Exists:
    case K::Forall: return quantifier(c, cx, negated);
    case K::When:
      cx.diags.error("E153", fmt::format("'when' belongs in an effect, not in a {}", cx.where), c.head.range);
      return std::nullopt;
    default: break;
  }
  return cx.literal(c, negated);
}

void add_conjunct(domain::Formula f, domain::Condition& out) {
  if (f.kind == DK::Literal) {
    out.literals.push_back(std::move(f.literal));
  } else if (f.kind == DK::And) {
    for (auto& p : f.parts) add_conjunct(std::move(p), out);
  } else {
    out.formulas.push_back(std::move(f));
  }
}

namespace {
// Every variable of `f` numbered `from` or above moves up by `by`.
void shift_variables(domain::Formula& f, std::uint32_t from, std::uint32_t by) {
  for (domain::Term& t : f.literal.args)
    if (t.is_variable() && t.index >= from) t.index += by;
  for (domain::Formula& p : f.parts) shift_variables(p, from, by);
}
}  // namespace

void lift_existentials(std::vector<domain::Parameter>& params, domain::Condition& c) {
  for (;;) {
    auto it = std::find_if(c.formulas.begin(), c.formulas.end(),
                           [](const domain::Formula& f) { return f.kind == DK::Exists; });
    if (it == c.formulas.end()) return;
    domain::Formula e = std::move(*it);
    c.formulas.erase(it);
    // e's variables are params.size().. (it stands where only the parameters are in scope); so are the first
    // quantifier variables of every other top-level formula, which now come after e's.
    const auto n = static_cast<std::uint32_t>(params.size());
    const auto k = static_cast<std::uint32_t>(e.vars.size());
    for (domain::Formula& f : c.formulas) shift_variables(f, n, k);
    params.insert(params.end(), e.vars.begin(), e.vars.end());
    add_conjunct(std::move(e.parts[0]), c);
  }
}

bool beyond_conjunction(const Formula& c) {
  switch (c.kind) {
    case K::Or:
    case K::Imply:
    case K::Exists:
    case K::Forall:
    case K::Equal: return true;
    case K::Not: return c.items == 2 && c.parts[0].kind != K::Atom;
    case K::And: return std::any_of(c.parts.begin(), c.parts.end(), beyond_conjunction);
    default: return false;
  }
}

}  // namespace t2r::translators::pddl
