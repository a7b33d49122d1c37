// Private to the PDDL reader: what its resolvers share (pddl_domain_resolver.cpp, pddl_action_resolver.cpp,
// pddl_problem_resolver.cpp). Every name, arity and type is looked up in the builder's partial domain.
#pragma once

#include <string>
#include <unordered_map>

#include "pddl_ast.hpp"
#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/domain.hpp"

namespace t2r::translators::pddl {

// The type a type reference denotes in `d` (either-types were added as groups by the domain's resolver), or none
// after E203 for an unknown name.
domain::TypeId resolve_type(const domain::Domain& d, const TypeRef& t, domain::Diagnostics& diags);

// Lower-case predicate name -> the group it stands for (`; t2r:type-predicate` comments).
using TypePredicates = std::unordered_map<std::string, domain::TypeId>;

// What an action's body is resolved against, once the domain's resolver has declared everything else.
struct ActionContext {
  domain::DomainBuilder& builder;  // its diagnostics receive the findings
  const TypePredicates& type_predicates;
  bool costs_declared = false;  // :action-costs or `(total-cost)`: an action without an increase costs nothing
};

// The action's parameters, precondition, effects and cost into `s`, the schema reserved under the action's name.
void resolve_action(const Action& a, domain::Schema& s, const ActionContext& context);

}  // namespace t2r::translators::pddl
