#include "stubborn_sets.hpp"

#include <algorithm>
#include <utility>

#include "compressed_rows.hpp"

namespace t2r::engine::search::detail {

namespace {
using Pairs = std::vector<std::pair<std::uint32_t, std::uint32_t>>;  // (atom, action)
}  // namespace

StubbornSets::StubbornSets(const GroundedTask& task) : m_task(task), m_stamp(task.num_actions(), 0) {
  // Derived atoms change without being an effect: interference read off the actions' effects would miss it.
  if (task.has_axioms()) {
    m_enabled = false;
    return;
  }
  Pairs adds, dels, pos, neg;
  for (std::uint32_t i = 0; i < task.num_actions(); ++i) {
    const GroundAction& a = task.actions()[i];
    if (!a.conditional.empty()) {
      m_enabled = false;
      return;
    }
    for (AtomId p : a.add) adds.emplace_back(p.value, i);
    for (AtomId p : a.del) dels.emplace_back(p.value, i);
    for (AtomId p : a.pre_pos) pos.emplace_back(p.value, i);
    for (AtomId p : a.pre_neg) neg.emplace_back(p.value, i);
  }
  build_rows(task.num_atoms(), adds, m_adders.start, m_adders.items);
  build_rows(task.num_atoms(), dels, m_deleters.start, m_deleters.items);
  build_rows(task.num_atoms(), pos, m_needs_true.start, m_needs_true.items);
  build_rows(task.num_atoms(), neg, m_needs_false.start, m_needs_false.items);
}

void StubbornSets::add(std::uint32_t action) {
  if (m_stamp[action] == m_round) return;
  m_stamp[action] = m_round;
  m_queue.push_back(action);
}

void StubbornSets::add_all(const Rows& rows, std::uint32_t atom) {
  for (const std::uint32_t* it = rows.begin(atom); it != rows.end(atom); ++it) add(*it);
}

bool StubbornSets::add_achievers_of_unsatisfied(const std::vector<AtomId>& pos, const std::vector<AtomId>& neg,
                                                const State& s) {
  for (AtomId p : pos) {
    if (!s.test(p)) {
      add_all(m_adders, p.value);
      return true;
    }
  }
  for (AtomId p : neg) {
    if (s.test(p)) {
      add_all(m_deleters, p.value);
      return true;
    }
  }
  return false;
}

void StubbornSets::add_interfering(std::uint32_t action) {
  const GroundAction& a = m_task.actions()[action];
  for (AtomId p : a.pre_pos) add_all(m_deleters, p.value);  // they disable a
  for (AtomId p : a.pre_neg) add_all(m_adders, p.value);
  for (AtomId p : a.del) {
    add_all(m_needs_true, p.value);  // a disables them
    add_all(m_adders, p.value);      // conflicting effects
  }
  for (AtomId p : a.add) {
    add_all(m_needs_false, p.value);
    add_all(m_deleters, p.value);
  }
}

std::size_t StubbornSets::prune(const State& s, std::vector<ActionId>& applicable) {
  if (!m_enabled || applicable.size() <= 1) return 0;
  if (++m_round == 0) {  // stamps wrapped around: start afresh
    std::fill(m_stamp.begin(), m_stamp.end(), 0);
    m_round = 1;
  }
  m_queue.clear();
  if (!add_achievers_of_unsatisfied(m_task.goal_pos(), m_task.goal_neg(), s)) return 0;  // a goal state
  const std::size_t before = applicable.size();
  std::size_t applicable_in_set = 0;
  for (std::size_t i = 0; i < m_queue.size(); ++i) {
    const std::uint32_t a = m_queue[i];
    const GroundAction& action = m_task.actions()[a];
    if (GroundedTask::is_applicable(action, s)) {
      // Once every applicable action is in the set nothing can be pruned: the rest of the closure is not needed.
      if (++applicable_in_set == before) break;
      add_interfering(a);
    } else {
      add_achievers_of_unsatisfied(action.pre_pos, action.pre_neg, s);
    }
  }
  m_applicable += before;
  if (applicable_in_set == before) {
    ++m_calls;
    if (m_calls == check_after && m_pruned * 10 < m_applicable) m_enabled = false;
    return 0;
  }
  std::erase_if(applicable, [&](ActionId a) { return m_stamp[a.index()] != m_round; });
  const std::size_t removed = before - applicable.size();
  m_pruned += removed;
  if (++m_calls == check_after && m_pruned * 10 < m_applicable) m_enabled = false;
  return removed;
}

}  // namespace t2r::engine::search::detail
