// The landmark-count heuristic (as in LAMA): the number of landmarks still to be reached, plus the reached ones that
// must hold again (a goal that no longer holds, or the parent of a landmark not yet reached).
//
// Which landmarks a state has reached is read off the state itself, not the path to it: a landmark is reached if it
// holds, held at the start, or is the parent of a reached landmark (its ordering says it held before that one first
// did). On the families we ship this gives the count a path-based bookkeeping would; where the two differ (a chain of
// landmarks all lost again) it counts the lost ones as unreached, so it needs no per-state memory.
#include <optional>

#include "landmarks.hpp"
#include "relaxed_task.hpp"
#include "t2r/engine/search/heuristic.hpp"

namespace t2r::engine::search::detail {

namespace {

class LandmarkCountHeuristic final : public Heuristic {
 public:
  explicit LandmarkCountHeuristic(const GroundedTask& task)
      : m_task(task), m_rt(task), m_action_marked(task.num_actions(), 0) {}
  std::string_view name() const override { return "lmcount"; }
  bool admissible() const override { return false; }

  Cost evaluate(const State& s, std::vector<ActionId>* preferred) override {
    if (preferred) preferred->clear();
    if (m_rt.impossible()) return infinity;
    // The landmarks are those of the first state evaluated: the search's start.
    if (!m_graph) {
      m_graph.emplace(m_task, m_rt, s);
      m_holds.resize(m_graph->landmarks().size());
      m_reached.resize(m_graph->landmarks().size());
    }
    const auto& lms = m_graph->landmarks();
    m_stack.clear();
    for (std::uint32_t i = 0; i < lms.size(); ++i) {
      m_holds[i] = lms[i].holds(m_rt, s);
      m_reached[i] = m_holds[i] || lms[i].true_at_start;
      if (m_reached[i]) m_stack.push_back(i);
    }
    while (!m_stack.empty()) {
      const std::uint32_t i = m_stack.back();
      m_stack.pop_back();
      for (std::uint32_t p : lms[i].parents) {
        if (m_reached[p]) continue;
        m_reached[p] = 1;
        m_stack.push_back(p);
      }
    }
    Cost h = 0;
    for (std::uint32_t i = 0; i < lms.size(); ++i) {
      const Landmark& lm = lms[i];
      bool counted = false;
      if (lm.goal) {
        counted = !m_holds[i];
      } else if (!m_reached[i]) {
        counted = true;
      } else if (!m_holds[i]) {
        for (std::uint32_t c : lm.children) counted = counted || !m_reached[c];
      }
      if (!counted) continue;
      ++h;
      if (preferred && all_parents_reached(lm)) add_achievers(lm, s, *preferred);
    }
    if (preferred)
      for (ActionId a : *preferred) m_action_marked[a.index()] = 0;
    return h;
  }

 private:
  bool all_parents_reached(const Landmark& lm) const {
    for (std::uint32_t p : lm.parents)
      if (!m_reached[p]) return false;
    return true;
  }
  // The actions applicable in `s` that make an atom of `lm` true.
  void add_achievers(const Landmark& lm, const State& s, std::vector<ActionId>& out) {
    const auto& ops = m_rt.ops();
    const auto& pre = m_rt.pre_atoms();
    for (std::uint32_t a : lm.atoms) {
      if (m_rt.holds(a, s)) continue;
      for (const std::uint32_t* it = m_rt.ach_begin(a); it != m_rt.ach_end(a); ++it) {
        const RelaxedOp& op = ops[*it];
        if (op.slot >= m_task.num_actions() || m_action_marked[op.slot]) continue;
        bool ok = true;
        for (std::uint32_t k = op.pre_begin; k < op.pre_end && ok; ++k) ok = m_rt.holds(pre[k], s);
        const ActionId act{op.slot};
        if (!ok || !m_task.is_applicable(act, s)) continue;
        m_action_marked[op.slot] = 1;
        out.push_back(act);
      }
    }
  }

  const GroundedTask& m_task;
  RelaxedTask m_rt;
  std::optional<LandmarkGraph> m_graph;
  std::vector<std::uint8_t> m_holds, m_reached, m_action_marked;
  std::vector<std::uint32_t> m_stack;
};

}  // namespace

std::unique_ptr<Heuristic> make_lmcount(const GroundedTask& task) {
  return std::make_unique<LandmarkCountHeuristic>(task);
}

}  // namespace t2r::engine::search::detail
