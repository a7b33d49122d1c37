// LM-cut (Helmert & Domshlak 2009) over the relaxed task with conditional effects.
//
// Each relaxed operator is one (action, effect) pair; its cost is the *action's* current cost (a shared slot). A cut
// is the set of actions having an operator from the region reachable before the goal zone into the goal zone; any
// relaxed plan fires one of those operators, so the cut is a disjunctive action landmark whatever effect crossed it.
// The landmark's cost m is the cheapest action in the cut and every action in it loses m once, so the landmark costs
// form a cost partitioning and their sum never exceeds h+.
#include <algorithm>
#include <cassert>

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
        m_in_cut(m_rt.num_slots(), 0) {}

  std::string_view name() const override { return "lmcut"; }
  bool admissible() const override { return true; }

  Cost evaluate(const State& s, std::vector<ActionId>* preferred) override {
    if (preferred) preferred->clear();
    if (m_rt.impossible()) return infinity;
    m_cost = m_rt.slot_costs();
    m_ex.run(s, m_cost.data(), false);
    if (m_ex.atom_cost(m_rt.goal_atom()) == infinity) return infinity;
    Cost h = 0;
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

 private:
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
  std::vector<std::uint32_t> m_zone_atoms, m_reached_atoms, m_stack, m_cut;
};

}  // namespace

std::unique_ptr<Heuristic> make_lmcut(const GroundedTask& task) { return std::make_unique<LmCutHeuristic>(task); }

}  // namespace t2r::engine::search::detail
