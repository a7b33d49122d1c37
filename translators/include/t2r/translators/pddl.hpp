// PDDL domain and problem files: reading them into the model and writing the model out.
//
// Overview: the supported fragment is :strips :typing :negative-preconditions :equality :conditional-effects
// (`forall`/`when` in effects) and :action-costs with constant costs `(increase (total-cost) N)`; `:constants` and
// untyped domains are accepted. Quantified or disjunctive preconditions, `either`, numeric fluents and durative
// actions are rejected with a diagnostic naming the construct. Every error carries a stable code and a range into the
// SourceFile, and the parser reports all the errors it finds, not just the first.
//
// The model's types form a DAG, PDDL's a tree; docs/pddl.md describes how the writer keeps the PDDL output valid for
// VAL and Fast Downward (a type's first group is its PDDL parent, other memberships become static type predicates)
// and how `; t2r:` comments let this reader rebuild the exact model, including the operation declarations.
//
//   auto domain = parse_pddl_domain(make_source("gripper.pddl", text));
//   if (!domain) { std::cerr << render(domain.diagnostics()); return 2; }
//   auto task = parse_pddl_problem(make_source("p01.pddl", problem_text), domain.value());
//   std::string again = write_pddl_domain(*domain.value());
#pragma once

#include <string>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/domain.hpp"
#include "t2r/domain/source.hpp"
#include "t2r/domain/task.hpp"

namespace t2r::translators {

domain::Expected<domain::DomainPtr> parse_pddl_domain(domain::SourceFilePtr file);
domain::Expected<domain::TaskPtr> parse_pddl_problem(domain::SourceFilePtr file, domain::DomainPtr domain);

// Lower-case PDDL that VAL and Fast Downward accept; parse_pddl_domain(write_pddl_domain(d)) equals d up to name case.
std::string write_pddl_domain(const domain::Domain& domain);
// The problem for write_pddl_domain(task.domain()). Interferences have no PDDL form and are not written.
std::string write_pddl_problem(const domain::Task& task);

}  // namespace t2r::translators
