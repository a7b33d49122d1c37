#include "landmarks.hpp"

#include <algorithm>
#include <map>

namespace t2r::engine::search::detail {

namespace {
constexpr std::uint32_t none = UINT32_MAX;
}  // namespace

LandmarkGraph::LandmarkGraph(const GroundedTask& task, const RelaxedTask& rt, const State& start)
    : m_rt(rt),
      m_start(start),
      m_fact_landmark(rt.num_atoms(), none),
      m_unsat(rt.ops().size()),
      m_reached(rt.num_atoms()),
      m_forbidden(rt.num_atoms()) {
  rt.true_atoms(start, m_start_atoms);
  for (AtomId g : task.goal_pos()) add({g.value}, true);
  for (AtomId g : task.goal_neg())
    if (rt.complement(g) != RelaxedTask::no_complement) add({rt.complement(g)}, true);  // a derived atom has none
  const auto& ops = rt.ops();
  const auto& pre = rt.pre_atoms();
  std::map<std::vector<std::uint32_t>, std::uint32_t> disjunctive;
  std::vector<std::uint32_t> achievers, count(rt.num_atoms(), 0), touched;
  // A precondition group: the atoms of one predicate that agree on every argument but one, and how many first
  // achievers have one of them (each achiever counted once).
  struct Group {
    std::vector<std::uint32_t> atoms;
    std::uint32_t achievers = 0, last = none;
  };
  std::map<std::vector<std::uint32_t>, Group> groups;
  std::vector<std::uint32_t> key;
  // The vector grows while it is walked: each new landmark is backchained from in turn.
  for (std::uint32_t i = 0; i < m_landmarks.size(); ++i) {
    if (m_landmarks[i].true_at_start) continue;
    first_achievers(m_landmarks[i], achievers);
    if (achievers.empty()) continue;  // unreachable: the search proves it
    const auto n = static_cast<std::uint32_t>(achievers.size());
    touched.clear();
    groups.clear();
    for (std::uint32_t k = 0; k < n; ++k) {
      const RelaxedOp& op = ops[achievers[k]];
      for (std::uint32_t p = op.pre_begin; p < op.pre_end; ++p) {
        const std::uint32_t a = pre[p];
        // A complement the achievers share is not made a landmark ("not p" is one only as a negative goal): in the
        // kitchen tasks these are "the cabinet is not closed" and the like, and counting them sent greedy search to
        // open things early, on detours (heat_apple_slice with ff,lmcount: 19 steps instead of 17).
        if (a == rt.true_atom() || rt.is_complement(a)) continue;
        if (count[a]++ == 0) touched.push_back(a);
        const GroundAtom& ga = task.atom(AtomId{a});
        for (std::size_t pos = 0; pos < ga.args.size() && ga.args.size() > 1; ++pos) {
          key.assign({ga.predicate.value, static_cast<std::uint32_t>(pos)});
          for (std::size_t q = 0; q < ga.args.size(); ++q)
            if (q != pos) key.push_back(ga.args[q].value);
          Group& g = groups[key];
          if (g.last != k) {
            g.last = k;
            ++g.achievers;
          }
          g.atoms.push_back(a);
        }
      }
    }
    std::vector<std::uint32_t> shared;
    for (std::uint32_t a : touched) {
      if (count[a] == n) shared.push_back(a);
      count[a] = 0;
    }
    for (std::uint32_t a : shared) add_ordering(add({a}, false), i);
    for (auto& [k, g] : groups) {
      if (g.achievers != n) continue;
      std::sort(g.atoms.begin(), g.atoms.end());
      g.atoms.erase(std::unique(g.atoms.begin(), g.atoms.end()), g.atoms.end());
      if (g.atoms.size() < 2 || g.atoms.size() > max_disjunction) continue;
      // A disjunction over a fact landmark says less than the fact landmark itself.
      if (std::any_of(g.atoms.begin(), g.atoms.end(), [&](std::uint32_t a) { return m_fact_landmark[a] != none; }))
        continue;
      auto [it, is_new] = disjunctive.try_emplace(g.atoms, static_cast<std::uint32_t>(m_landmarks.size()));
      if (is_new) add(g.atoms, false);
      add_ordering(it->second, i);
    }
  }
}

std::uint32_t LandmarkGraph::add(std::vector<std::uint32_t> atoms, bool goal) {
  if (atoms.size() == 1 && m_fact_landmark[atoms[0]] != none) {
    Landmark& lm = m_landmarks[m_fact_landmark[atoms[0]]];
    lm.goal = lm.goal || goal;
    return m_fact_landmark[atoms[0]];
  }
  const auto index = static_cast<std::uint32_t>(m_landmarks.size());
  Landmark lm;
  lm.goal = goal;
  if (atoms.size() == 1) m_fact_landmark[atoms[0]] = index;
  lm.atoms = std::move(atoms);
  lm.true_at_start = lm.holds(m_rt, m_start);
  m_landmarks.push_back(std::move(lm));
  return index;
}

void LandmarkGraph::add_ordering(std::uint32_t parent, std::uint32_t child) {
  if (parent == child) return;
  auto& ch = m_landmarks[parent].children;
  if (std::find(ch.begin(), ch.end(), child) != ch.end()) return;
  ch.push_back(child);
  m_landmarks[child].parents.push_back(parent);
}

void LandmarkGraph::first_achievers(const Landmark& lm, std::vector<std::uint32_t>& out) {
  out.clear();
  const auto& ops = m_rt.ops();
  const auto& eff = m_rt.eff_atoms();
  for (std::size_t o = 0; o < ops.size(); ++o) m_unsat[o] = ops[o].pre_end - ops[o].pre_begin;
  std::fill(m_reached.begin(), m_reached.end(), 0);
  for (std::uint32_t a : lm.atoms) m_forbidden[a] = 1;
  m_queue.clear();
  auto reach = [&](std::uint32_t a) {
    if (m_reached[a] || m_forbidden[a]) return;
    m_reached[a] = 1;
    m_queue.push_back(a);
  };
  for (std::uint32_t a : m_start_atoms) reach(a);  // the true atom among them
  for (std::size_t q = 0; q < m_queue.size(); ++q) {
    for (const std::uint32_t* it = m_rt.pre_of_begin(m_queue[q]); it != m_rt.pre_of_end(m_queue[q]); ++it) {
      const RelaxedOp& op = ops[*it];
      if (--m_unsat[*it] != 0) continue;
      // An operator that adds the landmark is not applied: the landmark must not hold.
      bool adds_lm = false;
      for (std::uint32_t k = op.eff_begin; k < op.eff_end && !adds_lm; ++k) adds_lm = m_forbidden[eff[k]] != 0;
      if (adds_lm) continue;
      for (std::uint32_t k = op.eff_begin; k < op.eff_end; ++k) reach(eff[k]);
    }
  }
  for (std::uint32_t a : lm.atoms) {
    for (const std::uint32_t* it = m_rt.ach_begin(a); it != m_rt.ach_end(a); ++it)
      if (m_unsat[*it] == 0) out.push_back(*it);
  }
  for (std::uint32_t a : lm.atoms) m_forbidden[a] = 0;
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

}  // namespace t2r::engine::search::detail
