// Formulas (domain.hpp's ADL conditions) under a binding of their variables: their alternatives as conjunctions of
// ground literals, and their truth in a state.
//
// Overview: a precondition such as `(forall (?p - plane) (imply (parked ?p ?s) (not (blocked ?s))))` is, for one
// binding of the schema's parameters and the task's objects, a disjunction of conjunctions of ground literals (its
// disjunctive normal form). `alternatives` computes it with the quantifiers expanded over the objects of their types
// and every literal that `decide` settles (static facts, equalities) folded in, so most formulas leave a single
// conjunction. This is how the grounder compiles ADL conditions (one ground action per alternative, as Fast Downward's
// translator splits disjunctions) and how a PDDL goal with quantifiers becomes the task's conjunctive goal.
//
//   auto alts = alternatives(f, binding, objects_of, decide, 64);
//   if (!alts) ...;                 // more than 64 alternatives
//   for (const auto& conj : *alts)  // empty *alts: the formula cannot hold
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "t2r/domain/domain.hpp"
#include "t2r/domain/ids.hpp"
#include "t2r/domain/task.hpp"

namespace t2r::domain {

enum class Truth { False, True, Open };

// The objects a quantified variable of a type ranges over.
using ObjectsOf = std::function<const std::vector<ObjectId>&(TypeId)>;
// Settles a ground literal when its truth is known whatever the state (a static fact), Open otherwise.
using Decide = std::function<Truth(const GroundLiteral&)>;

using Conjunction = std::vector<GroundLiteral>;  // sorted, each literal once, never both l and not l

// The alternatives of `f` with its free variables bound by `binding` (a quantifier's variable takes the next index,
// so `binding` holds every variable in scope where f stands; it is restored on return). Equalities are decided by the
// binding. Empty: f is false whatever the state; one empty conjunction: true. nullopt: more than `cap` alternatives
// (no conjunction is built beyond that).
std::optional<std::vector<Conjunction>> alternatives(const Formula& f, std::vector<ObjectId>& binding,
                                                     const ObjectsOf& objects_of, const Decide& decide,
                                                     std::size_t cap);
// The alternatives of a whole condition: its literals and every formula, conjoined.
std::optional<std::vector<Conjunction>> alternatives(const Condition& c, std::vector<ObjectId>& binding,
                                                     const ObjectsOf& objects_of, const Decide& decide,
                                                     std::size_t cap);

// A ground literal of `l` under `binding` (l is an atom).
GroundLiteral ground_literal(const Literal& l, const std::vector<ObjectId>& binding);

}  // namespace t2r::domain
