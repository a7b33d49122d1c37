// Strong stubborn sets (Wehrle and Helmert 2014): partial-order reduction for A* (internal to the planner).
//
// In a state s that is not a goal, a strong stubborn set T is a set of actions that contains every achiever of one
// unsatisfied goal literal, and that is closed under two rules: for an action of T that is not applicable, T holds
// every achiever of one of its unsatisfied preconditions; for an applicable one, T holds every action that interferes
// with it (one can disable the other, or one adds what the other deletes). Expanding only the applicable actions of
// T keeps an optimal plan from s: any plan can be reordered to start with one of them at the same cost. Logistics
// is where this pays: trucks and airplanes of different cities do not interfere, so most of their interleavings are
// never generated.
//
// Interference is taken over the action's precondition and effect lists as written (an atom both added and
// deleted counts as both), which can only make T larger, never unsound. Tasks with conditional effects are not
// pruned (their effects depend on the state). If after `check_after` states (200) less than a tenth of the applicable
// actions were pruned, pruning stops for the rest of the search, as its cost then buys nothing (blocksworld: every
// move interferes through the hand).
//
//   StubbornSets sss(task);
//   if (sss.enabled()) sss.prune(state, applicable);  // applicable: the applicable actions of state
#pragma once

#include <cstdint>
#include <vector>

#include "t2r/engine/grounded_task.hpp"
#include "t2r/engine/state.hpp"

namespace t2r::engine::search::detail {

class StubbornSets {
 public:
  static constexpr std::uint64_t check_after = 200;

  explicit StubbornSets(const GroundedTask& task);

  bool enabled() const { return m_enabled; }
  // Keeps, in their order, the actions of `applicable` (all applicable actions of `s`) that belong to the stubborn
  // set; returns how many were removed. Leaves the list alone in a goal state.
  std::size_t prune(const State& s, std::vector<ActionId>& applicable);

 private:
  // Compressed rows: the actions listed under each atom.
  struct Rows {
    std::vector<std::uint32_t> start, items;
    const std::uint32_t* begin(std::uint32_t atom) const { return items.data() + start[atom]; }
    const std::uint32_t* end(std::uint32_t atom) const { return items.data() + start[atom + 1]; }
  };
  void add(std::uint32_t action);
  void add_all(const Rows& rows, std::uint32_t atom);
  // Adds the achievers of the first literal among `pos` (must hold) and `neg` (must not hold) that `s` falsifies;
  // false if all hold.
  bool add_achievers_of_unsatisfied(const std::vector<AtomId>& pos, const std::vector<AtomId>& neg, const State& s);
  void add_interfering(std::uint32_t action);

  const GroundedTask& m_task;
  bool m_enabled = true;
  Rows m_adders, m_deleters, m_needs_true, m_needs_false;
  std::vector<std::uint32_t> m_stamp;  // m_stamp[a] == m_round: a is in the current set
  std::uint32_t m_round = 0;
  std::vector<std::uint32_t> m_queue;
  std::uint64_t m_calls = 0, m_applicable = 0, m_pruned = 0;
};

}  // namespace t2r::engine::search::detail
