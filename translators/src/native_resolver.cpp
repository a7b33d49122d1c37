// The native syntax trees resolved over DomainBuilder and TaskBuilder: names, arities and types are looked up in the
// builder's partial model.
#include <algorithm>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include "literal_resolver.hpp"
#include "native_ast.hpp"
#include "t2r/domain/names.hpp"
#include "t2r/translators/native_parser.hpp"

namespace t2r::translators::native {

using domain::Diagnostic;
using domain::Diagnostics;
using domain::SourceFilePtr;
using domain::to_lower;
using domain::TypeId;

namespace {

// Unknown predicates, arities and argument types, in schemas and tasks alike.
const Wording k_wording{.declared_note = "'{}' is declared here"};

// ---------------------------------------------------------------------------------------------------------------
// Resolution of a domain syntax tree into the model.

struct Variable {
  std::string name;
  TypeId type;
};

class DomainResolver {
 public:
  DomainResolver(DomainAst& ast, const SourceFilePtr& file) : m_ast(ast), m_b(ast.name.text, file) {}

  domain::Expected<domain::DomainPtr> run() {
    types();
    constants();
    predicates();
    std::vector<domain::SchemaId> ids = schema_headers();
    declarations();
    for (std::size_t i = 0; i < m_ast.operations.size(); ++i) {
      if (ids[i].valid()) schema_body(m_ast.operations[i], ids[i], m_param_ranges[i]);
    }
    return std::move(m_b).build();
  }

 private:
  Diagnostics& diags() { return m_b.diagnostics(); }
  const domain::Domain& d() const { return m_b.partial(); }

  void types() {
    auto check_root = [&](const Name& n) {
      if (to_lower(n.text) != "object") return true;
      diags().error("E223", "'object' is the root type: every type belongs to it, so it cannot be listed in a group",
                    n.range);
      return false;
    };
    for (const auto& s : m_ast.type_statements) {
      const Name& n = s.group ? m_ast.groups[s.index].name : m_ast.categories[s.index];
      if (s.group && to_lower(n.text) == "object") {
        diags().error("E223", "'object' is the root type and cannot be declared as a group", n.range);
        continue;
      }
      if (!s.group && d().find_type(n.text).valid() && !is_group_name(n.text)) continue;  // `category X` twice
      m_b.add_type(n.text, n.range);
    }
    for (const auto& g : m_ast.groups) {
      TypeId gid = d().find_type(g.name.text);
      for (const auto& m : g.members) {
        if (!check_root(m)) continue;
        TypeId mid = d().find_type(m.text);
        if (!mid.valid()) mid = m_b.add_type(m.text, m.range);
        if (gid.valid() && gid != domain::Domain::object_type()) m_b.add_parent(mid, gid, m.range);
      }
    }
  }

  bool is_group_name(std::string_view n) const {
    return std::any_of(m_ast.groups.begin(), m_ast.groups.end(),
                       [&](const GroupAst& g) { return to_lower(g.name.text) == to_lower(n); });
  }

  TypeId resolve_type(const std::optional<Name>& n) {
    if (!n) return domain::Domain::object_type();
    TypeId t = d().find_type(n->text);
    if (t.valid()) return t;
    auto& e = diags().error("E203", fmt::format("unknown type or group '{}'", n->text), n->range);
    note_did_you_mean(e, n->text, d().type_names());
    e.note(fmt::format("declare it with 'category {}' or list it in a group", n->text));
    return TypeId::none();
  }

  // Parameters with resolved types; none() when a type is unknown or a name repeats.
  std::optional<std::vector<domain::Parameter>> params(const std::vector<TypedName>& in,
                                                       std::vector<domain::Parameter> scope = {},
                                                       const std::vector<SourceRange>& scope_ranges = {}) {
    std::vector<domain::Parameter> out;
    std::vector<SourceRange> ranges = scope_ranges;
    bool ok = true;
    std::vector<domain::Parameter> all = std::move(scope);
    for (const auto& p : in) {
      TypeId t = resolve_type(p.type);
      for (std::size_t k = 0; k < all.size(); ++k) {
        if (to_lower(all[k].name) == to_lower(p.name.text)) {
          auto& e = diags().error("E201", fmt::format("duplicate variable '{}'", p.name.text), p.name.range);
          if (k < ranges.size()) e.note("first declared here", ranges[k]);
          ok = false;
        }
      }
      all.push_back({p.name.text, t});
      ranges.push_back(p.name.range);
      out.push_back({p.name.text, t});
      ok = ok && t.valid();
    }
    if (!ok) return std::nullopt;
    return out;
  }

  void constants() {
    for (const auto& c : m_ast.constants) {
      TypeId t = resolve_type(c.type);
      if (t.valid()) m_b.add_constant(c.name.text, t, c.name.range);
    }
  }

  void predicates() {
    for (const auto& p : m_ast.predicates) {
      auto ps = params(p.params);
      // A predicate with a bad parameter is still added so that literals using it report nothing more.
      domain::Predicate pred{p.name.text, ps ? *ps : std::vector<domain::Parameter>{}};
      if (!ps) {
        m_bad_predicates.push_back(to_lower(p.name.text));
        for (const auto& tp : p.params) pred.params.push_back({tp.name.text, domain::Domain::object_type()});
      }
      m_b.add_predicate(std::move(pred), p.name.range);
    }
  }

  std::vector<domain::SchemaId> schema_headers() {
    std::vector<domain::SchemaId> ids;
    for (const auto& op : m_ast.operations) {
      auto ps = params(op.params);
      m_param_ranges.emplace_back();
      for (const auto& p : op.params) m_param_ranges.back().push_back(p.name.range);
      domain::Schema s;
      s.name = op.name.text;
      s.cost = op.cost;
      if (ps) s.params = *ps;
      domain::SchemaId id = m_b.add_schema(s, op.name.range);
      ids.push_back(ps ? id : domain::SchemaId::none());
    }
    return ids;
  }

  void declarations() {
    for (const auto& decl : m_ast.declarations) {
      TypeId g = d().find_type(decl.group.text);
      bool ok = true;
      if (!g.valid()) {
        auto& e = diags().error("E220", fmt::format("unknown group '{}'", decl.group.text), decl.group.range);
        note_did_you_mean(e, decl.group.text, d().type_names());
        ok = false;
      }
      domain::OperationDeclaration od{g, {}};
      for (const auto& o : decl.operations) {
        domain::SchemaId s = d().find_schema(o.text);
        if (!s.valid()) {
          auto& e = diags().error(
              "E208", fmt::format("operation '{}' is declared for '{}' but never defined", o.text, decl.group.text),
              o.range);
          note_did_you_mean(e, o.text, d().schema_names());
          e.note(fmt::format("define it with 'operation {}(...)'", o.text));
          ok = false;
          continue;
        }
        if (std::find(od.operations.begin(), od.operations.end(), s) == od.operations.end()) od.operations.push_back(s);
      }
      if (ok) m_b.add_declaration(std::move(od), decl.range);
    }
  }

  std::optional<domain::Term> term(const Name& n, const std::vector<Variable>& vars, TypeId& type) {
    for (std::size_t i = vars.size(); i-- > 0;) {
      if (to_lower(vars[i].name) == to_lower(n.text)) {
        type = vars[i].type;
        return domain::Term::variable(static_cast<std::uint32_t>(i));
      }
    }
    domain::ObjectId c = d().find_constant(n.text);
    if (c.valid()) {
      type = d().constants()[c.index()].type;
      return domain::Term::constant(c);
    }
    auto& e = diags().error("E207", fmt::format("unknown variable or constant '{}'", n.text), n.range);
    std::vector<std::string> names;
    for (const auto& v : vars) names.push_back(v.name);
    for (const auto& k : d().constants()) names.push_back(k.name);
    note_did_you_mean(e, n.text, names);
    return std::nullopt;
  }

  std::optional<domain::Literal> literal(const LiteralAst& l, const std::vector<Variable>& vars, bool effect) {
    domain::Literal out;
    out.negated = l.negated;
    if (l.kind == LiteralAst::Kind::Equality) {
      if (effect) {
        diags().error("E209", "an effect cannot be an equality: effects make atoms true or false", l.range);
        return std::nullopt;
      }
      out.kind = domain::Literal::Kind::Equality;
      bool ok = true;
      for (const auto& a : l.args) {
        TypeId t;
        auto tm = term(a, vars, t);
        if (tm) out.args.push_back(*tm);
        ok = ok && tm.has_value();
      }
      if (!ok) return std::nullopt;
      return out;
    }
    LiteralResolver r(d(), diags(), k_wording);
    domain::Diagnostic* unknown = nullptr;
    domain::PredicateId p = r.predicate(l.predicate.text, l.predicate.range, &unknown);
    if (!p.valid()) {
      bool is_var = std::any_of(vars.begin(), vars.end(),
                                [&](const Variable& v) { return to_lower(v.name) == to_lower(l.predicate.text); });
      if (is_var && l.args.empty())
        unknown->note(fmt::format("'{}' is a variable; a literal is 'predicate(args)' or 'a = b'", l.predicate.text));
      return std::nullopt;
    }
    const domain::Predicate& pred = d().predicate(p);
    if (std::find(m_bad_predicates.begin(), m_bad_predicates.end(), to_lower(pred.name)) != m_bad_predicates.end())
      return std::nullopt;
    const Signature sig = r.of(p);
    if (!r.arity_fits(sig, l.args.size(), l.range)) return std::nullopt;
    out.predicate = p;
    bool ok = true;
    for (std::size_t i = 0; i < l.args.size(); ++i) {
      TypeId have;
      auto tm = term(l.args[i], vars, have);
      if (!tm) {
        ok = false;
        continue;
      }
      if (!r.argument_fits(sig, i, {have, l.args[i].text, l.args[i].range}, TypeMatch::Possible)) ok = false;
      out.args.push_back(*tm);
    }
    if (!ok) return std::nullopt;
    return out;
  }

  void schema_body(const OperationAst& op, domain::SchemaId id, const std::vector<SourceRange>& ranges) {
    domain::Schema s = d().schema(id);
    std::vector<Variable> vars;
    for (const auto& p : s.params) vars.push_back({p.name, p.type});
    for (const auto& l : op.requires_) {
      auto lit = literal(l, vars, false);
      if (lit) s.precondition.literals.push_back(std::move(*lit));
    }
    for (const auto& e : op.effects) {
      domain::Effect eff;
      std::vector<Variable> evars = vars;
      if (!e.forall.empty()) {
        auto fv = params(e.forall, s.params, ranges);
        if (!fv) continue;
        eff.forall = *fv;
        for (const auto& p : eff.forall) evars.push_back({p.name, p.type});
      }
      for (const auto& l : e.when) {
        auto lit = literal(l, evars, false);
        if (lit) eff.when.literals.push_back(std::move(*lit));
      }
      for (const auto& l : e.literals) {
        auto lit = literal(l, evars, true);
        if (lit) eff.literals.push_back(std::move(*lit));
      }
      s.effects.push_back(std::move(eff));
    }
    m_b.set_schema(id, std::move(s));
  }

  DomainAst& m_ast;
  domain::DomainBuilder m_b;
  std::vector<std::string> m_bad_predicates;
  std::vector<std::vector<SourceRange>> m_param_ranges;  // parameter positions, indexed like the operations
};

// ---------------------------------------------------------------------------------------------------------------
// Resolution of a task syntax tree.

class TaskResolver {
 public:
  TaskResolver(TaskAst& ast, const SourceFilePtr& file, const domain::DomainPtr& dom)
      : m_ast(ast), m_d(*dom), m_b(dom, ast.name.text, file) {}

  domain::Expected<domain::TaskPtr> run() {
    if (m_ast.domain && to_lower(m_ast.domain->text) != to_lower(m_d.name())) {
      diags().error("E222",
                    fmt::format("task '{}' is for domain '{}', but the domain given is '{}'", m_ast.name.text,
                                m_ast.domain->text, m_d.name()),
                    m_ast.domain->range);
    }
    if (m_ast.directive) m_b.set_directive(*m_ast.directive);
    objects();
    for (const auto& l : m_ast.init) {
      if (l.negated || l.kind == LiteralAst::Kind::Equality) {
        diags().error("E224",
                      "the initial state lists the atoms that are true; negations and equalities cannot appear "
                      "in 'init' (everything not listed is false)",
                      l.range);
        continue;
      }
      auto a = atom(l);
      if (a) m_b.add_init(std::move(a->atom), l.range);
    }
    for (const auto& l : m_ast.goal) {
      auto a = atom(l);
      if (a) m_b.add_goal(std::move(*a), l.range);
    }
    for (auto& i : m_ast.interferences) interference(i);
    return std::move(m_b).build();
  }

 private:
  Diagnostics& diags() { return m_b.diagnostics(); }

  void objects() {
    for (const auto& o : m_ast.objects) {
      TypeId t;
      if (o.type) {
        t = m_d.find_type(o.type->text);
        if (!t.valid()) {
          auto& e = diags().error("E203", fmt::format("unknown category '{}'", o.type->text), o.type->range);
          note_did_you_mean(e, o.type->text, m_d.type_names());
          continue;
        }
      } else {
        std::string_view cat = implied_category(o.name.text);
        t = m_d.find_type(cat);
        if (!t.valid() || !m_d.type(t).children.empty()) {
          std::string why = t.valid() ? fmt::format("'{}' is a group, not a category", m_d.type(t).name)
                                      : fmt::format("domain '{}' has no category '{}'", m_d.name(), cat);
          auto& e = diags().error("E221", fmt::format("cannot tell the category of object '{}': {}", o.name.text, why),
                                  o.name.range);
          std::vector<std::string> cats;
          for (TypeId c : m_d.categories()) cats.push_back(m_d.type(c).name);
          note_did_you_mean(e, cat, cats);
          e.note(fmt::format("write '{}: Category' to give its category", o.name.text));
          continue;
        }
      }
      m_b.add_object(o.name.text, t, o.name.range);
    }
  }

  std::optional<domain::GroundLiteral> atom(const LiteralAst& l) {
    if (l.kind == LiteralAst::Kind::Equality) {
      diags().error("E224", "a task's literals are atoms: equalities between objects cannot appear here", l.range);
      return std::nullopt;
    }
    LiteralResolver r(m_d, diags(), k_wording);
    domain::PredicateId p = r.predicate(l.predicate.text, l.predicate.range);
    if (!p.valid()) return std::nullopt;
    const Signature sig = r.of(p);
    if (!r.arity_fits(sig, l.args.size(), l.range)) return std::nullopt;
    domain::GroundLiteral out{l.negated, {p, {}}};
    bool ok = true;
    const domain::Task& t = m_b.partial();
    for (std::size_t i = 0; i < l.args.size(); ++i) {
      domain::ObjectId o = t.find_object(l.args[i].text);
      if (!o.valid()) {
        auto& e = diags().error("E210", fmt::format("unknown object '{}'", l.args[i].text), l.args[i].range);
        note_did_you_mean(e, l.args[i].text, t.object_names());
        ok = false;
        continue;
      }
      if (!r.argument_fits(sig, i, {t.object(o).type, t.object(o).name, l.args[i].range}, TypeMatch::Exact)) ok = false;
      out.atom.args.push_back(o);
    }
    if (!ok) return std::nullopt;
    return out;
  }

  void interference(const InterferenceAst& a) {
    domain::Interference i;
    i.name = a.name.text;
    bool ok = true;
    if (a.step && a.when) {
      diags()
          .error("E225", fmt::format("interference '{}' has two triggers: use 'at step N' or 'when ...'", a.name.text),
                 a.when_range)
          .note("the other trigger is here", a.step_range);
      ok = false;
    } else if (!a.step && !a.when) {
      diags().error("E225",
                    fmt::format("interference '{}' has no trigger: add 'at step N' or 'when LITERALS'", a.name.text),
                    a.name.range);
      ok = false;
    }
    if (a.step) {
      i.trigger = domain::Interference::Trigger::AtStep;
      i.step = *a.step;
    }
    if (a.when) {
      i.trigger = domain::Interference::Trigger::WhenHolds;
      for (const auto& l : *a.when) {
        auto g = atom(l);
        if (g)
          i.condition.push_back(std::move(*g));
        else
          ok = false;
      }
    }
    for (const auto& l : a.effects) {
      auto g = atom(l);
      if (g)
        i.edits.push_back(std::move(*g));
      else
        ok = false;
    }
    if (a.says) i.sentence = *a.says;
    if (a.label) i.label = *a.label;
    i.unseen = a.unseen;
    if (ok) m_b.add_interference(std::move(i), a.name.range);
  }

  TaskAst& m_ast;
  const domain::Domain& m_d;
  domain::TaskBuilder m_b;
};

}  // namespace

domain::Expected<domain::DomainPtr> resolve_domain(DomainAst& ast, const SourceFilePtr& file) {
  return DomainResolver(ast, file).run();
}

domain::Expected<domain::TaskPtr> resolve_task(TaskAst& ast, const SourceFilePtr& file, const domain::DomainPtr& dom) {
  return TaskResolver(ast, file, dom).run();
}

}  // namespace t2r::translators::native
