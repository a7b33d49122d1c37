// The shipped PDDL instances under tasks/pddl/ and the validator's verdict on a hand-written plan, for the tests of
// the PDDL fragments (ADL conditions, derived predicates).
#pragma once

#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/engine/grounding.hpp"
#include "t2r/engine/plan_verifier.hpp"
#include "t2r/engine/validator.hpp"
#include "t2r/translators/load.hpp"
#include "t2r/translators/plan.hpp"

namespace t2r_test {

// tasks/pddl/<dir>/<family>-domain.pddl with <family>-<problem>.pddl.
inline t2r::domain::TaskPtr shipped_pddl(const std::string& dir, const std::string& family,
                                         const std::string& problem) {
  const std::string base = std::string(T2R_SOURCE_DIR) + "/tasks/pddl/" + dir + "/" + family;
  auto p = t2r::translators::load_problem(base + "-domain.pddl", base + "-" + problem + ".pddl");
  INFO(t2r::domain::render(p.diagnostics()));
  REQUIRE(p.ok());
  return p.value().task;
}

// The verdict text of validating `plan` (PDDL plan lines) from the task's initial state.
inline std::string plan_verdict(const t2r::domain::TaskPtr& task, const std::string& plan) {
  auto g = t2r::engine::ground(task).value();
  auto text = t2r::translators::read_plan_text(t2r::domain::make_source("plan", plan));
  REQUIRE(text.ok());
  auto resolved = t2r::translators::resolve_plan(text.value(), *task);
  REQUIRE(resolved.ok());
  std::vector<t2r::engine::ActionCall> calls;
  for (const auto& s : resolved.value().steps) calls.push_back({s.schema, s.args});
  auto r = t2r::engine::validate_plan(g, g.initial_state(), calls);
  return t2r::engine::describe_validation(g, calls, r);
}

}  // namespace t2r_test
