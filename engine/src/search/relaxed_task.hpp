// The delete relaxation of a grounded task, shared by h_max, LM-cut and h_FF (internal to the planner).
//
// Each relaxed operator is one effect of one action: the action's unconditional adds, or one conditional effect's
// adds, with precondition = the action's precondition plus the effect's condition. Each ground axiom is an operator
// of cost 0 in the goal operator's slot (num_actions), as Fast Downward's relaxation treats axioms.
//
// Negative conditions are kept as in Fast Downward's translator: every atom p that some precondition, effect
// condition or goal needs false gets a complement atom "not p" of its own, which holds exactly when p does not; an
// operator whose effect deletes p adds "not p". Dropping negative conditions instead would let `(not (dirty ?k))`
// never ask for a wash. It is still a relaxation (h_max and LM-cut stay admissible).
//
// Relaxed atom ids: the task's atoms [0, num_task_atoms()), then the complements [num_task_atoms(), true_atom()),
// then two artificial atoms that make the code uniform: `true_atom` (always reached; the precondition of operators
// that have none) and `goal_atom` (added by a zero-cost operator whose precondition is the goal). Whether a relaxed
// atom holds in a state is holds(); seed a state's atoms with true_atoms().
#pragma once

#include <cstdint>
#include <queue>
#include <vector>

#include "t2r/engine/grounded_task.hpp"
#include "t2r/engine/search/heuristic.hpp"

namespace t2r::engine::search::detail {

struct RelaxedOp {
  std::uint32_t slot;  // cost slot: the action index, or num_actions for the goal operator
  std::uint32_t pre_begin, pre_end;
  std::uint32_t eff_begin, eff_end;
};

class RelaxedTask {
 public:
  explicit RelaxedTask(const GroundedTask& task);

  std::uint32_t true_atom() const { return m_true; }
  std::uint32_t goal_atom() const { return m_goal; }
  std::size_t num_atoms() const { return m_goal + 1; }
  std::uint32_t num_task_atoms() const { return m_num_task_atoms; }
  static constexpr std::uint32_t no_complement = UINT32_MAX;
  // The complement atom "not p" of task atom p, or no_complement when nothing needs p false.
  std::uint32_t complement(AtomId p) const { return m_complement[p.index()]; }
  bool is_complement(std::uint32_t a) const { return a >= m_num_task_atoms && a < m_true; }
  // The task atom p of a complement atom "not p".
  AtomId negated(std::uint32_t a) const { return m_negated[a - m_num_task_atoms]; }
  // Whether relaxed atom `a` holds in `s`: the one definition every seeding and test of a state's atoms goes by
  // (the goal atom never does: it is reached only through the goal operator).
  bool holds(std::uint32_t a, const State& s) const {
    if (a < m_num_task_atoms) return s.test(AtomId{a});
    if (a < m_true) return !s.test(negated(a));
    return a == m_true;
  }
  // Replaces `out` with the relaxed atoms that hold in `s` (exactly those for which holds() is true), ascending.
  void true_atoms(const State& s, std::vector<std::uint32_t>& out) const;
  std::size_t num_slots() const { return m_slot_cost.size(); }
  const std::vector<RelaxedOp>& ops() const { return m_ops; }
  const std::vector<std::uint32_t>& pre_atoms() const { return m_pre; }
  const std::vector<std::uint32_t>& eff_atoms() const { return m_eff; }
  // Operators with `atom` in their precondition / effect.
  const std::uint32_t* pre_of_begin(std::uint32_t atom) const { return m_pre_of.data() + m_pre_of_start[atom]; }
  const std::uint32_t* pre_of_end(std::uint32_t atom) const { return m_pre_of.data() + m_pre_of_start[atom + 1]; }
  // m_pre_of_start as an array: pre_of_begin(a) == pre_of_begin(0) + pre_of_starts()[a].
  const std::uint32_t* pre_of_starts() const { return m_pre_of_start.data(); }
  // The number of preconditions of each operator.
  const std::vector<std::uint32_t>& pre_counts() const { return m_pre_count; }
  const std::uint32_t* ach_begin(std::uint32_t atom) const { return m_ach.data() + m_ach_start[atom]; }
  const std::uint32_t* ach_end(std::uint32_t atom) const { return m_ach.data() + m_ach_start[atom + 1]; }
  // Operators of a cost slot (the effects of one action).
  const std::uint32_t* slot_ops_begin(std::uint32_t slot) const { return m_slot_ops.data() + m_slot_ops_start[slot]; }
  const std::uint32_t* slot_ops_end(std::uint32_t slot) const { return m_slot_ops.data() + m_slot_ops_start[slot + 1]; }
  const std::vector<Cost>& slot_costs() const { return m_slot_cost; }
  // No goal literal can ever hold (static or unreachable).
  bool impossible() const { return m_impossible; }

 private:
  std::uint32_t m_num_task_atoms = 0, m_true = 0, m_goal = 0;
  std::vector<std::uint32_t> m_complement;  // task atom -> its complement atom, or no_complement
  std::vector<AtomId> m_negated;            // complement atom - num_task_atoms -> the task atom it negates
  std::vector<RelaxedOp> m_ops;
  std::vector<std::uint32_t> m_pre, m_eff;
  std::vector<std::uint32_t> m_pre_count;
  std::vector<std::uint32_t> m_pre_of, m_pre_of_start, m_ach, m_ach_start, m_slot_ops, m_slot_ops_start;
  std::vector<Cost> m_slot_cost;
  bool m_impossible = false;
};

// Cost propagation over the relaxed task: h_max (max over preconditions) or h_add (sum), Dijkstra-style. Keeps, per
// operator, the precondition that was settled last (h_max: the one of highest cost, Fast Downward's "precondition
// choice function") and, per atom, the operator that reached it first (its best supporter).
class RelaxedExploration {
 public:
  explicit RelaxedExploration(const RelaxedTask& rt);

  // Seeds the atoms that hold in `s` (RelaxedTask::true_atoms) with cost 0.
  void run(const State& s, const Cost* slot_cost, bool additive);
  // h_max only, after run(..., false): the costs of the slots in `lowered` have decreased (to `slot_cost`); updates
  // atom costs, operator values and precondition choices to what run() would compute from scratch (up to ties), by
  // propagating only the decreases (as Fast Downward's LM-cut does between cuts).
  void lower_costs(const std::vector<std::uint32_t>& lowered, const Cost* slot_cost);

  Cost atom_cost(std::uint32_t a) const { return m_atom_cost[a]; }
  // After run(..., false) only (h_max; the additive run keeps neither). An operator not reached has no precondition
  // choice: pcf() == no_choice, which matches no atom.
  static constexpr std::uint32_t no_choice = UINT32_MAX;
  bool op_reached(std::uint32_t op) const { return m_pcf[op] != no_choice; }
  std::uint32_t pcf(std::uint32_t op) const { return m_pcf[op]; }
  std::uint32_t supporter(std::uint32_t a) const { return m_supporter[a]; }
  const std::vector<std::uint32_t>& seeds() const { return m_seeds; }

 private:
  static constexpr Cost bucket_limit = Cost{1} << 16;
  void push(Cost c, std::uint32_t atom) {  // inline when the bucket exists (almost always)
    if (static_cast<std::size_t>(c) < m_buckets.size())
      m_buckets[static_cast<std::size_t>(c)].push_back(atom);
    else
      push_slow(c, atom);
  }
  void push_slow(Cost c, std::uint32_t atom);
  // Sets the atoms that hold in `s` to cost 0 and queues them, every other atom to infinity.
  void seed(const State& s);
  void run_additive(const State& s, const Cost* slot_cost);
  // Settles queued atoms in order of cost: settle(c, a) for each atom a whose cost c is final. Nothing is queued
  // below `first`. Leaves every bucket empty.
  template <class Settle>
  void drain(Settle&& settle, std::size_t first = 0) {
    // Dial's algorithm: costs are integers, so buckets indexed by cost replace a heap; costs beyond the bucket range
    // (large action costs) go to a heap processed after the buckets, which keeps the order exact.
    for (std::size_t c = first; c < m_buckets.size(); ++c) {
      // settle() may append to this very bucket (zero-cost operators): index, do not iterate.
      for (std::size_t i = 0; i < m_buckets[c].size(); ++i) {
        const std::uint32_t a = m_buckets[c][i];
        if (static_cast<Cost>(c) == m_atom_cost[a]) settle(static_cast<Cost>(c), a);
      }
      m_buckets[c].clear();
    }
    while (!m_queue.empty()) {
      auto [c, a] = m_queue.top();
      m_queue.pop();
      if (c == m_atom_cost[a]) settle(c, a);
    }
  }

  struct HotOp {
    Cost value;
    std::uint32_t unsat;
    std::uint32_t eff_begin;  // the effects of op o are eff_atoms()[eff_begin(o), eff_begin(o + 1))
  };

  const RelaxedTask& m_rt;
  std::vector<HotOp> m_hot;  // run_additive's operator records (one more: the end of the last effect range)
  std::vector<std::vector<std::uint32_t>> m_buckets;
  std::vector<Cost> m_atom_cost, m_op_value;
  std::vector<std::uint32_t> m_unsat, m_pcf, m_supporter, m_seeds;
  std::priority_queue<std::pair<Cost, std::uint32_t>, std::vector<std::pair<Cost, std::uint32_t>>,
                      std::greater<std::pair<Cost, std::uint32_t>>>
      m_queue;
};

std::unique_ptr<Heuristic> make_lmcut(const GroundedTask& task);
std::unique_ptr<Heuristic> make_lmcount(const GroundedTask& task);

}  // namespace t2r::engine::search::detail
