#include "t2r/engine/grounding.hpp"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <tuple>

#include <fmt/format.h>

#include "t2r/domain/formula.hpp"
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

    m_reached.reserve(m_t.init().size());
    for (const auto& a : m_t.init()) {
      if (m_d.predicate(a.predicate).derived) continue;  // the axioms alone make derived atoms true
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
      for (std::size_t x = 0; x < m_d.axioms().size() && m_stop == Stop::None; ++x)
        enumerate(axiom_unit(x), [&](const std::vector<ObjectId>& binding) { return derive(x, binding); });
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
      for (std::size_t x = 0; x < m_d.axioms().size() && m_stop == Stop::None; ++x) {
        enumerate(axiom_unit(x), [&](const std::vector<ObjectId>& binding) {
          if (++applicable > m_options.max_actions) return stop(Stop::TooManyActions, axiom_unit(x));
          return derive(x, binding);
        });
      }
      if (m_stop != Stop::None || m_reached.size() == before) break;
    }
    // Numbering the atoms takes a while on a large task: not after the deadline.
    if (m_stop == Stop::None && std::chrono::steady_clock::now() >= m_options.deadline) stop(Stop::Deadline);
    if (m_stop != Stop::None) return stopped();

    // Number the reachable atoms in a fixed order so ids do not depend on hashing.
    m_g.m_atoms = m_reached.atoms();  // a copy: instantiating the actions below still asks m_reached
    std::sort(m_g.m_atoms.begin(), m_g.m_atoms.end());
    m_g.m_atom_ids.reserve(m_g.m_atoms.size());
    for (std::size_t i = 0; i < m_g.m_atoms.size(); ++i)
      m_g.m_atom_ids.insert(static_cast<std::uint32_t>(i),
                            [&](std::uint32_t k) -> const GroundAtom& { return m_g.m_atoms[k]; });

    for (const ActionKey& k : m_calls) {
      if (m_stop == Stop::None) make_action(k.schema.index(), k.args);
    }
    for (std::size_t s = 0; s < m_d.schemas().size() && m_stop == Stop::None && !m_options.only_actions; ++s) {
      enumerate(s, [&](const std::vector<ObjectId>& binding) {
        if (m_g.m_actions.size() >= m_options.max_actions) return stop(Stop::TooManyActions, s);
        make_action(s, binding);
        if (m_options.memory_limit_bytes != 0 && m_action_bytes > m_options.memory_limit_bytes)
          return stop(Stop::Memory);
        return m_stop == Stop::None;
      });
    }
    if (m_stop == Stop::None) make_axioms();
    if (m_stop != Stop::None) return stopped();
    if (m_reordered) sort_actions();
    domain::Diagnostics warnings;
    if (m_undefined_cost != 0) undefined_cost_warning(warnings);

    m_g.m_init = m_g.make_state();
    for (const auto& a : m_t.init()) {
      AtomId id = m_g.find_atom(a);
      if (id.valid()) m_g.m_init.set(id);
    }
    m_g.evaluate_axioms(m_g.m_init);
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
    std::optional<domain::Formula> formulas;        // the precondition's formulas (ADL) conjoined, checked last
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
  std::vector<std::size_t> binding_order(const Condition& pre,
                                         const std::vector<std::vector<ObjectId>>& candidates) const {
    const std::size_t n = candidates.size();
    std::vector<std::vector<std::size_t>> vars;  // per pruning literal: its variables
    for (const Literal& l : pre.literals) {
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

  // Units of enumeration: the schemas, then the axioms (axiom_unit), each a list of variables and a condition.
  void prepare_schemas() {
    for (const Schema& s : m_d.schemas()) {
      prepare_unit(s.params, s.precondition);
      const auto& order = m_prepared.back().order;
      m_reordered = m_reordered || !std::is_sorted(order.begin(), order.end());
    }
    for (const domain::Axiom& a : m_d.axioms()) prepare_unit(a.params, a.body);
  }

  void prepare_unit(const std::vector<Parameter>& params, const Condition& pre) {
    PreparedSchema ps;
    for (const Parameter& p : params) ps.candidates.push_back(m_t.objects_of(p.type));
    ps.order = binding_order(pre, ps.candidates);
    std::vector<std::size_t> position(params.size());
    for (std::size_t i = 0; i < ps.order.size(); ++i) position[ps.order[i]] = i;
    ps.pre = prepare(pre, params.size(), 0, &position);
    ps.formulas = conjoined(pre);
    m_prepared.push_back(std::move(ps));
  }

  std::size_t axiom_unit(std::size_t axiom) const { return m_d.schemas().size() + axiom; }

  GroundAtom head_atom(std::size_t axiom, const std::vector<ObjectId>& binding) const {
    const domain::Axiom& a = m_d.axioms()[axiom];
    return GroundAtom{a.head,
                      std::vector<ObjectId>(binding.begin(), binding.begin() + static_cast<std::ptrdiff_t>(a.arity))};
  }

  // Relaxed: the head of an axiom whose body relaxed-holds is reachable.
  bool derive(std::size_t axiom, const std::vector<ObjectId>& binding) {
    m_reached.insert(head_atom(axiom, binding));
    return true;
  }

  // The ground axioms, one per alternative of a body at a relaxed-reachable binding, in the order of the strata;
  // then the strata's bounds, each derived atom's stratum, the readers of a derived atom in its own stratum (with
  // how many such atoms each axiom reads) and the mask of the basic atoms.
  void make_axioms() {
    const auto& axioms = m_d.axioms();
    if (axioms.empty()) return;
    std::vector<std::uint32_t> stratum_of_predicate(m_d.predicates().size(), 0);
    for (const domain::Axiom& a : axioms) stratum_of_predicate[a.head.index()] = a.stratum;
    const std::uint32_t num_strata = axioms.back().stratum + 1;
    auto& g = m_g;
    g.m_stratum_begin.assign(num_strata + 1, 0);
    g.m_atom_stratum.assign(g.m_atoms.size(), GroundedTask::basic_stratum);
    for (std::size_t i = 0; i < g.m_atoms.size(); ++i) {
      const auto pred = g.m_atoms[i].predicate;
      if (m_d.predicate(pred).derived) g.m_atom_stratum[i] = stratum_of_predicate[pred.index()];
    }
    for (std::size_t x = 0; x < axioms.size() && m_stop == Stop::None; ++x) {
      const std::uint32_t k = axioms[x].stratum;
      enumerate(axiom_unit(x), [&](const std::vector<ObjectId>& binding) {
        if (g.m_axioms.size() >= m_options.max_actions) return stop(Stop::TooManyActions, axiom_unit(x));
        GroundAxiom base;
        base.head = g.find_atom(head_atom(x, binding));
        if (!ground_condition(axioms[x].body, binding, base.pre_pos, base.pre_neg)) return true;
        auto alts = formula_alternatives(m_prepared[axiom_unit(x)].formulas, binding, axiom_unit(x));
        if (!alts) return false;
        for (const domain::Conjunction& alt : *alts) {
          GroundAxiom ax = base;
          add_ids(alt, ax.pre_pos, ax.pre_neg);
          if (contradicts(ax.pre_pos, ax.pre_neg) || std::binary_search(ax.pre_pos.begin(), ax.pre_pos.end(), ax.head))
            continue;
          g.m_axioms.push_back(std::move(ax));
        }
        return m_stop == Stop::None;
      });
      // Axioms come in the order of their strata: every stratum after k begins at least here.
      for (std::uint32_t j = k + 1; j <= num_strata; ++j)
        g.m_stratum_begin[j] = static_cast<std::uint32_t>(g.m_axioms.size());
    }
    std::vector<std::pair<std::uint32_t, std::uint32_t>> readers;  // (derived atom, axiom of its stratum reading it)
    g.m_same_stratum_reads.assign(g.m_axioms.size(), 0);
    for (std::uint32_t i = 0; i < g.m_axioms.size(); ++i) {
      const std::uint32_t k = g.m_atom_stratum[g.m_axioms[i].head.index()];
      for (AtomId p : g.m_axioms[i].pre_pos) {
        if (g.m_atom_stratum[p.index()] != k) continue;
        readers.emplace_back(p.value, i);
        ++g.m_same_stratum_reads[i];
      }
    }
    std::sort(readers.begin(), readers.end());
    g.m_readers_start.assign(g.m_atoms.size() + 1, 0);
    for (const auto& r : readers) ++g.m_readers_start[r.first + 1];
    for (std::size_t i = 0; i < g.m_atoms.size(); ++i) g.m_readers_start[i + 1] += g.m_readers_start[i];
    g.m_readers.clear();
    for (const auto& r : readers) g.m_readers.push_back(r.second);
    State basic(g.m_atoms.size());
    for (std::size_t i = 0; i < g.m_atoms.size(); ++i)
      if (g.m_atom_stratum[i] == GroundedTask::basic_stratum) basic.set(AtomId{static_cast<std::uint32_t>(i)});
    g.m_basic_mask = basic.words();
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
    // Stable: the variants of one call (ADL alternatives) stay together and in order.
    std::stable_sort(acts.begin(), acts.end(), [](const GroundAction& x, const GroundAction& y) {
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
    return m_reached.contains(instantiate(l, binding));
  }

  // A condition's formulas as one conjunction; none without formulas.
  static std::optional<domain::Formula> conjoined(const Condition& c) {
    if (c.formulas.empty()) return std::nullopt;
    return domain::Formula{domain::Formula::Kind::And, {}, c.formulas, {}};
  }

  const std::vector<ObjectId>& objects_of(domain::TypeId t) {
    auto it = m_objects_of.find(t.value);
    if (it == m_objects_of.end()) it = m_objects_of.emplace(t.value, m_t.objects_of(t)).first;
    return it->second;
  }

  // Relaxed truth of a formula, with every literal decided as relaxed_holds decides it.
  bool relaxed_holds(const domain::Formula& f, std::vector<ObjectId>& binding) {
    auto decide = [&](const domain::GroundLiteral& g) {
      bool holds;
      if (!m_fluent[g.atom.predicate.index()])
        holds = m_g.is_static_fact(g.atom) != g.negated;
      else
        holds = g.negated || m_assume_fluent || m_reached.contains(g.atom);
      return holds ? domain::Truth::True : domain::Truth::False;
    };
    auto objects = [&](domain::TypeId t) -> const std::vector<ObjectId>& { return objects_of(t); };
    auto alts = domain::alternatives(f, binding, objects, decide, 1);
    return !alts || !alts->empty();  // every literal is decided: at most one (empty) alternative
  }

  // The alternatives of a formula after grounding: static facts, equalities and unreachable atoms decided, the rest
  // left open. nullopt (after recording the call) beyond max_alternatives.
  std::optional<std::vector<domain::Conjunction>> ground_alternatives(const domain::Formula& f,
                                                                      std::vector<ObjectId>& binding,
                                                                      std::size_t schema) {
    auto decide = [&](const domain::GroundLiteral& g) {
      if (!m_fluent[g.atom.predicate.index()])
        return m_g.is_static_fact(g.atom) != g.negated ? domain::Truth::True : domain::Truth::False;
      if (m_g.find_atom(g.atom).valid()) return domain::Truth::Open;
      return g.negated ? domain::Truth::True : domain::Truth::False;  // unreachable: never true
    };
    auto objects = [&](domain::TypeId t) -> const std::vector<ObjectId>& { return objects_of(t); };
    auto alts = domain::alternatives(f, binding, objects, decide, max_alternatives);
    if (!alts && m_stop == Stop::None) {
      stop(Stop::TooManyAlternatives, schema);
      m_stop_call = {
          SchemaId{static_cast<std::uint32_t>(schema)},
          std::vector<ObjectId>(binding.begin(), binding.begin() + static_cast<std::ptrdiff_t>(unit_arity(schema)))};
    }
    return alts;
  }

  // Fluent atom ids of a conjunction of ground literals (every atom has one: ground_alternatives decided the others).
  void add_ids(const domain::Conjunction& c, std::vector<AtomId>& pos, std::vector<AtomId>& neg) const {
    for (const auto& l : c) (l.negated ? neg : pos).push_back(m_g.find_atom(l.atom));
    sort_unique(pos);
    sort_unique(neg);
  }

  bool check_depth(const PreparedCondition& pc, std::size_t depth, const std::vector<ObjectId>& binding) {
    if (depth >= pc.by_depth.size()) return true;
    for (const Literal* l : pc.by_depth[depth]) {
      if (!relaxed_holds(*l, binding)) return false;
    }
    return true;
  }

  enum class Stop { None, TooManyActions, Deadline, Memory, TooManyAlternatives };
  // A ground condition with more alternatives than this is refused (E506): its actions would multiply.
  static constexpr std::size_t max_alternatives = 256;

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
            .note(fmt::format("counted while instantiating {} ({} parameter(s))", unit_name(m_stop_schema),
                              m_prepared[m_stop_schema].candidates.size()));
        break;
      case Stop::Deadline:
        ds.error("E502", fmt::format("grounding task '{}' did not finish within the time limit", m_t.name()));
        break;
      case Stop::Memory:
        ds.error("E503", fmt::format("grounding task '{}' needs more than the memory limit of {} MB for its actions",
                                     m_t.name(), m_options.memory_limit_bytes >> 20));
        break;
      case Stop::TooManyAlternatives:
        ds.error("E506", fmt::format("a condition of {} has more than {} alternatives once its quantifiers are "
                                     "expanded over the objects of task '{}'",
                                     stop_call_name(), max_alternatives, m_t.name()))
            .note(
                "each alternative of a disjunction becomes an action of its own; rewrite the condition, or split "
                "the operation");
        break;
      case Stop::None: break;
    }
    return ds;
  }

  // Schemas are units 0.., axioms follow (axiom_unit).
  std::size_t unit_arity(std::size_t unit) const {
    return unit < m_d.schemas().size() ? m_d.schemas()[unit].params.size()
                                       : m_d.axioms()[unit - m_d.schemas().size()].arity;
  }
  std::string unit_name(std::size_t unit) const {
    if (unit < m_d.schemas().size()) return fmt::format("'{}'", m_d.schemas()[unit].name);
    return fmt::format("an axiom of derived predicate '{}'",
                       m_d.predicate(m_d.axioms()[unit - m_d.schemas().size()].head).name);
  }
  std::string stop_call_name() const {
    if (m_stop_schema < m_d.schemas().size()) return call_name(m_g, m_stop_call);
    const domain::Axiom& a = m_d.axioms()[m_stop_schema - m_d.schemas().size()];
    return fmt::format("the axiom of {}", m_t.to_string(GroundAtom{a.head, m_stop_call.args}));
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
        if (!ps.formulas || relaxed_holds(*ps.formulas, binding)) go_on = f(binding);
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
    const std::optional<domain::Formula> formulas = conjoined(e.when);
    std::vector<std::vector<ObjectId>> candidates;
    for (const Parameter& p : e.forall) candidates.push_back(m_t.objects_of(p.type));
    binding.resize(n);
    std::function<void(std::size_t)> rec = [&](std::size_t i) {
      if (i == n) {
        if (!formulas || relaxed_holds(*formulas, binding)) f(binding);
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

  // The alternatives of an ADL condition's formulas at `b`: one empty conjunction when it has none; nullopt when
  // there are too many (grounding stops).
  std::optional<std::vector<domain::Conjunction>> formula_alternatives(const std::optional<domain::Formula>& f,
                                                                       const std::vector<ObjectId>& b,
                                                                       std::size_t schema) {
    if (!f) return std::vector<domain::Conjunction>{{}};
    std::vector<ObjectId> binding = b;
    return ground_alternatives(*f, binding, schema);
  }

  static bool contradicts(const std::vector<AtomId>& pos, const std::vector<AtomId>& neg) {
    std::vector<AtomId> both;
    std::set_intersection(pos.begin(), pos.end(), neg.begin(), neg.end(), std::back_inserter(both));
    return !both.empty();
  }

  // The ground conditional effects of `e` at binding `b` (its forall variables bound): one per alternative of its
  // condition; an effect whose condition is true whatever the state goes into the action's own add and delete lists.
  void ground_conditional(const domain::Effect& e, const std::vector<ObjectId>& b, std::size_t schema,
                          GroundAction& a) {
    ConditionalEffect ce;
    if (!ground_condition(e.when, b, ce.pre_pos, ce.pre_neg)) return;
    ground_effect_literals(e, b, ce.add, ce.del);
    if (ce.add.empty() && ce.del.empty()) return;
    sort_unique(ce.add);
    sort_unique(ce.del);
    auto alts = formula_alternatives(conjoined(e.when), b, schema);
    if (!alts) return;
    for (const domain::Conjunction& alt : *alts) {
      ConditionalEffect c = ce;
      add_ids(alt, c.pre_pos, c.pre_neg);
      if (contradicts(c.pre_pos, c.pre_neg)) continue;
      if (c.pre_pos.empty() && c.pre_neg.empty()) {
        a.add.insert(a.add.end(), c.add.begin(), c.add.end());
        a.del.insert(a.del.end(), c.del.begin(), c.del.end());
        continue;
      }
      a.conditional.push_back(std::move(c));
    }
  }

  // The ground actions of schema(binding): none when its precondition cannot hold, one per alternative of its
  // formulas (ADL; the same name and arguments, consecutive ids), one otherwise.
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
    auto alts = formula_alternatives(m_prepared[schema].formulas, binding_in, schema);
    if (!alts || alts->empty()) return;
    std::vector<ObjectId> binding = binding_in;
    for (const auto& e : s.effects) {
      if (!e.conditional()) {
        ground_effect_literals(e, binding, a.add, a.del);
        continue;
      }
      enumerate_effect(e, binding, [&](const std::vector<ObjectId>& b) { ground_conditional(e, b, schema, a); });
      if (m_stop != Stop::None) return;
    }
    sort_unique(a.add);
    sort_unique(a.del);
    // Add-after-delete: an atom both deleted and added by the unconditional effects stays true.
    std::vector<AtomId> del;
    std::set_difference(a.del.begin(), a.del.end(), a.add.begin(), a.add.end(), std::back_inserter(del));
    a.del = std::move(del);
    for (std::size_t k = 0; k < alts->size(); ++k) {
      GroundAction v = k + 1 == alts->size() ? std::move(a) : a;
      add_ids((*alts)[k], v.pre_pos, v.pre_neg);
      if (contradicts(v.pre_pos, v.pre_neg)) continue;
      ActionId id{static_cast<std::uint32_t>(m_g.m_actions.size())};
      m_action_bytes += action_bytes(v);
      m_g.m_action_ids.emplace(ActionKey{v.schema, v.args}, id);  // the first of its variants
      m_g.m_actions.push_back(std::move(v));
    }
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
  domain::AtomSet m_reached;  // relaxed-reachable fluent atoms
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
  ActionCall m_stop_call;  // Stop::TooManyAlternatives: the call whose condition has too many
  std::unordered_map<std::uint32_t, std::vector<ObjectId>> m_objects_of;  // by type, for quantifiers
};

domain::Expected<GroundedTask> ground(const domain::TaskPtr& task, const GroundingOptions& options) {
  return Grounder(task, options).run();
}

}  // namespace t2r::engine
