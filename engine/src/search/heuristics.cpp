#include <algorithm>
#include <cctype>
#include <string>

#include "relaxed_task.hpp"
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
    for (std::uint32_t a : m_needed) m_need[a] = 0;
    m_needed.clear();
    for (std::uint32_t a : m_plan_actions) m_in_plan[a] = 0;
    m_plan_actions.clear();
    if (m_rt.impossible()) return infinity;
    m_ex.run(s, m_rt.slot_costs().data(), true);
    if (m_ex.atom_cost(m_rt.goal_atom()) == infinity) return infinity;
    const auto& ops = m_rt.ops();
    const auto& pre = m_rt.pre_atoms();
    Cost h = 0;
    m_stack.clear();
    m_marked_ops.clear();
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
      for (std::uint32_t k = ops[o].pre_begin; k < ops[o].pre_end; ++k) {
        m_stack.push_back(pre[k]);
        if (m_need[pre[k]]++ == 0) m_needed.push_back(pre[k]);
      }
      if (slot < m_task.num_actions() && !m_in_plan[slot]) {
        m_in_plan[slot] = 1;
        m_plan_actions.push_back(slot);
      }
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
  // The relaxed plan's uses of the atoms `a` deletes, less `a`'s own use of them when `a` is in the plan: a load
  // in logistics deletes only what it needs itself (0), a drive deletes the truck's position that the plan's other
  // drives and loads there need.
  std::uint32_t conflicts(ActionId a) const override {
    const GroundAction& act = m_task.action(a);
    const bool in_plan = m_in_plan[a.index()] != 0;
    std::uint32_t n = 0;
    for (AtomId d : act.del) {
      const std::uint32_t uses = m_need[d.index()];
      const bool own = in_plan && uses > 0 && std::binary_search(act.pre_pos.begin(), act.pre_pos.end(), d);
      n += own ? uses - 1 : uses;
    }
    return n;
  }

 private:
  const GroundedTask& m_task;
  RelaxedTask m_rt;
  RelaxedExploration m_ex;
  std::vector<std::uint8_t> m_op_marked, m_slot_marked;
  std::vector<std::uint32_t> m_stack, m_marked_ops;
  // Per atom, how many operators of the last relaxed plan have it as a precondition (m_needed: the atoms counted);
  // per action, whether one of its operators is in that plan (m_plan_actions: those marked).
  std::vector<std::uint32_t> m_need = std::vector<std::uint32_t>(m_rt.num_atoms(), 0), m_needed, m_plan_actions;
  std::vector<std::uint8_t> m_in_plan = std::vector<std::uint8_t>(m_task.num_actions(), 0);
};

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

std::unique_ptr<Heuristic> make_heuristic(HeuristicKind kind, const GroundedTask& task) {
  switch (kind) {
    case HeuristicKind::Blind: return std::make_unique<BlindHeuristic>(task);
    case HeuristicKind::HMax: return std::make_unique<HMaxHeuristic>(task);
    case HeuristicKind::LmCut: return detail::make_lmcut(task);
    case HeuristicKind::FF: return std::make_unique<FFHeuristic>(task);
    case HeuristicKind::LmCount: return detail::make_lmcount(task);
  }
  return nullptr;
}

std::optional<HeuristicKind> parse_heuristic_kind(std::string_view name) {
  const std::string n = lower(name);
  if (n == "blind") return HeuristicKind::Blind;
  if (n == "hmax" || n == "h_max") return HeuristicKind::HMax;
  if (n == "lmcut" || n == "lm-cut" || n == "lm_cut") return HeuristicKind::LmCut;
  if (n == "ff" || n == "hff" || n == "h_ff") return HeuristicKind::FF;
  if (n == "lmcount" || n == "lm-count" || n == "lm_count") return HeuristicKind::LmCount;
  return std::nullopt;
}

std::string_view to_string(HeuristicKind kind) {
  switch (kind) {
    case HeuristicKind::Blind: return "blind";
    case HeuristicKind::HMax: return "hmax";
    case HeuristicKind::LmCut: return "lmcut";
    case HeuristicKind::FF: return "ff";
    case HeuristicKind::LmCount: return "lmcount";
  }
  return "?";
}

bool relaxed_reachable(const GroundedTask& task, const State& s) {
  RelaxedTask rt(task);
  if (rt.impossible()) return false;
  RelaxedExploration ex(rt);
  ex.run(s, rt.slot_costs().data(), false);
  return ex.atom_cost(rt.goal_atom()) != Heuristic::infinity;
}

}  // namespace t2r::engine::search
