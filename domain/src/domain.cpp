#include "t2r/domain/domain.hpp"

#include <algorithm>
#include <cassert>

#include <fmt/format.h>

namespace t2r::domain {

std::vector<TypeId> Domain::groups_of(TypeId t) const {
  std::vector<TypeId> out;
  for (std::size_t g = 1; g < m_types.size(); ++g) {
    if (g != t.index() && is_subtype(t, TypeId{static_cast<std::uint32_t>(g)}))
      out.push_back(TypeId{static_cast<std::uint32_t>(g)});
  }
  return out;
}

std::vector<SchemaId> Domain::declared_operations(TypeId t) const {
  std::vector<SchemaId> out;
  for (const auto& d : m_declarations) {
    if (!is_subtype(t, d.group)) continue;
    for (SchemaId s : d.operations) {
      if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
    }
  }
  return out;
}

bool Domain::operation_declared_for(SchemaId op, TypeId t) const {
  if (m_declarations.empty()) return true;
  for (const auto& d : m_declarations) {
    if (is_subtype(t, d.group) && std::find(d.operations.begin(), d.operations.end(), op) != d.operations.end())
      return true;
  }
  return false;
}

bool Domain::has_conditional_effects() const {
  return std::any_of(m_schemas.begin(), m_schemas.end(), [](const Schema& s) {
    return std::any_of(s.effects.begin(), s.effects.end(), [](const Effect& e) { return e.conditional(); });
  });
}

namespace {
bool condition_has(const Condition& c, bool want_negative_atom, bool want_equality) {
  bool found = false;
  for_each_literal(c, [&](const Literal& l) {
    found = found || (want_equality && l.kind == Literal::Kind::Equality) ||
            (want_negative_atom && l.kind == Literal::Kind::Atom && l.negated);
  });
  return found;
}
}  // namespace

const char* connective_name(Formula::Kind k) {
  switch (k) {
    case Formula::Kind::Literal: return "literal";
    case Formula::Kind::And: return "and";
    case Formula::Kind::Or: return "or";
    case Formula::Kind::Forall: return "forall";
    case Formula::Kind::Exists: return "exists";
  }
  return "?";
}

// Whether some condition of the domain (precondition, effect condition, axiom body) passes `test`.
template <class Test>
bool any_condition(const std::vector<Schema>& schemas, const std::vector<Axiom>& axioms, Test&& test) {
  for (const Schema& s : schemas) {
    if (test(s.precondition)) return true;
    for (const Effect& e : s.effects)
      if (test(e.when)) return true;
  }
  return std::any_of(axioms.begin(), axioms.end(), [&](const Axiom& a) { return test(a.body); });
}

bool Domain::has_formulas() const {
  return any_condition(m_schemas, m_axioms, [](const Condition& c) { return !c.formulas.empty(); });
}

bool Domain::has_negative_preconditions() const {
  return any_condition(m_schemas, m_axioms, [](const Condition& c) { return condition_has(c, true, false); });
}

bool Domain::has_equality() const {
  return any_condition(m_schemas, m_axioms, [](const Condition& c) { return condition_has(c, false, true); });
}

bool Domain::unit_cost() const {
  return std::all_of(m_schemas.begin(), m_schemas.end(),
                     [](const Schema& s) { return s.cost == 1 && !s.cost_function.valid(); });
}

std::vector<std::string> Domain::type_names() const {
  std::vector<std::string> v;
  for (const auto& t : m_types) v.push_back(t.name);
  return v;
}
std::vector<std::string> Domain::predicate_names() const {
  std::vector<std::string> v;
  for (const auto& p : m_predicates) v.push_back(p.name);
  return v;
}
std::vector<std::string> Domain::schema_names() const {
  std::vector<std::string> v;
  for (const auto& s : m_schemas) v.push_back(s.name);
  return v;
}

DomainBuilder::DomainBuilder(std::string name, SourceFilePtr file) : m_domain(std::make_shared<Domain>()) {
  m_domain->m_name = std::move(name);
  m_domain->m_locations.file = std::move(file);
  m_domain->m_types.push_back(TypeInfo{"object", {}, {}});
  m_domain->m_type_names.insert("object", TypeId{0});
  m_domain->m_locations.types.emplace_back();
}

TypeId DomainBuilder::add_type(std::string_view name, SourceRange where) {
  assert(!m_sealed);
  auto& d = *m_domain;
  TypeId id{static_cast<std::uint32_t>(d.m_types.size())};
  if (!d.m_type_names.insert(name, id)) {
    TypeId old = d.m_type_names.find(name);
    m_diags.error("E201", fmt::format("duplicate type or group '{}'", name), where)
        .note("first declared here", d.m_locations.types[old.index()]);
    return TypeId::none();
  }
  d.m_types.push_back(TypeInfo{std::string(name), {}, {}});
  d.m_locations.types.push_back(std::move(where));
  return id;
}

void DomainBuilder::add_parent(TypeId member, TypeId group, SourceRange where) {
  if (!member.valid() || !group.valid()) return;
  assert(!m_sealed);
  auto& ps = m_domain->m_types[member.index()].parents;
  if (std::find(ps.begin(), ps.end(), group) != ps.end()) return;
  ps.push_back(group);
  m_domain->m_types[group.index()].children.push_back(member);
  m_parent_edges.push_back({{member, group}, std::move(where)});
}

PredicateId DomainBuilder::add_predicate(Predicate p, SourceRange where) {
  auto& d = *m_domain;
  PredicateId id{static_cast<std::uint32_t>(d.m_predicates.size())};
  if (!d.m_predicate_names.insert(p.name, id)) {
    PredicateId old = d.m_predicate_names.find(p.name);
    m_diags.error("E201", fmt::format("duplicate predicate '{}'", p.name), where)
        .note("first declared here", d.m_locations.predicates[old.index()]);
    return PredicateId::none();
  }
  d.m_predicates.push_back(std::move(p));
  d.m_locations.predicates.push_back(std::move(where));
  return id;
}

SchemaId DomainBuilder::add_schema(Schema s, SourceRange where) {
  auto& d = *m_domain;
  SchemaId id{static_cast<std::uint32_t>(d.m_schemas.size())};
  if (!d.m_schema_names.insert(s.name, id)) {
    SchemaId old = d.m_schema_names.find(s.name);
    m_diags.error("E201", fmt::format("duplicate operation '{}'", s.name), where)
        .note("first declared here", d.m_locations.schemas[old.index()]);
    return SchemaId::none();
  }
  d.m_schemas.push_back(std::move(s));
  d.m_locations.schemas.push_back(std::move(where));
  return id;
}

void DomainBuilder::set_schema(SchemaId id, Schema s) { m_domain->m_schemas[id.index()] = std::move(s); }

ObjectId DomainBuilder::add_constant(std::string_view name, TypeId type, SourceRange where) {
  auto& d = *m_domain;
  ObjectId id{static_cast<std::uint32_t>(d.m_constants.size())};
  if (!d.m_constant_names.insert(name, id)) {
    ObjectId old = d.m_constant_names.find(name);
    m_diags.error("E201", fmt::format("duplicate constant '{}'", name), where)
        .note("first declared here", d.m_locations.constants[old.index()]);
    return ObjectId::none();
  }
  d.m_constants.push_back(Constant{std::string(name), type});
  d.m_locations.constants.push_back(std::move(where));
  return id;
}

FunctionId DomainBuilder::add_function(Function f, SourceRange where) {
  auto& d = *m_domain;
  FunctionId id{static_cast<std::uint32_t>(d.m_functions.size())};
  if (!d.m_function_names.insert(f.name, id)) {
    FunctionId old = d.m_function_names.find(f.name);
    m_diags.error("E201", fmt::format("duplicate function '{}'", f.name), where)
        .note("first declared here", d.m_locations.functions[old.index()]);
    return FunctionId::none();
  }
  d.m_functions.push_back(std::move(f));
  d.m_locations.functions.push_back(std::move(where));
  return id;
}

void DomainBuilder::add_declaration(OperationDeclaration decl, SourceRange where) {
  m_domain->m_declarations.push_back(std::move(decl));
  m_domain->m_locations.declarations.push_back(std::move(where));
}

void DomainBuilder::add_axiom(Axiom a, SourceRange where) {
  auto& d = *m_domain;
  if (a.head.valid() && a.head.index() < d.m_predicates.size()) d.m_predicates[a.head.index()].derived = true;
  d.m_axioms.push_back(std::move(a));
  d.m_locations.axioms.push_back(std::move(where));
}

namespace {

// Checks of one schema's formulas: arities, variable ranges, argument types.
class SchemaChecker {
 public:
  SchemaChecker(const Domain& d, Diagnostics& diags, SourceRange where)
      : m_d(d), m_diags(diags), m_where(std::move(where)) {}

  void check(const Schema& s) {
    std::vector<Parameter> vars = s.params;
    check_condition(s, s.precondition, vars, "precondition");
    for (const auto& e : s.effects) {
      std::vector<Parameter> ev = vars;
      ev.insert(ev.end(), e.forall.begin(), e.forall.end());
      check_condition(s, e.when, ev, "effect condition");
      for (const auto& l : e.literals) {
        if (l.kind != Literal::Kind::Atom) {
          m_diags.error("E209", fmt::format("operation '{}': an effect cannot be an equality", s.name), m_where);
          continue;
        }
        check_literal(s, l, ev, "effect");
      }
    }
    if (s.cost_function.valid()) check_cost(s);
  }

 private:
  TypeId term_type(const Term& t, const std::vector<Parameter>& vars) const {
    if (t.is_variable()) return t.index < vars.size() ? vars[t.index].type : TypeId::none();
    return t.index < m_d.constants().size() ? m_d.constants()[t.index].type : TypeId::none();
  }

  // Every category an argument of type `have` can be must be acceptable to `want`.
  bool compatible(TypeId have, TypeId want) const {
    if (m_d.is_subtype(have, want)) return true;
    for (TypeId c : m_d.categories()) {
      if (m_d.is_subtype(c, have) && !m_d.is_subtype(c, want)) return false;
    }
    return true;
  }

  void check_cost(const Schema& s) {
    if (s.cost_function.index() >= m_d.functions().size()) {
      m_diags.error("E204", fmt::format("operation '{}': unknown function in its cost", s.name), m_where);
      return;
    }
    const Function& f = m_d.function(s.cost_function);
    if (f.params.size() != s.cost_args.size()) {
      m_diags.error("E205",
                    fmt::format("operation '{}': function '{}' takes {} argument(s), {} given in its cost", s.name,
                                f.name, f.params.size(), s.cost_args.size()),
                    m_where);
      return;
    }
    for (std::size_t i = 0; i < s.cost_args.size(); ++i) {
      TypeId have = term_type(s.cost_args[i], s.params);
      if (!have.valid()) {
        m_diags.error("E207",
                      fmt::format("operation '{}': its cost refers to an undefined variable or constant", s.name),
                      m_where);
        return;
      }
      if (!compatible(have, f.params[i].type))
        m_diags.error("E206",
                      fmt::format("operation '{}': argument {} of function '{}' must be {}, but is {}", s.name, i + 1,
                                  f.name, m_d.type(f.params[i].type).name, m_d.type(have).name),
                      m_where);
    }
  }

  void check_condition(const Schema& s, const Condition& c, const std::vector<Parameter>& vars, const char* where) {
    for (const auto& l : c.literals) check_literal(s, l, vars, where);
    std::vector<Parameter> scope = vars;
    for (const auto& f : c.formulas) check_formula(s, f, scope, where);
  }

  // A quantifier's variables are in scope in its body only.
  void check_formula(const Schema& s, const Formula& f, std::vector<Parameter>& vars, const char* where) {
    if (f.kind == Formula::Kind::Literal) {
      check_literal(s, f.literal, vars, where);
      return;
    }
    const bool quantifier = f.kind == Formula::Kind::Forall || f.kind == Formula::Kind::Exists;
    if (quantifier != !f.vars.empty() || (quantifier && f.parts.size() != 1)) {
      m_diags.error("E153",
                    fmt::format("operation '{}': a malformed '{}' in its {}", s.name, connective_name(f.kind), where),
                    m_where);
      return;
    }
    vars.insert(vars.end(), f.vars.begin(), f.vars.end());
    for (const auto& p : f.parts) check_formula(s, p, vars, where);
    vars.resize(vars.size() - f.vars.size());
  }

  void check_literal(const Schema& s, const Literal& l, const std::vector<Parameter>& vars, const char* where) {
    for (const auto& t : l.args) {
      if (!term_type(t, vars).valid()) {
        m_diags.error("E207",
                      fmt::format("operation '{}': {} refers to an undefined variable or constant", s.name, where),
                      m_where);
        return;
      }
    }
    if (l.kind == Literal::Kind::Equality) {
      if (l.args.size() != 2)
        m_diags.error("E205", fmt::format("operation '{}': an equality needs two terms", s.name), m_where);
      return;
    }
    if (!l.predicate.valid() || l.predicate.index() >= m_d.predicates().size()) {
      m_diags.error("E204", fmt::format("operation '{}': unknown predicate in {}", s.name, where), m_where);
      return;
    }
    const Predicate& p = m_d.predicate(l.predicate);
    if (p.params.size() != l.args.size()) {
      m_diags.error("E205",
                    fmt::format("operation '{}': predicate '{}' takes {} argument(s), {} given in {}", s.name, p.name,
                                p.params.size(), l.args.size(), where),
                    m_where);
      return;
    }
    for (std::size_t i = 0; i < l.args.size(); ++i) {
      TypeId have = term_type(l.args[i], vars);
      if (!compatible(have, p.params[i].type)) {
        std::string term = l.args[i].is_variable() ? vars[l.args[i].index].name : m_d.constants()[l.args[i].index].name;
        m_diags.error("E206",
                      fmt::format("operation '{}': argument {} of '{}' must be {}, but '{}' is {}", s.name, i + 1,
                                  p.name, m_d.type(p.params[i].type).name, term, m_d.type(have).name),
                      m_where);
      }
    }
  }

  const Domain& m_d;
  Diagnostics& m_diags;
  SourceRange m_where;
};

}  // namespace

bool DomainBuilder::seal_types() {
  if (m_sealed) return !m_cyclic;
  m_sealed = true;
  auto& d = *m_domain;
  const std::size_t n = d.m_types.size();
  // Types without a declared group belong to `object`.
  for (std::size_t t = 1; t < n; ++t) {
    if (d.m_types[t].parents.empty()) {
      d.m_types[t].parents.push_back(Domain::object_type());
      d.m_types[0].children.push_back(TypeId{static_cast<std::uint32_t>(t)});
    }
  }
  // Reflexive-transitive closure by DFS from each type along parent edges; a path back to the start is a cycle.
  d.m_subtype.assign(n * n, 0);
  bool cyclic = false;
  for (std::size_t t = 0; t < n; ++t) {
    std::vector<TypeId> stack{TypeId{static_cast<std::uint32_t>(t)}};
    d.m_subtype[t * n + t] = 1;
    while (!stack.empty()) {
      TypeId cur = stack.back();
      stack.pop_back();
      for (TypeId p : d.m_types[cur.index()].parents) {
        if (p.index() == t) {
          if (!cyclic) {
            SourceRange where = d.m_locations.types[t];
            for (auto& [edge, r] : m_parent_edges) {
              if (edge.first == cur) where = r;
            }
            m_diags.error("E202", fmt::format("group '{}' contains itself", d.m_types[t].name), where);
          }
          cyclic = true;
          continue;
        }
        if (!d.m_subtype[t * n + p.index()]) {
          d.m_subtype[t * n + p.index()] = 1;
          stack.push_back(p);
        }
      }
    }
  }
  m_cyclic = cyclic;
  if (cyclic) return false;
  for (std::size_t t = 0; t < n; ++t) {
    if (d.m_types[t].children.empty() && t != 0) d.m_categories.push_back(TypeId{static_cast<std::uint32_t>(t)});
  }
  if (n == 1) d.m_categories.push_back(Domain::object_type());  // untyped PDDL: objects are of type `object`
  return true;
}

// Axiom bodies are checked as preconditions over the axiom's variables; a derived predicate may not be an effect;
// strata: stratum(head) >= stratum(q) for a derived q in the body, > when q is negated there. More than one stratum a
// derived predicate is a cycle through a negation (Bellman-Ford: no fixpoint within that many rounds).
void DomainBuilder::check_axioms() {
  auto& d = *m_domain;
  if (d.m_axioms.empty()) return;
  for (std::size_t i = 0; i < d.m_axioms.size(); ++i) {
    const Axiom& a = d.m_axioms[i];
    const SourceRange& where = d.m_locations.axioms[i];
    if (!a.head.valid() || a.head.index() >= d.m_predicates.size()) {
      m_diags.error("E204", "an axiom defines an unknown predicate", where);
      continue;
    }
    const Predicate& h = d.m_predicates[a.head.index()];
    if (a.arity != h.params.size() || a.params.size() < a.arity) {
      m_diags.error("E205",
                    fmt::format("derived predicate '{}' takes {} argument(s), its axiom has {}", h.name,
                                h.params.size(), a.arity),
                    where);
      continue;
    }
    Schema pseudo{fmt::format("(:derived {})", h.name), a.params, a.body, {}};
    SchemaChecker(d, m_diags, where).check(pseudo);
  }
  for (std::size_t i = 0; i < d.m_schemas.size(); ++i) {
    for (const auto& e : d.m_schemas[i].effects) {
      for (const auto& l : e.literals) {
        if (l.kind != Literal::Kind::Atom || !l.predicate.valid() || l.predicate.index() >= d.m_predicates.size() ||
            !d.m_predicates[l.predicate.index()].derived)
          continue;
        m_diags.error("E213",
                      fmt::format("operation '{}' changes '{}', a derived predicate (only its axioms define it)",
                                  d.m_schemas[i].name, d.m_predicates[l.predicate.index()].name),
                      d.m_locations.schemas[i]);
      }
    }
  }
  if (m_diags.has_errors()) return;
  const std::size_t n = d.m_predicates.size();
  std::vector<std::uint32_t> stratum(n, 0);
  std::size_t num_derived = 0;
  for (const auto& p : d.m_predicates) num_derived += p.derived;
  for (std::size_t round = 0;; ++round) {
    bool changed = false;
    for (const Axiom& a : d.m_axioms) {
      for_each_literal(a.body, [&](const Literal& l) {
        if (l.kind != Literal::Kind::Atom || !d.m_predicates[l.predicate.index()].derived) return;
        const std::uint32_t need = stratum[l.predicate.index()] + (l.negated ? 1 : 0);
        if (stratum[a.head.index()] < need) {
          stratum[a.head.index()] = need;
          changed = true;
        }
      });
    }
    if (!changed) break;
    if (round > num_derived) {
      std::uint32_t worst = 0;
      for (std::size_t i = 1; i < d.m_axioms.size(); ++i)
        if (stratum[d.m_axioms[i].head.index()] > stratum[d.m_axioms[worst].head.index()])
          worst = static_cast<std::uint32_t>(i);
      m_diags
          .error("E214",
                 fmt::format("derived predicate '{}' depends on its own negation (through its axioms): the "
                             "axioms cannot be stratified",
                             d.m_predicates[d.m_axioms[worst].head.index()].name),
                 d.m_locations.axioms[worst])
          .note(
              "a derived predicate may use the negation of another derived predicate only if that one does not "
              "depend on it");
      return;
    }
  }
  for (Axiom& a : d.m_axioms) a.stratum = stratum[a.head.index()];
  std::vector<std::size_t> order(d.m_axioms.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return d.m_axioms[x].stratum < d.m_axioms[y].stratum; });
  std::vector<Axiom> axioms;
  std::vector<SourceRange> where;
  for (std::size_t i : order) {
    axioms.push_back(std::move(d.m_axioms[i]));
    where.push_back(std::move(d.m_locations.axioms[i]));
  }
  d.m_axioms = std::move(axioms);
  d.m_locations.axioms = std::move(where);
}

Expected<DomainPtr> DomainBuilder::build() && {
  if (!seal_types()) return std::move(m_diags);
  auto& d = *m_domain;

  d.m_static.assign(d.m_predicates.size(), 1);
  for (std::size_t i = 0; i < d.m_schemas.size(); ++i) {
    const Schema& s = d.m_schemas[i];
    SchemaChecker(d, m_diags, d.m_locations.schemas[i]).check(s);
    for (const auto& e : s.effects) {
      for (const auto& l : e.literals) {
        if (l.kind == Literal::Kind::Atom && l.predicate.valid() && l.predicate.index() < d.m_static.size())
          d.m_static[l.predicate.index()] = 0;
      }
    }
  }
  for (const auto& p : d.m_predicates)
    if (p.derived) d.m_static[static_cast<std::size_t>(&p - d.m_predicates.data())] = 0;
  for (std::size_t i = 0; i < d.m_declarations.size(); ++i) {
    for (SchemaId s : d.m_declarations[i].operations) {
      if (!s.valid() || s.index() >= d.m_schemas.size())
        m_diags.error("E208", "operation declaration names an unknown operation", d.m_locations.declarations[i]);
    }
  }
  check_axioms();
  if (m_diags.has_errors()) return std::move(m_diags);
  DomainPtr out = std::move(m_domain);
  return Expected<DomainPtr>(std::move(out), std::move(m_diags));
}

}  // namespace t2r::domain
