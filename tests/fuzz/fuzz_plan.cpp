// Arbitrary bytes as a plan in every format, resolved against a fixed task. A resolved plan written in either
// notation must read and resolve to the same steps.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "t2r/translators/pddl.hpp"
#include "t2r/translators/plan.hpp"

namespace {

const char* domain_text = R"((define (domain gripper)
  (:requirements :strips :typing)
  (:types room ball gripper)
  (:predicates (at-robby ?r - room) (at ?b - ball ?r - room) (free ?g - gripper) (carry ?o - ball ?g - gripper))
  (:action move :parameters (?from ?to - room) :precondition (at-robby ?from)
    :effect (and (at-robby ?to) (not (at-robby ?from))))
  (:action pick :parameters (?obj - ball ?room - room ?gripper - gripper)
    :precondition (and (at ?obj ?room) (at-robby ?room) (free ?gripper))
    :effect (and (carry ?obj ?gripper) (not (at ?obj ?room)) (not (free ?gripper))))))";
const char* problem_text = R"((define (problem p) (:domain gripper)
  (:objects rooma roomb - room ball1 ball2 - ball left right - gripper)
  (:init (at-robby rooma) (free left) (free right) (at ball1 rooma) (at ball2 rooma))
  (:goal (at ball1 roomb))))";

void check(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace t2r;
  using translators::PlanFormat;
  static const domain::DomainPtr d = translators::parse_pddl_domain(domain::make_source("d.pddl", domain_text)).value();
  static const domain::TaskPtr task =
      translators::parse_pddl_problem(domain::make_source("p.pddl", problem_text), d).value();
  auto file = domain::make_source("fuzz.plan", std::string(reinterpret_cast<const char*>(data), size));
  for (PlanFormat f : {PlanFormat::Auto, PlanFormat::Pddl, PlanFormat::Paper, PlanFormat::Json}) {
    auto text = translators::read_plan_text(file, f);
    if (!text.ok()) {
      check(text.diagnostics().has_errors());
      (void)domain::render(text.diagnostics());
      continue;
    }
    auto plan = translators::resolve_plan(text.value(), *task);
    if (!plan.ok()) {
      (void)domain::render(plan.diagnostics());
      continue;
    }
    if (plan.value().steps.empty()) continue;
    for (const std::string& out :
         {translators::write_plan_pddl(*task, plan.value()), translators::write_plan_paper(*task, plan.value())}) {
      auto again = translators::read_plan_text(domain::make_source("again.plan", out));
      check(again.ok());
      auto resolved = translators::resolve_plan(again.value(), *task);
      check(resolved.ok());
      check(resolved.value().steps.size() == plan.value().steps.size());
      for (std::size_t i = 0; i < resolved.value().steps.size(); ++i) {
        check(resolved.value().steps[i].schema == plan.value().steps[i].schema);
        check(resolved.value().steps[i].args == plan.value().steps[i].args);
      }
    }
  }
  return 0;
}
