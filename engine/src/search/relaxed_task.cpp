#include "relaxed_task.hpp"

#include <algorithm>
#include <bit>
#include <cassert>

#include "compressed_rows.hpp"

namespace t2r::engine::search::detail {

namespace {
Cost saturating_add(Cost a, Cost b) {
  if (a == Heuristic::infinity || b == Heuristic::infinity) return Heuristic::infinity;
  return a > Heuristic::infinity - b ? Heuristic::infinity : a + b;
}

// The basic task atoms that some precondition, effect condition, axiom body or goal needs false, ascending. A derived
// atom gets no complement (no effect maintains it): a condition that needs one false drops it, which only relaxes.
std::vector<AtomId> negatively_used(const GroundedTask& task) {
  std::vector<std::uint8_t> used(task.num_atoms(), 0);
  auto mark = [&](const std::vector<AtomId>& atoms) {
    for (AtomId p : atoms) used[p.index()] = 1;
  };
  for (const GroundAction& a : task.actions()) {
    mark(a.pre_neg);
    for (const ConditionalEffect& ce : a.conditional) mark(ce.pre_neg);
  }
  for (const GroundAxiom& x : task.axioms()) mark(x.pre_neg);
  mark(task.goal_neg());
  std::vector<AtomId> out;
  for (std::uint32_t p = 0; p < used.size(); ++p)
    if (used[p] && !task.is_derived(AtomId{p})) out.push_back(AtomId{p});
  return out;
}

bool contains(const std::vector<AtomId>& atoms, AtomId p) {
  return std::find(atoms.begin(), atoms.end(), p) != atoms.end();
}

}  // namespace

RelaxedTask::RelaxedTask(const GroundedTask& task) {
  const auto n = static_cast<std::uint32_t>(task.num_atoms());
  m_num_task_atoms = n;
  m_negated = negatively_used(task);
  m_complement.assign(n, no_complement);
  for (std::uint32_t k = 0; k < m_negated.size(); ++k) m_complement[m_negated[k].index()] = n + k;
  m_true = n + static_cast<std::uint32_t>(m_negated.size());
  m_goal = m_true + 1;
  m_impossible = !task.impossible_goals().empty();
  const auto num_actions = static_cast<std::uint32_t>(task.num_actions());
  m_slot_cost.resize(num_actions + 1, 0);
  auto add_op = [&](std::uint32_t slot, const std::vector<std::uint32_t>& pre, const std::vector<std::uint32_t>& eff) {
    if (eff.empty()) return;
    RelaxedOp op{slot, static_cast<std::uint32_t>(m_pre.size()), 0, static_cast<std::uint32_t>(m_eff.size()), 0};
    if (pre.empty())
      m_pre.push_back(m_true);
    else
      m_pre.insert(m_pre.end(), pre.begin(), pre.end());
    m_eff.insert(m_eff.end(), eff.begin(), eff.end());
    op.pre_end = static_cast<std::uint32_t>(m_pre.size());
    op.eff_end = static_cast<std::uint32_t>(m_eff.size());
    m_ops.push_back(op);
  };
  // A condition's positive atoms, then the complements of its negative ones (ids above every task atom: a sorted
  // condition stays sorted).
  auto add_condition = [&](const std::vector<AtomId>& pos, const std::vector<AtomId>& neg,
                           std::vector<std::uint32_t>& out) {
    for (AtomId p : pos) out.push_back(p.value);
    for (AtomId p : neg)
      if (m_complement[p.index()] != no_complement) out.push_back(m_complement[p.index()]);
  };
  // An effect's adds, and "not p" for each complemented p it deletes, unless an add of the effect or of the action
  // keeps p true (an atom both added and deleted is added). A conditional add elsewhere in the action is not
  // excluded: it may not fire, and a relaxation may only over-approximate.
  auto add_effect = [&](const std::vector<AtomId>& add, const std::vector<AtomId>& del,
                        const std::vector<AtomId>& action_add, std::vector<std::uint32_t>& out) {
    for (AtomId a : add) out.push_back(a.value);
    for (AtomId d : del) {
      const std::uint32_t c = m_complement[d.index()];
      if (c != no_complement && !contains(add, d) && !contains(action_add, d)) out.push_back(c);
    }
  };
  std::vector<std::uint32_t> pre, eff, cpre;
  for (std::uint32_t i = 0; i < num_actions; ++i) {
    const GroundAction& a = task.actions()[i];
    m_slot_cost[i] = a.cost;
    pre.clear();
    add_condition(a.pre_pos, a.pre_neg, pre);
    eff.clear();
    add_effect(a.add, a.del, a.add, eff);
    add_op(i, pre, eff);
    for (const ConditionalEffect& ce : a.conditional) {
      cpre = pre;
      add_condition(ce.pre_pos, ce.pre_neg, cpre);
      std::sort(cpre.begin(), cpre.end());
      cpre.erase(std::unique(cpre.begin(), cpre.end()), cpre.end());
      eff.clear();
      add_effect(ce.add, ce.del, a.add, eff);
      add_op(i, cpre, eff);
    }
  }
  // An axiom is a free operator (the goal operator's slot, cost 0) from its body to its head.
  for (const GroundAxiom& x : task.axioms()) {
    pre.clear();
    add_condition(x.pre_pos, x.pre_neg, pre);
    add_op(num_actions, pre, {x.head.value});
  }
  pre.clear();
  add_condition(task.goal_pos(), task.goal_neg(), pre);
  add_op(num_actions, pre, {m_goal});

  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::uint32_t o = 0; o < m_ops.size(); ++o)
    for (std::uint32_t k = m_ops[o].pre_begin; k < m_ops[o].pre_end; ++k) pairs.emplace_back(m_pre[k], o);
  build_rows(num_atoms(), pairs, m_pre_of_start, m_pre_of);
  for (const RelaxedOp& op : m_ops) m_pre_count.push_back(op.pre_end - op.pre_begin);
  pairs.clear();
  for (std::uint32_t o = 0; o < m_ops.size(); ++o)
    for (std::uint32_t k = m_ops[o].eff_begin; k < m_ops[o].eff_end; ++k) pairs.emplace_back(m_eff[k], o);
  build_rows(num_atoms(), pairs, m_ach_start, m_ach);
  pairs.clear();
  for (std::uint32_t o = 0; o < m_ops.size(); ++o) pairs.emplace_back(m_ops[o].slot, o);
  build_rows(num_slots(), pairs, m_slot_ops_start, m_slot_ops);
}

void RelaxedTask::true_atoms(const State& s, std::vector<std::uint32_t>& out) const {
  out.clear();
  // The task atoms by their bits (holds() reads the same bits), then the complements, then the true atom.
  const auto& words = s.words();
  for (std::size_t w = 0; w < words.size(); ++w) {
    for (std::uint64_t bits = words[w]; bits != 0; bits &= bits - 1)
      out.push_back(static_cast<std::uint32_t>(w * 64 + static_cast<std::size_t>(std::countr_zero(bits))));
  }
  for (std::uint32_t c = m_num_task_atoms; c < m_true; ++c)
    if (holds(c, s)) out.push_back(c);
  out.push_back(m_true);
}

RelaxedExploration::RelaxedExploration(const RelaxedTask& rt)
    : m_rt(rt),
      m_atom_cost(rt.num_atoms()),
      m_op_value(rt.ops().size()),
      m_unsat(rt.ops().size()),
      m_pcf(rt.ops().size()),
      m_supporter(rt.num_atoms()) {}

void RelaxedExploration::seed(const State& s) {
  std::fill(m_atom_cost.begin(), m_atom_cost.end(), Heuristic::infinity);
  m_rt.true_atoms(s, m_seeds);
  for (std::uint32_t a : m_seeds) {
    m_atom_cost[a] = 0;
    m_supporter[a] = UINT32_MAX;
    push(0, a);
  }
}

void RelaxedExploration::run(const State& s, const Cost* slot_cost, bool additive) {
  if (additive) {
    run_additive(s, slot_cost);
    return;
  }
  seed(s);
  std::copy(m_rt.pre_counts().begin(), m_rt.pre_counts().end(), m_unsat.begin());
  std::fill(m_op_value.begin(), m_op_value.end(), 0);
  std::fill(m_pcf.begin(), m_pcf.end(), no_choice);
  const auto& ops = m_rt.ops();
  const auto& eff = m_rt.eff_atoms();
  auto settle = [&](Cost c, std::uint32_t a) {
    for (const std::uint32_t* it = m_rt.pre_of_begin(a); it != m_rt.pre_of_end(a); ++it) {
      const std::uint32_t o = *it;
      m_op_value[o] = std::max(m_op_value[o], c);
      if (--m_unsat[o] != 0) continue;
      m_pcf[o] = a;
      const Cost v = saturating_add(m_op_value[o], slot_cost[ops[o].slot]);
      if (v == Heuristic::infinity) continue;
      for (std::uint32_t k = ops[o].eff_begin; k < ops[o].eff_end; ++k) {
        const std::uint32_t e = eff[k];
        if (v < m_atom_cost[e]) {
          m_atom_cost[e] = v;
          m_supporter[e] = o;
          push(v, e);
        }
      }
    }
  };
  drain(settle);
}

// h_add: an operator's value starts at its cost and collects its preconditions' costs; value, unsatisfied count and
// effect range sit in one 16-byte record, so a precondition edge touches one cache line of operator data (three
// arrays before: 15-30 % slower on tasks of 10^4 operators). No precondition choice is kept (only LM-cut uses it).
void RelaxedExploration::run_additive(const State& s, const Cost* slot_cost) {
  seed(s);
  const auto& ops = m_rt.ops();
  const std::size_t n = ops.size();
  if (m_hot.size() != n + 1) {
    m_hot.resize(n + 1);
    for (std::size_t o = 0; o < n; ++o) m_hot[o].eff_begin = ops[o].eff_begin;
    m_hot[n].eff_begin = n == 0 ? 0 : ops[n - 1].eff_end;
  }
  const std::uint32_t* pre_count = m_rt.pre_counts().data();
  for (std::size_t o = 0; o < n; ++o) {
    m_hot[o].value = slot_cost[ops[o].slot];
    m_hot[o].unsat = pre_count[o];
  }
  const std::uint32_t* eff = m_rt.eff_atoms().data();
  const std::uint32_t* pre_of = m_rt.pre_of_begin(0);
  const std::uint32_t* pre_of_start = m_rt.pre_of_starts();
  HotOp* hot = m_hot.data();
  Cost* atom_cost = m_atom_cost.data();
  auto settle = [&](Cost c, std::uint32_t a) {
    for (std::uint32_t j = pre_of_start[a]; j < pre_of_start[a + 1]; ++j) {
      const std::uint32_t o = pre_of[j];
      HotOp& h = hot[o];
      const Cost v = h.value = saturating_add(h.value, c);
      if (--h.unsat != 0 || v == Heuristic::infinity) continue;
      for (std::uint32_t k = h.eff_begin, end = hot[o + 1].eff_begin; k < end; ++k) {
        const std::uint32_t e = eff[k];
        if (v < atom_cost[e]) {
          atom_cost[e] = v;
          m_supporter[e] = o;
          push(v, e);
        }
      }
    }
  };
  drain(settle);
}

void RelaxedExploration::lower_costs(const std::vector<std::uint32_t>& lowered, const Cost* slot_cost) {
  const auto& ops = m_rt.ops();
  const auto& pre = m_rt.pre_atoms();
  const auto& eff = m_rt.eff_atoms();
  // Costs only decrease, and an atom settled at c queues its effects at >= c: the same buckets serve, starting from
  // the cheapest lowered effect.
  Cost first = Heuristic::infinity;
  auto reach_effects = [&](std::uint32_t o) {
    const Cost v = saturating_add(m_op_value[o], slot_cost[ops[o].slot]);
    if (v == Heuristic::infinity) return;
    for (std::uint32_t k = ops[o].eff_begin; k < ops[o].eff_end; ++k) {
      const std::uint32_t e = eff[k];
      if (v < m_atom_cost[e]) {
        m_atom_cost[e] = v;
        m_supporter[e] = o;
        first = std::min(first, v);
        push(v, e);
      }
    }
  };
  for (std::uint32_t slot : lowered) {
    for (const std::uint32_t* it = m_rt.slot_ops_begin(slot); it != m_rt.slot_ops_end(slot); ++it)
      if (op_reached(*it)) reach_effects(*it);
  }
  if (first == Heuristic::infinity) return;
  auto settle = [&](Cost, std::uint32_t a) {
    for (const std::uint32_t* it = m_rt.pre_of_begin(a); it != m_rt.pre_of_end(a); ++it) {
      const std::uint32_t o = *it;
      // Only an operator whose costliest precondition was `a` can get cheaper (or change its choice).
      if (m_pcf[o] != a) continue;  // not reached (no_choice), or `a` is not its costliest precondition
      // Keep `a` as the choice while it is still a costliest precondition (ties change the cuts LM-cut finds).
      Cost best = m_atom_cost[a];
      std::uint32_t choice = a;
      for (std::uint32_t k = ops[o].pre_begin; k < ops[o].pre_end; ++k) {
        if (m_atom_cost[pre[k]] > best) {
          best = m_atom_cost[pre[k]];
          choice = pre[k];
        }
      }
      m_pcf[o] = choice;
      if (best < m_op_value[o]) {
        m_op_value[o] = best;
        reach_effects(o);
      }
    }
  };
  drain(settle, static_cast<std::size_t>(std::min(first, bucket_limit)));
}

void RelaxedExploration::push_slow(Cost c, std::uint32_t atom) {
  if (c < bucket_limit) {
    const auto i = static_cast<std::size_t>(c);
    if (m_buckets.size() <= i) m_buckets.resize(i + 1);
    m_buckets[i].push_back(atom);
  } else {
    m_queue.emplace(c, atom);
  }
}

}  // namespace t2r::engine::search::detail
