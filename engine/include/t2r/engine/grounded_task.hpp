// The grounded task: ground atoms, ground actions and the one successor function everything shares.
//
// Overview: `ground()` (grounding.hpp) turns a Task into a GroundedTask once. Atoms of fluent predicates that are
// relaxed-reachable from the initial state (and from the atoms the caller says may change) get AtomIds; static atoms
// are kept in a side set; actions that are statically inapplicable or relaxed-unreachable are pruned. Every ground
// action is sorted atom-id lists. The simulator, validator, planners and the LLM verifier all step with
// `is_applicable` and `apply` below.
//
// Derived predicates (PDDL axioms) are atoms of the state like any other, but no action sets them: `apply` and every
// state this class makes (initial_state, state_from) recompute them from the basic atoms, stratum by stratum, with
// `evaluate_axioms`. A state made by hand must go through evaluate_axioms before it is tested.
//
//   GroundedTask g = ground(task).value();
//   State s = g.initial_state();
//   for (ActionId a : g.applicable_actions(s)) { State t = g.successor(s, a); ... }
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "t2r/domain/atom_index.hpp"
#include "t2r/domain/ids.hpp"
#include "t2r/domain/task.hpp"
#include "t2r/engine/state.hpp"

namespace t2r::engine {

using domain::ActionId;
using domain::GroundAtom;
using domain::GroundLiteral;
using domain::ObjectId;
using domain::SchemaId;

struct ConditionalEffect {
  std::vector<AtomId> pre_pos, pre_neg;  // evaluated in the state before the action
  std::vector<AtomId> add, del;
};

struct GroundAction {
  SchemaId schema;
  std::vector<ObjectId> args;
  std::vector<AtomId> pre_pos, pre_neg;  // sorted, fluent atoms only (static ones were checked at grounding)
  std::vector<AtomId> add, del;          // sorted; an atom both added and deleted is added (PDDL semantics)
  std::vector<ConditionalEffect> conditional;
  std::uint32_t cost = 1;
};

// A ground axiom: `head` holds if pre_pos all hold and pre_neg none (an alternative of its body, grounded).
struct GroundAxiom {
  AtomId head;
  std::vector<AtomId> pre_pos, pre_neg;  // sorted; a negated derived atom is of a lower stratum
};

struct ActionKey {
  SchemaId schema;
  std::vector<ObjectId> args;
  friend bool operator==(const ActionKey&, const ActionKey&) = default;
};
struct ActionKeyHash {
  std::size_t operator()(const ActionKey& k) const noexcept;
};

class GroundedTask {
 public:
  const domain::Task& task() const { return *m_task; }
  const domain::TaskPtr& task_ptr() const { return m_task; }
  const domain::Domain& domain() const { return m_task->domain(); }

  std::size_t num_atoms() const { return m_atoms.size(); }
  std::size_t num_actions() const { return m_actions.size(); }
  const GroundAtom& atom(AtomId a) const { return m_atoms[a.index()]; }
  const std::vector<GroundAtom>& atoms() const { return m_atoms; }
  const GroundAction& action(ActionId a) const { return m_actions[a.index()]; }
  const std::vector<GroundAction>& actions() const { return m_actions; }

  // none() when the atom is static or was never reachable.
  AtomId find_atom(const GroundAtom& a) const;
  // none() when the action does not exist in the grounding (pruned: never applicable from reachable states). A call
  // whose precondition has alternatives (an ADL `or`, `exists`, ...) is several ground actions with consecutive ids,
  // one per alternative: this gives the first, the second form the first applicable in `s` (the first if none is).
  ActionId find_action(SchemaId schema, const std::vector<ObjectId>& args) const;
  ActionId find_action(SchemaId schema, const std::vector<ObjectId>& args, const State& s) const;
  bool is_static_fact(const GroundAtom& a) const { return m_static_facts.contains(a); }
  bool is_static_predicate(domain::PredicateId p) const { return m_static_predicate[p.index()] != 0; }
  // Truth of any ground atom in a state: static facts from the task, fluent atoms from the state, unreachable false.
  bool holds(const GroundAtom& a, const State& s) const;
  bool holds(const GroundLiteral& l, const State& s) const { return holds(l.atom, s) != l.negated; }

  const State& initial_state() const { return m_init; }
  State make_state() const { return State(m_atoms.size()); }
  // Build a state from true ground atoms; atoms that have no AtomId are returned in `unknown` (if given).
  State state_from(const std::vector<GroundAtom>& true_atoms, std::vector<GroundAtom>* unknown = nullptr) const;

  const std::vector<AtomId>& goal_pos() const { return m_goal_pos; }
  const std::vector<AtomId>& goal_neg() const { return m_goal_neg; }
  // Goal literals that can never hold (static and false, or unreachable): the task is unsolvable if non-empty.
  const std::vector<GroundLiteral>& impossible_goals() const { return m_impossible_goals; }
  bool is_goal(const State& s) const;
  // Executes `plan` from `start` with the successor function below: true if every step applies in turn and the goal
  // holds at the end (how the planner checks a plan it maps back from symmetric states, and how its tests check
  // every plan).
  bool reaches_goal(const State& start, const std::vector<ActionId>& plan) const;

  // The successor function.
  bool is_applicable(ActionId a, const State& s) const { return is_applicable(m_actions[a.index()], s); }
  static bool is_applicable(const GroundAction& a, const State& s);
  // Applies `a` to `s` into `out`, which must start equal to `s`; `out` may be `s` itself (in-place update). The
  // derived atoms of `out` are recomputed.
  void apply(const GroundAction& a, const State& s, State& out) const {
    apply_effects(a, s, out);
    if (!m_axioms.empty()) evaluate_axioms(out);
  }
  State successor(const State& s, ActionId a) const {
    State out = s;
    apply(m_actions[a.index()], s, out);
    return out;
  }
  std::vector<ActionId> applicable_actions(const State& s) const;

  // Derived atoms (see the overview), in the order of their strata.
  const std::vector<GroundAxiom>& axioms() const { return m_axioms; }
  bool has_axioms() const { return !m_axioms.empty(); }
  bool is_derived(AtomId a) const { return !m_atom_stratum.empty() && m_atom_stratum[a.index()] != basic_stratum; }
  // Sets the derived atoms of `s` to what the axioms give from its basic atoms (whatever they were before).
  void evaluate_axioms(State& s) const;

  // `pick(apple, table)` in the domain's spelling: Pick(Apple, Table).
  std::string action_name(ActionId a) const;
  std::string atom_name(AtomId a) const { return m_task->to_string(m_atoms[a.index()]); }

 private:
  friend class Grounder;
  domain::TaskPtr m_task;
  std::vector<GroundAtom> m_atoms;
  domain::AtomIndex m_atom_ids;  // positions in m_atoms
  domain::AtomSet m_static_facts;
  std::vector<std::uint8_t> m_static_predicate;
  std::vector<GroundAction> m_actions;
  std::unordered_map<ActionKey, ActionId, ActionKeyHash> m_action_ids;
  static void apply_effects(const GroundAction& a, const State& s, State& out);
  std::vector<GroundAxiom> m_axioms;
  std::vector<std::uint32_t> m_stratum_begin;  // axioms of stratum k: [m_stratum_begin[k], m_stratum_begin[k+1])
  static constexpr std::uint32_t basic_stratum = UINT32_MAX;
  std::vector<std::uint32_t> m_atom_stratum;        // per atom: its stratum, basic_stratum if not derived (or empty)
  std::vector<std::uint32_t> m_same_stratum_reads;  // per axiom: positive body atoms of its own stratum
  std::vector<std::uint32_t> m_readers_start, m_readers;  // derived atom -> axioms of its stratum that read it
  std::vector<std::uint64_t> m_basic_mask;                // state words with the derived bits cleared
  State m_init;
  std::vector<AtomId> m_goal_pos, m_goal_neg;
  std::vector<GroundLiteral> m_impossible_goals;
};

}  // namespace t2r::engine
