#include <algorithm>
#include <cassert>
#include <cctype>
#include <string>
#include <vector>

#include "relaxed_task.hpp"
#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/names.hpp"
#include "t2r/engine/search/heuristic.hpp"

namespace t2r::engine::search {

namespace {

using detail::RelaxedExploration;
using detail::RelaxedTask;

// 0 on goal states, the cheapest action cost elsewhere (as Fast Downward's blind heuristic).
class BlindHeuristic final : public Heuristic {
 public:
  explicit BlindHeuristic(const GroundedTask& task) : m_task(task) {
    m_min_cost = task.num_actions() == 0 ? 0 : Heuristic::infinity;
    for (const auto& a : task.actions()) m_min_cost = std::min<Cost>(m_min_cost, a.cost);
  }
  std::string_view name() const override { return "blind"; }
  bool admissible() const override { return true; }
  bool trivial() const override { return true; }
  Cost evaluate(const State& s, std::vector<ActionId>* preferred) override {
    if (preferred) preferred->clear();
    if (!m_task.impossible_goals().empty()) return infinity;
    return m_task.is_goal(s) ? 0 : m_min_cost;
  }

 private:
  const GroundedTask& m_task;
  Cost m_min_cost = 0;
};

class HMaxHeuristic final : public Heuristic {
 public:
  explicit HMaxHeuristic(const GroundedTask& task) : m_rt(task), m_ex(m_rt) {}
  std::string_view name() const override { return "hmax"; }
  bool admissible() const override { return true; }
  Cost evaluate(const State& s, std::vector<ActionId>* preferred) override {
    if (preferred) preferred->clear();
    if (m_rt.impossible()) return infinity;
    m_ex.run(s, m_rt.slot_costs().data(), false);
    return m_ex.atom_cost(m_rt.goal_atom());
  }

 private:
  RelaxedTask m_rt;
  RelaxedExploration m_ex;
};

// h_FF: the cost of a relaxed plan extracted from h_add's best supporters; its actions applicable in the state are
// the preferred operators.
class FFHeuristic final : public Heuristic {
 public:
  explicit FFHeuristic(const GroundedTask& task)
      : m_task(task), m_rt(task), m_ex(m_rt), m_op_marked(m_rt.ops().size(), 0), m_slot_marked(m_rt.num_slots(), 0) {}
  std::string_view name() const override { return "ff"; }
  bool admissible() const override { return false; }
  Cost evaluate(const State& s, std::vector<ActionId>* preferred) override {
    if (preferred) preferred->clear();
    m_marked_ops.clear();  // the plan plan_fit() reads: none for a dead end
    m_fit_ready = false;
    if (m_rt.impossible()) return infinity;
    m_ex.run(s, m_rt.slot_costs().data(), true);
    if (m_ex.atom_cost(m_rt.goal_atom()) == infinity) return infinity;
    const auto& ops = m_rt.ops();
    const auto& pre = m_rt.pre_atoms();
    Cost h = 0;
    m_stack.clear();
    m_stack.push_back(m_rt.goal_atom());
    while (!m_stack.empty()) {
      const std::uint32_t a = m_stack.back();
      m_stack.pop_back();
      if (m_ex.atom_cost(a) == 0 && m_ex.supporter(a) == UINT32_MAX) continue;  // true in the state
      const std::uint32_t o = m_ex.supporter(a);
      if (m_op_marked[o]) continue;
      m_op_marked[o] = 1;
      m_marked_ops.push_back(o);
      const std::uint32_t slot = ops[o].slot;
      if (!m_slot_marked[slot]) {
        m_slot_marked[slot] = 1;
        h += m_rt.slot_costs()[slot];
      }
      for (std::uint32_t k = ops[o].pre_begin; k < ops[o].pre_end; ++k) m_stack.push_back(pre[k]);
    }
    for (std::uint32_t o : m_marked_ops) {
      m_op_marked[o] = 0;
      const std::uint32_t slot = ops[o].slot;
      if (m_slot_marked[slot] && preferred && slot < m_task.num_actions()) {
        bool relaxed_applicable = true;
        for (std::uint32_t k = ops[o].pre_begin; k < ops[o].pre_end && relaxed_applicable; ++k)
          relaxed_applicable = m_ex.atom_cost(pre[k]) == 0;
        const ActionId act{slot};
        if (relaxed_applicable && m_task.is_applicable(act, s)) preferred->push_back(act);
      }
      m_slot_marked[slot] = 0;
    }
    return h;
  }
  // A load in logistics deletes only the package's position, which only the load needs: it breaks nothing. A drive
  // breaks the truck's position when the plan's other loads or drives there need it; a flight that brings packages
  // to an airport enables their unloads.
  PlanFit plan_fit(ActionId a) const override {
    if (!m_fit_ready) mark_plan();
    const GroundAction& act = m_task.action(a);
    const bool in_plan = m_in_plan[a.index()] != 0;
    PlanFit f;
    for (AtomId d : act.del) {
      const std::uint32_t uses = m_need[d.index()];
      const bool own = in_plan && uses > 0 && std::binary_search(act.pre_pos.begin(), act.pre_pos.end(), d);
      const std::uint32_t others = own ? uses - 1 : uses;
      f.uses += others;
      f.breaks += others > 0 && !m_plan_adds[d.index()];
    }
    for (AtomId p : act.add) f.enables += m_enabled_by[p.index()];
    return f;
  }

 private:
  // What plan_fit() reads of the last relaxed plan, built on its first call after an evaluation (A* and greedy search
  // without the order never pay for it): per atom, the plan operators needing it, those for which it is the one
  // precondition still missing, whether one adds it; per action, whether one of its operators is in the plan.
  void mark_plan() const {
    for (std::uint32_t a : m_needed) m_need[a] = m_enabled_by[a] = 0;
    m_needed.clear();
    for (std::uint32_t a : m_added) m_plan_adds[a] = 0;
    m_added.clear();
    for (std::uint32_t a : m_plan_actions) m_in_plan[a] = 0;
    m_plan_actions.clear();
    const auto& ops = m_rt.ops();
    const auto& pre = m_rt.pre_atoms();
    const auto& eff = m_rt.eff_atoms();
    for (std::uint32_t o : m_marked_ops) {
      std::uint32_t missing = 0, last_missing = 0;
      for (std::uint32_t k = ops[o].pre_begin; k < ops[o].pre_end; ++k) {
        if (m_need[pre[k]]++ == 0) m_needed.push_back(pre[k]);
        if (m_ex.atom_cost(pre[k]) != 0) {
          ++missing;
          last_missing = pre[k];
        }
      }
      if (missing == 1) ++m_enabled_by[last_missing];
      for (std::uint32_t k = ops[o].eff_begin; k < ops[o].eff_end; ++k)
        if (!m_plan_adds[eff[k]]) {
          m_plan_adds[eff[k]] = 1;
          m_added.push_back(eff[k]);
        }
      const std::uint32_t slot = ops[o].slot;
      if (slot < m_task.num_actions() && !m_in_plan[slot]) {
        m_in_plan[slot] = 1;
        m_plan_actions.push_back(slot);
      }
    }
    m_fit_ready = true;
  }

  const GroundedTask& m_task;
  RelaxedTask m_rt;
  RelaxedExploration m_ex;
  std::vector<std::uint8_t> m_op_marked, m_slot_marked;
  std::vector<std::uint32_t> m_stack, m_marked_ops;  // m_marked_ops: the last relaxed plan's operators
  // mark_plan()'s results (m_needed, m_added and m_plan_actions list the entries set, for clearing).
  mutable bool m_fit_ready = false;
  mutable std::vector<std::uint32_t> m_need = std::vector<std::uint32_t>(m_rt.num_atoms(), 0);
  mutable std::vector<std::uint32_t> m_enabled_by = std::vector<std::uint32_t>(m_rt.num_atoms(), 0);
  mutable std::vector<std::uint8_t> m_plan_adds = std::vector<std::uint8_t>(m_rt.num_atoms(), 0);
  mutable std::vector<std::uint8_t> m_in_plan = std::vector<std::uint8_t>(m_task.num_actions(), 0);
  mutable std::vector<std::uint32_t> m_needed, m_added, m_plan_actions;
};

template <class H>
std::unique_ptr<Heuristic> make(const GroundedTask& task) {
  return std::make_unique<H>(task);
}

}  // namespace

const std::vector<HeuristicInfo>& heuristics() {
  // Enum order. Aliases are matched case-insensitively, like the names.
  static const std::vector<HeuristicInfo> table = {
      {HeuristicKind::Blind, "blind", {}, "", make<BlindHeuristic>},
      {HeuristicKind::HMax, "hmax", {"h_max"}, "", make<HMaxHeuristic>},
      {HeuristicKind::LmCut, "lmcut", {"lm-cut", "lm_cut"}, "", detail::make_lmcut},
      {HeuristicKind::FF, "ff", {"hff", "h_ff"}, "", make<FFHeuristic>},
      {HeuristicKind::LmCount, "lmcount", {"lm-count", "lm_count"}, "the landmark count of LAMA", detail::make_lmcount},
  };
  return table;
}

const HeuristicInfo& heuristic_info(HeuristicKind kind) {
  const auto& all = heuristics();
  auto it = std::find_if(all.begin(), all.end(), [kind](const HeuristicInfo& h) { return h.kind == kind; });
  assert(it != all.end());
  return *it;
}

std::unique_ptr<Heuristic> make_heuristic(HeuristicKind kind, const GroundedTask& task) {
  return heuristic_info(kind).make(task);
}

std::optional<HeuristicKind> parse_heuristic_kind(std::string_view name) {
  const std::string n = domain::to_lower(name);
  for (const auto& h : heuristics()) {
    if (n == h.name || std::find(h.aliases.begin(), h.aliases.end(), n) != h.aliases.end()) return h.kind;
  }
  return std::nullopt;
}

std::string_view to_string(HeuristicKind kind) { return heuristic_info(kind).name; }

const std::vector<std::string>& heuristic_kind_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& h : heuristics()) out.emplace_back(h.name);
    return out;
  }();
  return names;
}

std::string heuristic_choices_text() {
  std::vector<std::string> choices;
  for (const auto& h : heuristics())
    choices.push_back(std::string(h.name) + (h.note.empty() ? "" : " (" + std::string(h.note) + ")"));
  return domain::spoken_list(choices, " or ");
}

bool relaxed_reachable(const GroundedTask& task, const State& s) {
  RelaxedTask rt(task);
  if (rt.impossible()) return false;
  RelaxedExploration ex(rt);
  ex.run(s, rt.slot_costs().data(), false);
  return ex.atom_cost(rt.goal_atom()) != Heuristic::infinity;
}

}  // namespace t2r::engine::search
