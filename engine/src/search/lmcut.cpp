// LM-cut (Helmert & Domshlak 2009) over the relaxed task with conditional effects.
//
// Each relaxed operator is one (action, effect) pair; its cost is the *action's* current cost (a shared slot). A cut
// is the set of actions having an operator from the region reachable before the goal zone into the goal zone; any
// relaxed plan fires one of those operators, so the cut is a disjunctive action landmark whatever effect crossed it.
// The landmark's cost m is the cheapest action in the cut and every action in it loses m once, so the landmark costs
// form a cost partitioning and their sum never exceeds h+.
#include <algorithm>
#include <cassert>

#include "landmark_store.hpp"
#include "relaxed_task.hpp"

namespace t2r::engine::search::detail {

namespace {

class LmCutHeuristic final : public Heuristic {
 public:
  explicit LmCutHeuristic(const GroundedTask& task)
      : m_rt(task),
        m_ex(m_rt),
        m_goal_zone(m_rt.num_atoms(), 0),
        m_reached(m_rt.num_atoms(), 0),
        m_in_cut(m_rt.num_slots(), 0),
        m_parent(task.make_state()),
        m_slot_head(m_rt.num_slots(), none) {}

  std::string_view name() const override { return "lmcut"; }
  bool admissible() const override { return true; }
  bool incremental() const override { return true; }
  std::size_t memory_bytes() const override { return m_store.memory_bytes(); }
  void cap_memory(std::size_t bytes) override { m_store.set_cap(std::min(bytes, LandmarkStore::default_cap)); }
  std::uint64_t reevaluations() const override { return m_reevaluations; }
  void release_memory() override {
    m_store.clear();
    m_parent_ready = false;  // the parent's landmarks name interned indices
  }

  Cost evaluate(const State& s, std::vector<ActionId>* preferred) override {
    if (preferred) preferred->clear();
    if (m_rt.impossible()) return infinity;
    m_cost = m_rt.slot_costs();
    return add_cuts(s, 0, nullptr);
  }

  void begin_successors(const State& parent, std::uint32_t key) override {
    m_parent = parent;
    m_parent_key = key;
    m_parent_ready = false;  // its landmarks are found when a successor first needs them
  }

  // Incremental LM-cut (Pommerening & Helmert, ICAPS 2013): a landmark L of the parent that does not contain the
  // action a is one of parent[a] too (a relaxed plan from parent[a] after a is one from the parent, so it has an
  // action of L, and that action is not a). The child keeps those landmarks with their costs and LM-cut runs on what
  // they leave of the action costs, so the sum stays a cost partitioning over landmarks of the child: admissible.
  Cost evaluate_successor(const State& child, ActionId a, std::uint32_t key) override {
    if (m_rt.impossible()) return infinity;
    if (!m_parent_ready) find_parent_landmarks();
    if (m_parent_dead) return evaluate(child, nullptr);
    // Landmarks with `a` may not hold for the child: their costs go back to their actions.
    m_cost = m_residual;
    for (std::uint32_t e = m_slot_head[a.value]; e != none; e = m_entry_next[e]) {
      const std::uint32_t i = m_entry_lm[e];
      m_dropped[i] = 1;
      const std::uint32_t id = LandmarkStore::id_of(m_parent_lms[i]);
      const Cost m = LandmarkStore::cost_of(m_parent_lms[i]);
      for (const std::uint32_t* it = m_store.begin(id); it != m_store.end(id); ++it) m_cost[*it] += m;
    }
    m_child_lms.clear();
    Cost h = 0;
    for (std::size_t i = 0; i < m_parent_lms.size(); ++i) {
      if (m_dropped[i]) {  // cleared for the next successor
        m_dropped[i] = 0;
        continue;
      }
      m_child_lms.push_back(m_parent_lms[i]);
      h += LandmarkStore::cost_of(m_parent_lms[i]);
    }
    // The child's landmarks are kept for when it is expanded, unless it will not be (no_key) or the store is full.
    const bool keep = key != no_key && !m_store.full();
    h = add_cuts(child, h, keep ? &m_child_lms : nullptr);
    if (keep && h != infinity && !m_unpackable) m_store.keep(key, child, m_child_lms);
    return h;
  }

 private:
  static constexpr std::uint32_t none = UINT32_MAX;

  // LM-cut from the costs in m_cost, which it lowers: h plus the costs of the cuts found, or infinity for a dead end.
  // With `record`, the cuts are interned and appended to it, packed (m_unpackable: one did not fit the packing).
  Cost add_cuts(const State& s, Cost h, std::vector<std::uint32_t>* record) {
    m_unpackable = false;
    m_ex.run(s, m_cost.data(), false);
    if (m_ex.atom_cost(m_rt.goal_atom()) == infinity) return infinity;
    while (m_ex.atom_cost(m_rt.goal_atom()) != 0) {
      mark_goal_zone();
      find_cut();
      if (m_cut.empty()) break;  // cannot happen with h_max(goal) > 0; never loop forever
      Cost m = infinity;
      for (std::uint32_t slot : m_cut) m = std::min(m, m_cost[slot]);
      assert(m > 0);
      h += m;
      for (std::uint32_t slot : m_cut) {
        m_cost[slot] -= m;
        m_in_cut[slot] = 0;
      }
      if (record && !m_unpackable) {
        m_sorted_cut = m_cut;
        std::sort(m_sorted_cut.begin(), m_sorted_cut.end());
        m_unpackable = !LandmarkStore::pack(m_store.intern(m_sorted_cut), m, *record);
      }
      for (std::uint32_t a : m_zone_atoms) m_goal_zone[a] = 0;
      for (std::uint32_t a : m_reached_atoms) m_reached[a] = 0;
      m_ex.lower_costs(m_cut, m_cost.data());
    }
    for (std::uint32_t a : m_zone_atoms) m_goal_zone[a] = 0;
    for (std::uint32_t a : m_reached_atoms) m_reached[a] = 0;
    m_zone_atoms.clear();
    m_reached_atoms.clear();
    return h;
  }

  // The landmarks of m_parent (those kept when it was evaluated as a successor, else LM-cut from scratch), what they
  // leave of the action costs, and for each action the landmarks that contain it (lists through m_entry_next).
  void find_parent_landmarks() {
    for (std::uint32_t slot : m_head_slots) m_slot_head[slot] = none;
    m_head_slots.clear();
    m_entry_next.clear();
    m_entry_lm.clear();
    m_parent_lms.clear();
    m_residual = m_rt.slot_costs();
    bool unpackable = false;
    m_parent_dead = false;  // a kept state never is one
    if (m_store.take(m_parent_key, m_parent, m_parent_lms)) {
      for (std::uint32_t packed : m_parent_lms) {
        const std::uint32_t id = LandmarkStore::id_of(packed);
        for (const std::uint32_t* it = m_store.begin(id); it != m_store.end(id); ++it)
          m_residual[*it] -= LandmarkStore::cost_of(packed);
      }
    } else if (!m_store.full()) {
      m_cost = m_residual;
      m_parent_dead = add_cuts(m_parent, 0, &m_parent_lms) == infinity;
      ++m_reevaluations;
      m_residual = m_cost;
      unpackable = m_unpackable;
    }
    if (unpackable || (m_parent_lms.empty() && m_store.full())) {
      // A cost too large to pack, or no room for more landmarks: the successors start from none (plain LM-cut).
      m_parent_lms.clear();
      m_residual = m_rt.slot_costs();
    }
    for (std::uint32_t i = 0; i < m_parent_lms.size(); ++i) {
      const std::uint32_t id = LandmarkStore::id_of(m_parent_lms[i]);
      for (const std::uint32_t* it = m_store.begin(id); it != m_store.end(id); ++it) {
        if (m_slot_head[*it] == none) m_head_slots.push_back(*it);
        m_entry_lm.push_back(i);
        m_entry_next.push_back(m_slot_head[*it]);
        m_slot_head[*it] = static_cast<std::uint32_t>(m_entry_next.size() - 1);
      }
    }
    m_dropped.assign(m_parent_lms.size(), 0);
    m_parent_ready = true;
  }

  // Atoms from which the goal is reached through zero-cost operators along precondition choices.
  void mark_goal_zone() {
    m_zone_atoms.clear();
    m_stack.clear();
    m_goal_zone[m_rt.goal_atom()] = 1;
    m_zone_atoms.push_back(m_rt.goal_atom());
    m_stack.push_back(m_rt.goal_atom());
    const auto& ops = m_rt.ops();
    while (!m_stack.empty()) {
      const std::uint32_t a = m_stack.back();
      m_stack.pop_back();
      for (const std::uint32_t* it = m_rt.ach_begin(a); it != m_rt.ach_end(a); ++it) {
        const std::uint32_t o = *it;
        if (!m_ex.op_reached(o) || m_cost[ops[o].slot] != 0) continue;
        const std::uint32_t p = m_ex.pcf(o);
        if (m_goal_zone[p]) continue;
        m_goal_zone[p] = 1;
        m_zone_atoms.push_back(p);
        m_stack.push_back(p);
      }
    }
  }

  // Forward from the state without entering the goal zone; operators that would enter it form the cut.
  void find_cut() {
    m_cut.clear();
    m_reached_atoms.clear();
    m_stack.clear();
    for (std::uint32_t a : m_ex.seeds()) {
      if (m_reached[a]) continue;
      m_reached[a] = 1;
      m_reached_atoms.push_back(a);
      m_stack.push_back(a);
    }
    const auto& ops = m_rt.ops();
    const auto& eff = m_rt.eff_atoms();
    while (!m_stack.empty()) {
      const std::uint32_t a = m_stack.back();
      m_stack.pop_back();
      for (const std::uint32_t* it = m_rt.pre_of_begin(a); it != m_rt.pre_of_end(a); ++it) {
        const std::uint32_t o = *it;
        if (m_ex.pcf(o) != a) continue;  // not reached, or reached through another precondition
        for (std::uint32_t k = ops[o].eff_begin; k < ops[o].eff_end; ++k) {
          const std::uint32_t e = eff[k];
          if (m_goal_zone[e]) {
            if (!m_in_cut[ops[o].slot]) {
              m_in_cut[ops[o].slot] = 1;
              m_cut.push_back(ops[o].slot);
            }
          } else if (!m_reached[e]) {
            m_reached[e] = 1;
            m_reached_atoms.push_back(e);
            m_stack.push_back(e);
          }
        }
      }
    }
  }

  RelaxedTask m_rt;
  RelaxedExploration m_ex;
  std::vector<Cost> m_cost;
  std::vector<std::uint8_t> m_goal_zone, m_reached, m_in_cut;
  std::vector<std::uint32_t> m_zone_atoms, m_reached_atoms, m_stack, m_cut, m_sorted_cut;
  bool m_unpackable = false;
  LandmarkStore m_store;
  // The parent of begin_successors() and, once a successor needed them, its landmarks and what they leave of the
  // action costs; for each action, the landmarks containing it.
  State m_parent;
  std::uint32_t m_parent_key = 0;
  bool m_parent_ready = false;
  std::uint64_t m_reevaluations = 0;
  bool m_parent_dead = false;                            // no relaxed plan from the parent
  std::vector<std::uint32_t> m_parent_lms, m_child_lms;  // packed (LandmarkStore::pack)
  std::vector<Cost> m_residual;
  std::vector<std::uint32_t> m_slot_head, m_head_slots, m_entry_next, m_entry_lm;
  std::vector<std::uint8_t> m_dropped;
};

}  // namespace

std::unique_ptr<Heuristic> make_lmcut(const GroundedTask& task) { return std::make_unique<LmCutHeuristic>(task); }

}  // namespace t2r::engine::search::detail
