#include "t2r/engine/episode/interference.hpp"

#include <fmt/format.h>

namespace t2r::engine {

const char* to_string(Label l) {
  switch (l) {
    case Label::NoneImpactful: return "none-impactful";
    case Label::Facilitative: return "facilitative";
    case Label::Obstructive: return "obstructive";
    case Label::Unlabelled: return "unlabelled";
  }
  return "unlabelled";
}

std::vector<GroundAtom> apply_interference(const GroundedTask& task, const domain::Interference& i, State& s) {
  std::vector<GroundAtom> unknown;
  for (const auto& e : i.edits) {
    AtomId a = task.find_atom(e.atom);
    if (!a.valid()) {
      // A static fact cannot change; an unknown atom being made false is already false.
      if (!e.negated || task.is_static_fact(e.atom)) unknown.push_back(e.atom);
      continue;
    }
    s.assign(a, !e.negated);
  }
  task.evaluate_axioms(s);
  return unknown;
}

bool trigger_fires(const GroundedTask& task, const domain::Interference& i, std::size_t executed, const State& s) {
  if (i.trigger == domain::Interference::Trigger::AtStep) return executed == i.step;
  for (const auto& l : i.condition) {
    if (!task.holds(l, s)) return false;
  }
  return true;
}

std::string describe_change(const GroundedTask& task, const domain::Interference& i) {
  if (!i.sentence.empty()) return i.sentence;
  std::string out;
  for (const auto& e : i.edits) {
    if (!out.empty()) out += " ";
    out += fmt::format("{} is now {}.", task.task().to_string(e.atom), e.negated ? "false" : "true");
  }
  return out;
}

ChangeImpact classify_change(const GroundedTask& task, const State& before, const State& after,
                             const std::vector<ActionCall>& remaining_plan, const CostToGo& cost_to_go) {
  ChangeImpact c;
  c.plan_still_valid = validate_plan(task, after, remaining_plan).valid();
  if (!cost_to_go) return c;
  c.cost_before = cost_to_go(before);
  c.cost_after = cost_to_go(after);
  if (!c.cost_after) {
    c.label = Label::Obstructive;  // no plan at all any more
  } else if (c.cost_before && *c.cost_after < *c.cost_before) {
    c.label = Label::Facilitative;
  } else if (c.plan_still_valid && c.cost_before && *c.cost_after == *c.cost_before) {
    c.label = Label::NoneImpactful;
  } else {
    c.label = Label::Obstructive;
  }
  return c;
}

}  // namespace t2r::engine
