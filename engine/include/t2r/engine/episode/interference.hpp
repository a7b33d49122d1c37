// Environment changes: applying an interference to the world state, describing it, and classifying its impact.
//
// Overview: an Interference (domain/task.hpp) is a set of literal edits with its sentence and intended type. The
// engine classifies each change itself by comparing optimal costs-to-go before and after it and checking whether the
// remaining plan still works:
//   - obstructive:   the remaining plan breaks or misses the goal and no shorter plan suffices (or none exists),
//   - facilitative:  a shorter plan now suffices,
//   - none-impactful: the plan still works and the optimal cost is the same.
// Reports show where this and the suite's label disagree.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "t2r/engine/grounded_task.hpp"
#include "t2r/engine/validator.hpp"

namespace t2r::engine {

using Label = domain::Interference::Label;
const char* to_string(Label l);  // "none-impactful", "facilitative", "obstructive", "unlabelled"

// Applies the edits to the state. Atoms the grounding does not know are skipped and returned (they should have been
// passed as GroundingOptions::may_change).
std::vector<GroundAtom> apply_interference(const GroundedTask& task, const domain::Interference& i, State& s);

bool trigger_fires(const GroundedTask& task, const domain::Interference& i, std::size_t executed, const State& s);

// "Someone made the Lettuce dirty again." or, without a sentence, one rendered from the edits.
std::string describe_change(const GroundedTask& task, const domain::Interference& i);

// The optimal cost from a state to the goal, nullopt when unsolvable or undecided within limits.
using CostToGo = std::function<std::optional<std::uint64_t>(const State&)>;

struct ChangeImpact {
  Label label = Label::Unlabelled;
  std::optional<std::uint64_t> cost_before, cost_after;
  bool plan_still_valid = false;
};

ChangeImpact classify_change(const GroundedTask& task, const State& before, const State& after,
                             const std::vector<ActionCall>& remaining_plan, const CostToGo& cost_to_go);

}  // namespace t2r::engine
