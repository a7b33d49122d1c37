// SuccessorGenerator: the actions applicable in a state, without testing every action.
//
// Overview: a decision tree over atoms, built once per grounded task (as in Fast Downward's successor generator, for
// binary atoms). An inner node tests one atom and has three children: actions that need it true, actions that need it
// false, and actions that do not mention it; a leaf lists actions whose preconditions were all tested on the way down.
// Each ground action sits in exactly one node, so a walk visits only branches consistent with the state. The result is
// the set GroundedTask::applicable_actions(s) (in tree order), and the search applies the actions with
// GroundedTask::apply — the one successor function. Build and walk use explicit stacks: tasks with 10^5 atoms make
// deep trees. One generator per thread (the walk reuses a scratch stack).
//
// Small tasks (actions x state words <= linear_limit) skip the tree: each action's precondition is a pair of bit masks
// over the state words (must be set, must be clear), and testing them in a flat array costs less than the tree's
// dependent loads. Each action is filed under one positive precondition atom (its key), and only the actions filed
// under the state's true atoms are tested (gripper 14: 33 of 114). The result is then in descending action-id order
// (the searches pop ties last-in first-out, so the lowest id is tried first; measured on the greedy search: fewer
// expansions than ascending order on kitchen chill-n050 and logistics p05-p07).
//
//   SuccessorGenerator gen(task);
//   std::vector<ActionId> ops;
//   gen.applicable(state, ops);
#pragma once

#include <cstdint>
#include <vector>

#include "t2r/engine/grounded_task.hpp"
#include "t2r/engine/state.hpp"

namespace t2r::engine::search {

class SuccessorGenerator {
 public:
  explicit SuccessorGenerator(const GroundedTask& task);

  // Appends the applicable actions of `s` to `out` (out is cleared first).
  void applicable(const State& s, std::vector<ActionId>& out) const;
  std::size_t num_nodes() const { return m_nodes.size(); }
  bool linear() const { return m_linear; }

  static constexpr std::size_t linear_limit = 1024;

 private:
  struct Node {
    std::uint32_t atom = 0;  // tested atom (inner nodes)
    std::int32_t if_true = -1, if_false = -1, dont_care = -1;
    std::uint32_t leaf_begin = 0, leaf_end = 0;  // actions applicable whenever this node is reached
  };
  std::vector<Node> m_nodes;
  std::vector<ActionId> m_leaf_actions;
  bool m_linear = false;
  std::size_t m_words = 0;
  static constexpr std::uint32_t no_key = 0xFFFFFFFFu;
  bool preconditions_hold(ActionId a, const std::uint64_t* words) const {
    const std::uint64_t* pos = m_masks.data() + a.index() * 2 * m_words;
    const std::uint64_t* neg = pos + m_words;
    std::uint64_t bad = 0;
    for (std::size_t k = 0; k < m_words; ++k) bad |= ((words[k] & pos[k]) ^ pos[k]) | (words[k] & neg[k]);
    return bad == 0;
  }
  std::vector<std::uint64_t> m_masks;  // linear: per action, m_words "must be set" words then m_words "must be clear"
  // linear: the actions filed under atom a are m_keyed[m_key_start[a] .. m_key_start[a+1]), in descending id order;
  // actions without positive preconditions are in m_unkeyed.
  std::vector<std::uint32_t> m_key_start, m_keyed;
  std::vector<ActionId> m_unkeyed;
  mutable std::vector<std::int32_t> m_stack;
};

}  // namespace t2r::engine::search
