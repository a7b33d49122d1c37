// Private to the PDDL reader: a condition's syntax tree (and, or, not, imply, exists, forall over literals) into the
// model's negation normal form (domain::Formula), for the action resolver (preconditions, effect conditions) and the
// problem resolver (goals). Only the literals differ between them: a callback resolves those.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "pddl_ast.hpp"
#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/domain.hpp"

namespace t2r::translators::pddl {

struct FormulaContext {
  domain::Diagnostics& diags;
  // Variables in scope, innermost last; a quantifier appends its own while its body is resolved.
  std::vector<domain::Parameter>& vars;
  // The type a quantified variable's type reference names (object after a reported error).
  std::function<domain::TypeId(const TypeRef&)> type;
  // A literal `(p t...)`, `(= a b)` or `(not ...)` of one of them, negated when `negated`: a Literal formula, or
  // nullopt after reporting what is wrong. May return another formula (true, an empty And, for a literal that says
  // nothing).
  std::function<std::optional<domain::Formula>(const Formula&, bool negated)> literal;
  const char* where;  // "precondition", "goal", ...: in messages
};

// `c`, negated when `negated`, in negation normal form; nullopt after reporting every problem found in it.
std::optional<domain::Formula> to_nnf(const Formula& c, FormulaContext& context, bool negated = false);

// Adds `f` to `out` as conjuncts: literals to its literals, a conjunction's parts one by one, other formulas whole.
void add_conjunct(domain::Formula f, domain::Condition& out);

// An axiom body's outermost `exists` become variables of the axiom (appended to `params`), as Fast Downward's
// translator makes them parameters: the grounder then binds them like an action's parameters instead of expanding a
// disjunction over their objects. Quantifier variables of the other formulas are renumbered after them.
void lift_existentials(std::vector<domain::Parameter>& params, domain::Condition& c);

// Whether `c` needs formulas beyond a conjunction of (negated) atoms: a disjunction, implication, quantifier,
// equality or negated compound anywhere in it.
bool beyond_conjunction(const Formula& c);

}  // namespace t2r::translators::pddl
