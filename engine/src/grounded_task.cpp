#include "t2r/engine/grounded_task.hpp"

namespace t2r::engine {

std::size_t ActionKeyHash::operator()(const ActionKey& k) const noexcept {
  std::size_t h = k.schema.value * 0x9E3779B97F4A7C15ull;
  for (ObjectId o : k.args) h = (h ^ o.value) * 0x100000001B3ull + (h >> 29);
  return h;
}

AtomId GroundedTask::find_atom(const GroundAtom& a) const {
  const std::uint32_t i = m_atom_ids.find(a, [&](std::uint32_t k) -> const GroundAtom& { return m_atoms[k]; });
  return i == domain::AtomIndex::none ? AtomId::none() : AtomId{i};
}

ActionId GroundedTask::find_action(SchemaId schema, const std::vector<ObjectId>& args) const {
  auto it = m_action_ids.find(ActionKey{schema, args});
  return it == m_action_ids.end() ? ActionId::none() : it->second;
}

ActionId GroundedTask::find_action(SchemaId schema, const std::vector<ObjectId>& args, const State& s) const {
  const ActionId first = find_action(schema, args);
  if (!first.valid()) return first;
  for (std::size_t i = first.index(); i < m_actions.size(); ++i) {
    const GroundAction& a = m_actions[i];
    if (a.schema != schema || a.args != args) break;
    if (is_applicable(a, s)) return ActionId{static_cast<std::uint32_t>(i)};
  }
  return first;
}

bool GroundedTask::holds(const GroundAtom& a, const State& s) const {
  if (is_static_predicate(a.predicate)) return is_static_fact(a);
  AtomId id = find_atom(a);
  return id.valid() && s.test(id);
}

State GroundedTask::state_from(const std::vector<GroundAtom>& true_atoms, std::vector<GroundAtom>* unknown) const {
  State s = make_state();
  for (const auto& a : true_atoms) {
    AtomId id = find_atom(a);
    if (id.valid())
      s.set(id);
    else if (unknown && !(is_static_predicate(a.predicate) && is_static_fact(a)))
      unknown->push_back(a);
  }
  evaluate_axioms(s);
  return s;
}

bool GroundedTask::is_goal(const State& s) const {
  if (!m_impossible_goals.empty()) return false;
  for (AtomId a : m_goal_pos) {
    if (!s.test(a)) return false;
  }
  for (AtomId a : m_goal_neg) {
    if (s.test(a)) return false;
  }
  return true;
}

bool GroundedTask::reaches_goal(const State& start, const std::vector<ActionId>& plan) const {
  State s = start;
  for (ActionId a : plan) {
    if (!is_applicable(a, s)) return false;
    apply(action(a), s, s);
  }
  return is_goal(s);
}

namespace {
inline bool condition_holds(const std::vector<AtomId>& pos, const std::vector<AtomId>& neg, const State& s) {
  for (AtomId a : pos) {
    if (!s.test(a)) return false;
  }
  for (AtomId a : neg) {
    if (s.test(a)) return false;
  }
  return true;
}
}  // namespace

bool GroundedTask::is_applicable(const GroundAction& a, const State& s) {
  return condition_holds(a.pre_pos, a.pre_neg, s);
}

void GroundedTask::evaluate_axioms(State& s) const {
  if (m_axioms.empty()) return;
  auto& w = s.words();
  for (std::size_t i = 0; i < w.size(); ++i) w[i] &= m_basic_mask[i];
  // Stratum by stratum: what a body reads from other strata (negated atoms included) is final before the stratum
  // starts. Within one, each axiom counts the atoms of its own stratum it still waits for; a head that becomes true
  // is queued once and lowers the counts of its readers (the least fixpoint, in time linear in the axioms' size).
  thread_local std::vector<std::uint32_t> waiting, queue;
  constexpr std::uint32_t off = UINT32_MAX;  // the axiom's other literals are false: it cannot fire in this state
  waiting.resize(m_axioms.size());
  auto fire = [&](AtomId head) {
    if (s.test(head)) return;
    s.set(head);
    queue.push_back(head.value);
  };
  for (std::size_t k = 0; k + 1 < m_stratum_begin.size(); ++k) {
    queue.clear();
    for (std::uint32_t i = m_stratum_begin[k]; i < m_stratum_begin[k + 1]; ++i) {
      const GroundAxiom& ax = m_axioms[i];
      bool ok = true;
      for (AtomId p : ax.pre_pos)
        if (m_atom_stratum[p.index()] != k && !s.test(p)) {
          ok = false;
          break;
        }
      for (std::size_t j = 0; ok && j < ax.pre_neg.size(); ++j) ok = !s.test(ax.pre_neg[j]);
      waiting[i] = ok ? m_same_stratum_reads[i] : off;
      if (waiting[i] == 0) fire(ax.head);
    }
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const std::uint32_t a = queue[q];
      for (std::uint32_t r = m_readers_start[a]; r < m_readers_start[a + 1]; ++r) {
        const std::uint32_t i = m_readers[r];
        if (waiting[i] != off && --waiting[i] == 0) fire(m_axioms[i].head);
      }
    }
  }
}

void GroundedTask::apply_effects(const GroundAction& a, const State& s, State& out) {
  // Conditions of conditional effects are evaluated in the state before the action; deletes happen before adds.
  std::uint64_t fired_small = 0;
  std::vector<bool> fired_large;
  const std::size_t nc = a.conditional.size();
  if (nc > 64) fired_large.resize(nc);
  for (std::size_t i = 0; i < nc; ++i) {
    bool f = condition_holds(a.conditional[i].pre_pos, a.conditional[i].pre_neg, s);
    if (nc > 64)
      fired_large[i] = f;
    else if (f)
      fired_small |= std::uint64_t{1} << i;
  }
  auto fired = [&](std::size_t i) {
    return nc > 64 ? static_cast<bool>(fired_large[i]) : ((fired_small >> i) & 1u) != 0;
  };
  for (AtomId d : a.del) out.reset(d);
  for (std::size_t i = 0; i < nc; ++i) {
    if (fired(i)) {
      for (AtomId d : a.conditional[i].del) out.reset(d);
    }
  }
  for (AtomId x : a.add) out.set(x);
  for (std::size_t i = 0; i < nc; ++i) {
    if (fired(i)) {
      for (AtomId x : a.conditional[i].add) out.set(x);
    }
  }
}

std::vector<ActionId> GroundedTask::applicable_actions(const State& s) const {
  std::vector<ActionId> out;
  for (std::size_t i = 0; i < m_actions.size(); ++i) {
    if (is_applicable(m_actions[i], s)) out.push_back(ActionId{static_cast<std::uint32_t>(i)});
  }
  return out;
}

std::string GroundedTask::action_name(ActionId id) const {
  const GroundAction& a = m_actions[id.index()];
  std::string s = domain().schema(a.schema).name + "(";
  for (std::size_t i = 0; i < a.args.size(); ++i) {
    if (i) s += ", ";
    s += task().object(a.args[i]).name;
  }
  return s + ")";
}

}  // namespace t2r::engine
