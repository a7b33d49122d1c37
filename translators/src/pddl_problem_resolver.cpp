// The PDDL problem's syntax tree resolved over TaskBuilder: objects, the initial state, function values and the goal.
#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include <fmt/format.h>

#include "literal_resolver.hpp"
#include "pddl_formula.hpp"
#include "pddl_resolve.hpp"
#include "t2r/domain/formula.hpp"
#include "t2r/domain/names.hpp"
#include "t2r/translators/pddl.hpp"

namespace t2r::translators {

using domain::Diagnostics;
using domain::DomainPtr;
using domain::Expected;
using domain::FunctionId;
using domain::FunctionValue;
using domain::ObjectId;
using domain::PredicateId;
using domain::SourceFilePtr;
using domain::TaskBuilder;
using domain::TaskPtr;
using domain::to_lower;
using domain::TypeId;
using pddl::Formula;
using K = pddl::Formula::Kind;

namespace {

class ProblemResolver {
 public:
  ProblemResolver(pddl::ProblemAst& ast, const SourceFilePtr& file, DomainPtr d, Diagnostics read)
      : m_ast(ast),
        m_file(file),
        m_d(std::move(d)),
        m_b(m_d, ast.name, file),
        m_ds(std::move(read)),
        m_lits(*m_d, m_ds) {}

  Expected<TaskPtr> run() {
    if (m_ast.directive) m_b.set_directive(*m_ast.directive);
    if (m_ast.objects) {
      pddl::report(m_ast.objects->findings, m_ds);
      for (const auto& tn : m_ast.objects->names) {
        TypeId t = pddl::resolve_type(*m_d, tn.type, m_ds);
        if (t.valid()) m_b.add_object(tn.name.text, t, tn.name.range);
      }
    }
    // Duplicate objects after unknown types, as the builder reports them.
    m_ds.append(m_b.diagnostics());
    m_b.diagnostics() = Diagnostics{};
    // One fact's tree at a time, its S-expression freed once resolved.
    for (pddl::SExpr& fact : m_ast.init) {
      init_fact(pddl::read_formula(m_file, fact));
      fact = pddl::SExpr{};
    }
    switch (m_ast.goal_kind) {
      case pddl::ProblemAst::Goal::Missing: m_ds.error("E153", "the problem has no ':goal'", m_ast.define_range); break;
      case pddl::ProblemAst::Goal::Malformed:
        m_ds.error("E153", "expected '(:goal CONDITION)'", m_ast.goal_range);
        break;
      case pddl::ProblemAst::Goal::Given:
        if (pddl::beyond_conjunction(m_ast.goal))
          adl_goal(m_ast.goal);
        else
          goal_condition(m_ast.goal);
        break;
    }
    Diagnostics ds = m_ds;
    ds.append(m_b.diagnostics());
    m_b.diagnostics() = Diagnostics{};
    if (ds.has_errors()) return ds;
    auto t = std::move(m_b).build();
    ds.append(t.diagnostics());
    if (!t) return ds;
    TaskPtr task = t.value();
    return Expected<TaskPtr>(std::move(task), std::move(ds));
  }

 private:
  std::optional<domain::GroundAtom> ground_atom(const Formula& e, const char* where) {
    if (!e.has_head()) {
      m_ds.error("E153", fmt::format("expected an atom such as '(at ball1 rooma)' in {}, found {}", where, e.shown()),
                 e.range);
      return std::nullopt;
    }
    PredicateId p = m_lits.predicate(e.head.text, e.head.range);
    bool ok = p.valid();
    domain::GroundAtom a{p, {}};
    a.args.reserve(e.args.size());
    std::vector<const domain::SourceRange*>& at = m_scratch_ranges;
    at.clear();
    for (const auto& arg : e.args) {
      if (arg.list || arg.name.text[0] == '?') {
        m_ds.error("E153", fmt::format("expected an object name, found {}", shown(arg)), arg.name.range);
        ok = false;
        continue;
      }
      ObjectId o = m_b.find_object(arg.name.text);
      if (!o.valid()) {
        auto& d = m_ds.error("E210", fmt::format("undeclared object '{}' in {}", arg.name.text, where), arg.name.range);
        note_did_you_mean(d, arg.name.text, m_b.partial().object_names());
        ok = false;
        continue;
      }
      a.args.push_back(o);
      at.push_back(&arg.name.range);
    }
    if (!ok) return std::nullopt;
    // Arity and types are checked here rather than by TaskBuilder so that errors point at the argument.
    const Signature sig = m_lits.of(p);
    if (!m_lits.arity_fits(sig, a.args.size(), e.range)) return std::nullopt;
    std::vector<Argument>& typed = m_scratch_arguments;
    typed.clear();
    for (std::size_t i = 0; i < a.args.size(); ++i) {
      const auto& obj = m_b.partial().object(a.args[i]);
      typed.push_back({obj.type, obj.name, *at[i]});
    }
    if (!m_lits.arguments_fit(sig, typed, TypeMatch::Exact)) return std::nullopt;
    return a;
  }

  // `(= (road-length a b) 5)`: a value of a function the domain's action costs read.
  void function_value(const Formula& e) {
    if (e.items != 3 || !e.parts[0].has_head()) {
      m_ds.error("E153", "expected a function value such as '(= (road-length a b) 5)'", e.range);
      return;
    }
    const Formula& term = e.parts[0];
    FunctionId f = m_lits.function(term.head.text, term.head.range, {"total-cost"});
    if (!f.valid()) return;
    FunctionValue v{f, {}, 0};
    bool ok = true;
    for (const auto& a : term.args) {
      ObjectId o = a.list ? ObjectId::none() : m_b.find_object(a.name.text);
      if (!o.valid()) {
        auto& d = m_ds.error("E210", fmt::format("undeclared object {} in a function value", shown(a)), a.name.range);
        if (!a.list) note_did_you_mean(d, a.name.text, m_b.partial().object_names());
        ok = false;
        continue;
      }
      v.args.push_back(o);
    }
    const Formula& n = e.parts[1];
    auto value = n.is_list() ? std::nullopt : pddl::whole_number(n.head.text);
    if (!value) {
      m_ds.error("E153",
                 fmt::format("expected a non-negative integer value of '{}' (action costs are whole numbers), found {}",
                             term.head.text, n.shown()),
                 n.range);
      ok = false;
    } else {
      v.value = *value;
    }
    if (ok) m_b.add_function_value(std::move(v), e.range);
  }

  void init_fact(const Formula& e) {
    if (e.kind == K::Equal) {
      if (e.items == 3 && e.parts[0].head_is("total-cost") && !e.parts[1].is_list()) return;
      function_value(e);
      return;
    }
    if (e.kind == K::Not) {
      m_ds.error("E153", "the initial state lists true atoms only (everything else is false)", e.head.range);
      return;
    }
    if (e.head_is("at") && e.items == 3 && !e.args[0].list && !m_d->find_predicate("at").valid() &&
        std::isdigit(static_cast<unsigned char>(e.args[0].name.text[0]))) {
      m_ds.error("E155", "timed initial literals are not supported", e.head.range);
      return;
    }
    const auto& tps = m_ast.type_predicates;
    if (e.has_head() && std::find(tps.begin(), tps.end(), to_lower(e.head.text)) != tps.end())
      return;  // a type predicate fact, implied by the objects' types
    auto a = ground_atom(e, "the initial state");
    if (a && m_d->predicate(a->predicate).derived) {
      m_ds.warning("W154",
                   fmt::format("'{}' is a derived predicate: the initial state cannot list it (its axioms decide "
                               "it), ignored",
                               m_d->predicate(a->predicate).name),
                   e.range);
      return;
    }
    if (a) m_b.add_init(std::move(*a), e.range);
  }

  void goal_condition(const Formula& c) {
    if (c.kind == K::Empty) return;
    if (c.kind == K::And) {
      for (const Formula& p : c.parts) goal_condition(p);
      return;
    }
    if (c.kind == K::Or || c.kind == K::Imply || c.kind == K::Exists || c.kind == K::Forall || c.kind == K::Equal) {
      m_ds.error("E155",
                 fmt::format("'{}' in the goal is not supported: goals are conjunctions of literals", c.head.text),
                 c.head.range);
      return;
    }
    bool negated = false;
    const Formula* e = &c;
    if (c.kind == K::Not) {
      K inner = c.items == 2 ? c.parts[0].kind : K::Empty;
      if (c.items != 2 || !c.parts[0].is_list() || inner == K::And || inner == K::Or || inner == K::Not ||
          inner == K::Equal) {
        m_ds.error("E155", "'not' in the goal must hold a single atom", c.range);
        return;
      }
      negated = true;
      e = &c.parts[0];
    }
    auto a = ground_atom(*e, "the goal");
    if (a) m_b.add_goal(domain::GroundLiteral{negated, std::move(*a)}, c.range);
  }

  // A goal with quantifiers, disjunctions, implications or equalities: expanded over the objects, with the static
  // facts of the initial state decided, it must come down to one conjunction of literals (the task's goal).
  void adl_goal(const Formula& c) {
    std::vector<domain::Parameter> vars;
    pddl::FormulaContext cx{m_ds, vars,
                            [&](const pddl::TypeRef& t) {
                              TypeId id = pddl::resolve_type(*m_d, t, m_ds);
                              return id.valid() ? id : domain::Domain::object_type();
                            },
                            [&](const Formula& e, bool negated) { return goal_literal(e, vars, negated); }, "goal"};
    auto f = pddl::to_nnf(c, cx);
    if (!f || m_ds.has_errors()) return;
    const domain::Task& t = m_b.partial();
    std::map<TypeId, std::vector<ObjectId>> objects;
    auto objects_of = [&](TypeId type) -> const std::vector<ObjectId>& {
      auto it = objects.find(type);
      if (it == objects.end()) it = objects.emplace(type, t.objects_of(type)).first;
      return it->second;
    };
    std::unordered_set<domain::GroundAtom, domain::GroundAtomHash> init(t.init().begin(), t.init().end());
    auto statics = [&](const domain::GroundLiteral& g) {
      if (!m_d->is_static(g.atom.predicate)) return domain::Truth::Open;
      return (init.count(g.atom) != 0) != g.negated ? domain::Truth::True : domain::Truth::False;
    };
    auto open = [](const domain::GroundLiteral&) { return domain::Truth::Open; };
    constexpr std::size_t cap = 4096;
    std::vector<ObjectId> binding;
    auto alts = domain::alternatives(*f, binding, objects_of, statics, cap);
    if (alts && alts->empty()) alts = domain::alternatives(*f, binding, objects_of, open, cap);  // false: say why
    if (!alts) {
      m_ds.error("E155", fmt::format("the goal has more than {} alternatives once its quantifiers are expanded", cap),
                 c.range);
      return;
    }
    if (alts->empty()) {
      m_ds.error("E153", "the goal can never hold (its equalities or literals contradict each other)", c.range);
      return;
    }
    if (alts->size() > 1) {
      auto& d = m_ds.error("E155",
                           fmt::format("a goal with alternatives is not supported: expanded over the objects and with "
                                       "the static facts decided, {} alternatives remain",
                                       alts->size()),
                           c.range);
      std::vector<std::string> first;
      for (const auto& l : (*alts)[0]) first.push_back(t.to_string(l));
      d.note(fmt::format("the first is {}; a goal must come down to one conjunction of literals",
                         first.empty() ? std::string("true") : fmt::format("{}", fmt::join(first, " and "))));
      return;
    }
    for (auto& l : (*alts)[0]) m_b.add_goal(std::move(l), c.range);
  }

  // A literal of an ADL goal, whose arguments may be the variables of enclosing quantifiers.
  std::optional<domain::Formula> goal_literal(const Formula& e, const std::vector<domain::Parameter>& vars,
                                              bool negated) {
    const Formula* x = &e;
    if (x->kind == K::Not) {  // to_nnf hands over a `not` only around an atom or an equality
      negated = !negated;
      x = &x->parts[0];
    }
    if (!x->has_head()) {
      m_ds.error("E153", fmt::format("expected a literal such as '(at ball1 rooma)' in the goal, found {}", x->shown()),
                 x->range);
      return std::nullopt;
    }
    std::vector<std::pair<domain::Term, TypeId>> args;
    bool ok = true;
    for (const auto& a : x->args) {
      auto term = goal_term(a, vars);
      ok = ok && term;
      if (term) args.push_back(*term);
    }
    domain::Literal l{domain::Literal::Kind::Equality, negated, PredicateId::none(), {}};
    if (x->kind == K::Equal) {
      if (x->items != 3) {
        m_ds.error("E205", fmt::format("'=' takes 2 arguments, {} given", x->items - 1), x->range);
        return std::nullopt;
      }
    } else {
      PredicateId p = m_lits.predicate(x->head.text, x->head.range);
      if (!p.valid()) return std::nullopt;
      const Signature sig = m_lits.of(p);
      if (!m_lits.arity_fits(sig, x->args.size(), x->range) || !ok) return std::nullopt;
      std::vector<Argument> typed;
      for (std::size_t i = 0; i < args.size(); ++i)
        typed.push_back({args[i].second, x->args[i].name.text, x->args[i].name.range});
      if (!m_lits.arguments_fit(sig, typed, TypeMatch::Possible)) return std::nullopt;
      l.kind = domain::Literal::Kind::Atom;
      l.predicate = p;
    }
    if (!ok) return std::nullopt;
    for (const auto& a : args) l.args.push_back(a.first);
    return domain::Formula{domain::Formula::Kind::Literal, std::move(l), {}, {}};
  }

  std::optional<std::pair<domain::Term, TypeId>> goal_term(const pddl::Term& a,
                                                           const std::vector<domain::Parameter>& vars) {
    if (a.list) {
      m_ds.error("E153", fmt::format("expected an object or a variable, found {}", shown(a)), a.name.range);
      return std::nullopt;
    }
    const std::string& text = a.name.text;
    if (text[0] == '?') {
      for (std::size_t i = vars.size(); i-- > 0;) {
        if (to_lower(vars[i].name) == to_lower(text.substr(1)))
          return std::make_pair(domain::Term::variable(static_cast<std::uint32_t>(i)), vars[i].type);
      }
      m_ds.error("E207", fmt::format("undefined variable '{}' in the goal", text), a.name.range);
      return std::nullopt;
    }
    ObjectId o = m_b.find_object(text);
    if (!o.valid()) {
      auto& d = m_ds.error("E210", fmt::format("undeclared object '{}' in the goal", text), a.name.range);
      note_did_you_mean(d, text, m_b.partial().object_names());
      return std::nullopt;
    }
    return std::make_pair(domain::Term::constant(o), m_b.partial().object(o).type);
  }

  pddl::ProblemAst& m_ast;  // its :init is consumed
  SourceFilePtr m_file;
  DomainPtr m_d;
  TaskBuilder m_b;
  Diagnostics m_ds;  // apart from the builder's, which are appended after the objects and at the end
  LiteralResolver m_lits;
  // Reused by ground_atom, called once per fact and goal literal.
  std::vector<const domain::SourceRange*> m_scratch_ranges;
  std::vector<Argument> m_scratch_arguments;
};

}  // namespace

Expected<TaskPtr> parse_pddl_problem(SourceFilePtr file, DomainPtr domain) {
  Diagnostics ds;
  auto ast = pddl::read_problem(file, domain->name(), ds);
  if (!ast) return ds;
  return ProblemResolver(*ast, file, std::move(domain), std::move(ds)).run();
}

}  // namespace t2r::translators
