#include "t2r/engine/grounding.hpp"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <tuple>

#include <fmt/format.h>

#include "t2r/engine/validator.hpp"

namespace t2r::engine {

using domain::Condition;
using domain::Domain;
using domain::Literal;
using domain::Parameter;
using domain::Schema;
using domain::Task;
using domain::Term;

// Builds a GroundedTask. Friend of GroundedTask.
class Grounder {
 public:
  Grounder(const domain::TaskPtr& task, const GroundingOptions& options)
      : m_task(task), m_t(*task), m_d(task->domain()), m_options(options) {}

  domain::Expected<GroundedTask> run() {
    m_g.m_task = m_task;
    m_fluent.assign(m_d.predicates().size(), 0);
    for (std::size_t p = 0; p < m_fluent.size(); ++p)
      m_fluent[p] = m_d.is_static(domain::PredicateId{static_cast<std::uint32_t>(p)}) ? 0 : 1;
    for (const auto& a : m_options.may_change) m_fluent[a.predicate.index()] = 1;
    m_g.m_static_predicate.resize(m_fluent.size());
    for (std::size_t p = 0; p < m_fluent.size(); ++p) m_g.m_static_predicate[p] = m_fluent[p] ? 0 : 1;

    for (const auto& a : m_t.init()) {
      if (m_fluent[a.predicate.index()])
        m_reached.insert(a);
      else
        m_g.m_static_facts.insert(a);
    }
    for (const auto& a : m_options.may_change) m_reached.insert(a);

    prepare_schemas();
    if (m_options.only_actions) {
      collect_given_calls();
      // One pass: every atom the calls can add, whatever their fluent conditions (see GroundingOptions).
      m_assume_fluent = true;
      for (const ActionKey& k : m_calls) relaxed_apply(k.schema.index(), k.args);
      m_assume_fluent = false;
    }
    // Relaxed fixpoint: keep instantiating every schema until no new atom appears. The reached atoms only grow, so
    // a pass with more relaxed-applicable bindings than max_actions proves the task grounds to too many actions.
    while (!m_options.only_actions) {
      std::size_t before = m_reached.size();
      std::size_t applicable = 0;
      for (std::size_t s = 0; s < m_d.schemas().size() && m_stop == Stop::None; ++s) {
        enumerate(s, [&](const std::vector<ObjectId>& binding) {
          if (++applicable > m_options.max_actions) return stop(Stop::TooManyActions, s);
          relaxed_apply(s, binding);
          return true;
        });
      }
      if (m_stop != Stop::None || m_reached.size() == before) break;
    }
    // Numbering the atoms takes a while on a large task: not after the deadline.
    if (m_stop == Stop::None && std::chrono::steady_clock::now() >= m_options.deadline) stop(Stop::Deadline);
    if (m_stop != Stop::None) return stopped();

    // Number the reachable atoms in a fixed order so ids do not depend on hashing.
    m_g.m_atoms.assign(m_reached.begin(), m_reached.end());
    std::sort(m_g.m_atoms.begin(), m_g.m_atoms.end());
    for (std::size_t i = 0; i < m_g.m_atoms.size(); ++i)
      m_g.m_atom_ids.emplace(m_g.m_atoms[i], AtomId{static_cast<std::uint32_t>(i)});

    for (const ActionKey& k : m_calls) make_action(k.schema.index(), k.args);
    for (std::size_t s = 0; s < m_d.schemas().size() && m_stop == Stop::None && !m_options.only_actions; ++s) {
      enumerate(s, [&](const std::vector<ObjectId>& binding) {
        if (m_g.m_actions.size() >= m_options.max_actions) return stop(Stop::TooManyActions, s);
        make_action(s, binding);
        if (m_options.memory_limit_bytes != 0 && m_action_bytes > m_options.memory_limit_bytes)
          return stop(Stop::Memory);
        return true;
      });
    }
    if (m_stop != Stop::None) return stopped();
    if (m_reordered) sort_actions();
    domain::Diagnostics warnings;
    if (m_undefined_cost != 0) undefined_cost_warning(warnings);

    m_g.m_init = m_g.make_state();
    for (const auto& a : m_t.init()) {
      AtomId id = m_g.find_atom(a);
      if (id.valid()) m_g.m_init.set(id);
    }
    for (const auto& l : m_t.goal()) {
      if (!m_fluent[l.atom.predicate.index()]) {
        if (m_g.is_static_fact(l.atom) == l.negated) m_g.m_impossible_goals.push_back(l);
        continue;
      }
      AtomId id = m_g.find_atom(l.atom);
      if (!id.valid()) {
        if (!l.negated) m_g.m_impossible_goals.push_back(l);
        continue;
      }
      (l.negated ? m_g.m_goal_neg : m_g.m_goal_pos).push_back(id);
    }
    sort_unique(m_g.m_goal_pos);
    sort_unique(m_g.m_goal_neg);
    return domain::Expected<GroundedTask>(std::move(m_g), std::move(warnings));
  }

 private:
  // A literal is checked as soon as all the variables it mentions are bound.
  struct PreparedCondition {
    std::vector<std::vector<const Literal*>> by_depth;  // index: number of bound variables when it becomes checkable
  };
  struct PreparedSchema {
    std::vector<std::vector<ObjectId>> candidates;  // per parameter
    std::vector<std::size_t> order;                 // the parameters in the order they are bound
    PreparedCondition pre;                          // by_depth: number of parameters bound in that order
  };

  static void sort_unique(std::vector<AtomId>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }

  // A literal is checkable once the variable bound last among its own is: `position` is where each variable comes in
  // the binding order (none: variables are bound in index order). Literals of variables before first_var wait for it.
  static PreparedCondition prepare(const Condition& c, std::size_t num_vars, std::size_t first_var,
                                   const std::vector<std::size_t>* position = nullptr) {
    PreparedCondition pc;
    pc.by_depth.resize(num_vars + 1);
    for (const Literal& l : c.literals) {
      std::size_t depth = first_var;
      for (const Term& t : l.args)
        if (t.is_variable()) depth = std::max<std::size_t>(depth, (position ? (*position)[t.index] : t.index) + 1);
      pc.by_depth[depth].push_back(&l);
    }
    return pc;
  }

  // Whether relaxed_holds can be false for the literal (a negated fluent atom is assumed satisfiable).
  bool prunes(const Literal& l) const {
    return l.kind == Literal::Kind::Equality || !m_fluent[l.predicate.index()] || !l.negated;
  }

  // The order the parameters are bound in: next the one that makes the most pruning precondition literals
  // checkable, then the one in the most such literals, then the one with fewer candidates, then declaration order.
  // `(q ?a ?e) (q ?b ?e)` binds ?e first, so each literal prunes as soon as its other variable is bound.
  std::vector<std::size_t> binding_order(const Schema& s, const std::vector<std::vector<ObjectId>>& candidates) const {
    const std::size_t n = s.params.size();
    std::vector<std::vector<std::size_t>> vars;  // per pruning literal: its variables
    for (const Literal& l : s.precondition.literals) {
      if (!prunes(l)) continue;
      std::vector<std::size_t> v;
      for (const Term& t : l.args)
        if (t.is_variable()) v.push_back(t.index);
      vars.push_back(std::move(v));
    }
    std::vector<std::size_t> order;
    std::vector<char> bound(n, 0);
    for (std::size_t step = 0; step < n; ++step) {
      std::size_t best = n;
      std::tuple<std::size_t, std::size_t, std::size_t> best_key{};
      for (std::size_t v = 0; v < n; ++v) {
        if (bound[v]) continue;
        std::size_t completes = 0, mentions = 0;
        for (const auto& lv : vars) {
          if (std::find(lv.begin(), lv.end(), v) == lv.end()) continue;
          ++mentions;
          completes += std::all_of(lv.begin(), lv.end(), [&](std::size_t w) { return w == v || bound[w]; });
        }
        std::tuple<std::size_t, std::size_t, std::size_t> key{completes, mentions, SIZE_MAX - candidates[v].size()};
        if (best == n || key > best_key) {
          best = v;
          best_key = key;
        }
      }
      bound[best] = 1;
      order.push_back(best);
    }
    return order;
  }

  void prepare_schemas() {
    for (const Schema& s : m_d.schemas()) {
      PreparedSchema ps;
      for (const Parameter& p : s.params) ps.candidates.push_back(m_t.objects_of(p.type));
      ps.order = binding_order(s, ps.candidates);
      std::vector<std::size_t> position(s.params.size());
      for (std::size_t i = 0; i < ps.order.size(); ++i) position[ps.order[i]] = i;
      ps.pre = prepare(s.precondition, s.params.size(), 0, &position);
      m_reordered = m_reordered || !std::is_sorted(ps.order.begin(), ps.order.end());
      m_prepared.push_back(std::move(ps));
    }
  }

  // The given calls that fit their schema (arity, argument types), each once, in the order sort_actions gives.
  void collect_given_calls() {
    for (const ActionKey& k : *m_options.only_actions) {
      if (k.schema.index() >= m_d.schemas().size()) continue;
      const Schema& s = m_d.schemas()[k.schema.index()];
      bool fits = k.args.size() == s.params.size();
      for (std::size_t i = 0; fits && i < k.args.size(); ++i)
        fits = k.args[i].index() < m_t.objects().size() && m_t.is_of_type(k.args[i], s.params[i].type);
      if (fits) m_calls.push_back(k);
    }
    std::sort(m_calls.begin(), m_calls.end(), [](const ActionKey& x, const ActionKey& y) {
      return x.schema != y.schema ? x.schema < y.schema : x.args < y.args;
    });
    m_calls.erase(std::unique(m_calls.begin(), m_calls.end()), m_calls.end());
  }

  // Actions in the order of their schema and then their arguments' ids (what declaration-order binding gives), so
  // action ids do not depend on the binding order.
  void sort_actions() {
    auto& acts = m_g.m_actions;
    std::sort(acts.begin(), acts.end(), [](const GroundAction& x, const GroundAction& y) {
      return x.schema != y.schema ? x.schema < y.schema : x.args < y.args;
    });
    m_g.m_action_ids.clear();
    for (std::size_t i = 0; i < acts.size(); ++i)
      m_g.m_action_ids.emplace(ActionKey{acts[i].schema, acts[i].args}, ActionId{static_cast<std::uint32_t>(i)});
  }

  ObjectId resolve(const Term& t, const std::vector<ObjectId>& binding) const {
    return t.is_variable() ? binding[t.index] : t.object();
  }

  GroundAtom& instantiate(const Literal& l, const std::vector<ObjectId>& binding) {
    m_scratch.predicate = l.predicate;
    m_scratch.args.resize(l.args.size());
    for (std::size_t i = 0; i < l.args.size(); ++i) m_scratch.args[i] = resolve(l.args[i], binding);
    return m_scratch;
  }

  // Relaxed truth: static and equality literals exactly, positive fluent atoms by reachability, negative fluent atoms
  // are assumed satisfiable.
  bool relaxed_holds(const Literal& l, const std::vector<ObjectId>& binding) {
    if (l.kind == Literal::Kind::Equality) {
      bool eq = resolve(l.args[0], binding) == resolve(l.args[1], binding);
      return eq != l.negated;
    }
    if (!m_fluent[l.predicate.index()]) return m_g.is_static_fact(instantiate(l, binding)) != l.negated;
    if (l.negated || m_assume_fluent) return true;
    return m_reached.count(instantiate(l, binding)) != 0;
  }

  bool check_depth(const PreparedCondition& pc, std::size_t depth, const std::vector<ObjectId>& binding) {
    if (depth >= pc.by_depth.size()) return true;
    for (const Literal* l : pc.by_depth[depth]) {
      if (!relaxed_holds(*l, binding)) return false;
    }
    return true;
  }

  enum class Stop { None, TooManyActions, Deadline, Memory };

  bool stop(Stop why, std::size_t schema = 0) {
    m_stop = why;
    m_stop_schema = schema;
    return false;
  }

  domain::Expected<GroundedTask> stopped() const {
    domain::Diagnostics ds;
    switch (m_stop) {
      case Stop::TooManyActions:
        ds.error("E501", fmt::format("task '{}' grounds to more than {} actions", m_t.name(), m_options.max_actions))
            .note(fmt::format("counted while instantiating '{}' ({} parameter(s))", m_d.schemas()[m_stop_schema].name,
                              m_d.schemas()[m_stop_schema].params.size()));
        break;
      case Stop::Deadline:
        ds.error("E502", fmt::format("grounding task '{}' did not finish within the time limit", m_t.name()));
        break;
      case Stop::Memory:
        ds.error("E503", fmt::format("grounding task '{}' needs more than the memory limit of {} MB for its actions",
                                     m_t.name(), m_options.memory_limit_bytes >> 20));
        break;
      case Stop::None: break;
    }
    return ds;
  }

  void undefined_cost_warning(domain::Diagnostics& ds) const {
    const std::string action = call_name(m_g, m_undefined_example);
    const std::string term = cost_term(m_t, m_undefined_example);
    if (m_undefined_cost == 1)
      ds.warning("W501", fmt::format("task '{}': {} cannot be applied: its cost {} has no value in the initial state",
                                     m_t.name(), action, term));
    else
      ds.warning("W501", fmt::format("task '{}': {} actions such as {} cannot be applied: their cost (here {}) has no "
                                     "value in the initial state",
                                     m_t.name(), m_undefined_cost, action, term));
  }

  // Counts a step of the enumeration; every 4096 steps, whether the deadline has passed (a step may build an action).
  bool past_deadline() {
    if ((++m_steps & 0xfff) != 0 || m_options.deadline == std::chrono::steady_clock::time_point::max()) return false;
    return std::chrono::steady_clock::now() >= m_options.deadline;
  }

  // Calls f(binding) for every assignment of the schema's parameters whose precondition relaxed-holds, until f
  // returns false or the deadline passes (m_stop says which).
  template <class F>
  void enumerate(std::size_t schema, F&& f) {
    const PreparedSchema& ps = m_prepared[schema];
    const std::size_t n = ps.candidates.size();
    std::vector<ObjectId> binding(n);
    if (!check_depth(ps.pre, 0, binding)) return;
    bool go_on = true;
    std::function<void(std::size_t)> rec = [&](std::size_t i) {
      if (i == n) {
        go_on = f(binding);
        return;
      }
      const std::size_t v = ps.order[i];
      for (ObjectId o : ps.candidates[v]) {
        if (past_deadline()) go_on = stop(Stop::Deadline);
        if (!go_on) return;
        binding[v] = o;
        if (check_depth(ps.pre, i + 1, binding)) rec(i + 1);
        if (!go_on) return;
      }
    };
    rec(0);
  }

  // Calls f(binding) for every assignment of the effect's forall variables whose condition relaxed-holds.
  template <class F>
  void enumerate_effect(const domain::Effect& e, std::vector<ObjectId>& binding, F&& f) {
    const std::size_t first = binding.size();
    const std::size_t n = first + e.forall.size();
    PreparedCondition pc = prepare(e.when, n, first);
    std::vector<std::vector<ObjectId>> candidates;
    for (const Parameter& p : e.forall) candidates.push_back(m_t.objects_of(p.type));
    binding.resize(n);
    std::function<void(std::size_t)> rec = [&](std::size_t i) {
      if (i == n) {
        f(binding);
        return;
      }
      for (ObjectId o : candidates[i - first]) {
        binding[i] = o;
        if (check_depth(pc, i + 1, binding)) rec(i + 1);
      }
    };
    if (check_depth(pc, first, binding)) rec(first);
    binding.resize(first);
  }

  void relaxed_apply(std::size_t schema, const std::vector<ObjectId>& binding_in) {
    std::vector<ObjectId> binding = binding_in;
    for (const auto& e : m_d.schemas()[schema].effects) {
      enumerate_effect(e, binding, [&](const std::vector<ObjectId>& b) {
        for (const Literal& l : e.literals) {
          if (!l.negated) m_reached.insert(instantiate(l, b));
        }
      });
    }
  }

  // Splits a condition into fluent atom ids; returns false if a literal can never hold.
  bool ground_condition(const Condition& c, const std::vector<ObjectId>& b, std::vector<AtomId>& pos,
                        std::vector<AtomId>& neg) {
    for (const Literal& l : c.literals) {
      if (l.kind == Literal::Kind::Equality) {
        if ((resolve(l.args[0], b) == resolve(l.args[1], b)) == l.negated) return false;
        continue;
      }
      if (!m_fluent[l.predicate.index()]) {
        if (m_g.is_static_fact(instantiate(l, b)) == l.negated) return false;
        continue;
      }
      AtomId id = m_g.find_atom(instantiate(l, b));
      if (!id.valid()) {
        if (!l.negated) return false;  // unreachable: never true
        continue;                      // negated unreachable atom: always true
      }
      (l.negated ? neg : pos).push_back(id);
    }
    sort_unique(pos);
    sort_unique(neg);
    return true;
  }

  void ground_effect_literals(const domain::Effect& e, const std::vector<ObjectId>& b, std::vector<AtomId>& add,
                              std::vector<AtomId>& del) {
    for (const Literal& l : e.literals) {
      AtomId id = m_g.find_atom(instantiate(l, b));
      if (!id.valid()) continue;  // deleting an unreachable atom changes nothing; adds are reachable by construction
      (l.negated ? del : add).push_back(id);
    }
  }

  void make_action(std::size_t schema, const std::vector<ObjectId>& binding_in) {
    const Schema& s = m_d.schemas()[schema];
    GroundAction a;
    a.schema = SchemaId{static_cast<std::uint32_t>(schema)};
    a.args = binding_in;
    if (!ground_condition(s.precondition, binding_in, a.pre_pos, a.pre_neg)) return;
    const std::optional<std::uint32_t> cost = m_t.action_cost(a.schema, binding_in);
    if (!cost) {  // PDDL: an action whose cost is undefined cannot be applied
      if (m_undefined_cost++ == 0) m_undefined_example = {a.schema, a.args};
      return;
    }
    a.cost = *cost;
    std::vector<ObjectId> binding = binding_in;
    for (const auto& e : s.effects) {
      if (!e.conditional()) {
        ground_effect_literals(e, binding, a.add, a.del);
        continue;
      }
      enumerate_effect(e, binding, [&](const std::vector<ObjectId>& b) {
        ConditionalEffect ce;
        if (!ground_condition(e.when, b, ce.pre_pos, ce.pre_neg)) return;
        ground_effect_literals(e, b, ce.add, ce.del);
        if (ce.add.empty() && ce.del.empty()) return;
        if (ce.pre_pos.empty() && ce.pre_neg.empty()) {
          a.add.insert(a.add.end(), ce.add.begin(), ce.add.end());
          a.del.insert(a.del.end(), ce.del.begin(), ce.del.end());
          return;
        }
        sort_unique(ce.add);
        sort_unique(ce.del);
        a.conditional.push_back(std::move(ce));
      });
    }
    sort_unique(a.add);
    sort_unique(a.del);
    // Add-after-delete: an atom both deleted and added by the unconditional effects stays true.
    std::vector<AtomId> del;
    std::set_difference(a.del.begin(), a.del.end(), a.add.begin(), a.add.end(), std::back_inserter(del));
    a.del = std::move(del);
    ActionId id{static_cast<std::uint32_t>(m_g.m_actions.size())};
    m_action_bytes += action_bytes(a);
    m_g.m_action_ids.emplace(ActionKey{a.schema, a.args}, id);
    m_g.m_actions.push_back(std::move(a));
  }

  // What an action takes: itself, its vectors, its entry in the action index (key, id and a hash node).
  static std::size_t action_bytes(const GroundAction& a) {
    constexpr std::size_t vector_block = 16;  // allocator overhead of one heap block
    auto vec = [](const auto& v) { return v.capacity() * sizeof(v[0]) + vector_block; };
    std::size_t n = sizeof(GroundAction) + vec(a.args) + vec(a.pre_pos) + vec(a.pre_neg) + vec(a.add) + vec(a.del);
    for (const ConditionalEffect& ce : a.conditional)
      n += sizeof(ConditionalEffect) + vec(ce.pre_pos) + vec(ce.pre_neg) + vec(ce.add) + vec(ce.del);
    return n + sizeof(ActionKey) + vec(a.args) + sizeof(ActionId) + 2 * sizeof(void*);
  }

  domain::TaskPtr m_task;
  const Task& m_t;
  const Domain& m_d;
  const GroundingOptions& m_options;
  GroundedTask m_g;
  std::vector<std::uint8_t> m_fluent;
  std::unordered_set<GroundAtom, domain::GroundAtomHash> m_reached;
  std::vector<PreparedSchema> m_prepared;
  bool m_reordered = false;        // some schema binds its parameters out of declaration order
  std::vector<ActionKey> m_calls;  // GroundingOptions::only_actions, checked and sorted
  bool m_assume_fluent = false;    // relaxed_holds takes every fluent literal as satisfiable
  GroundAtom m_scratch;
  Stop m_stop = Stop::None;
  std::size_t m_stop_schema = 0;  // the schema being instantiated when too many actions were counted
  std::uint64_t m_steps = 0;
  std::size_t m_action_bytes = 0;
  std::size_t m_undefined_cost = 0;  // relaxed-reachable actions left out because their cost has no value
  ActionCall m_undefined_example;
};

domain::Expected<GroundedTask> ground(const domain::TaskPtr& task, const GroundingOptions& options) {
  return Grounder(task, options).run();
}

}  // namespace t2r::engine
