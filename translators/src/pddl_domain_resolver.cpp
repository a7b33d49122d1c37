// The PDDL domain's syntax tree resolved over DomainBuilder: types, constants, predicates, functions, the actions'
// names and the t2r comments; the actions' bodies are pddl_action_resolver.cpp's.
#include <algorithm>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include <fmt/format.h>

#include "literal_resolver.hpp"
#include "pddl_formula.hpp"
#include "pddl_resolve.hpp"
#include "t2r/domain/names.hpp"
#include "t2r/translators/pddl.hpp"

namespace t2r::translators {

using domain::Diagnostic;
using domain::Diagnostics;
using domain::Domain;
using domain::DomainBuilder;
using domain::DomainPtr;
using domain::Expected;
using domain::Parameter;
using domain::Schema;
using domain::SchemaId;
using domain::SourceFilePtr;
using domain::SourceRange;
using domain::to_lower;
using domain::TypeId;
using pddl::Name;
using pddl::Pragma;
using pddl::TypedList;
using pddl::TypedName;
using pddl::TypeRef;

namespace pddl {

TypeId resolve_type(const Domain& d, const TypeRef& t, Diagnostics& diags) {
  switch (t.kind) {
    case TypeRef::Kind::Object: return Domain::object_type();
    case TypeRef::Kind::Malformed: return TypeId::none();
    case TypeRef::Kind::Either: return d.find_type(t.either_name);
    case TypeRef::Kind::Named: break;
  }
  TypeId id = d.find_type(t.name.text);
  if (!id.valid()) {
    auto& diag = diags.error("E203", fmt::format("unknown type '{}'", t.name.text), t.name.range);
    note_did_you_mean(diag, t.name.text, d.type_names());
  }
  return id;
}

}  // namespace pddl

namespace {

class DomainResolver {
 public:
  DomainResolver(const pddl::DomainAst& ast, const SourceFilePtr& file, Diagnostics read)
      : m_ast(ast), m_file(file), m_b(ast.name, file) {
    m_b.diagnostics() = std::move(read);
  }

  Expected<DomainPtr> run() {
    for (const TypedList& sec : m_ast.types) types(sec);
    also_pragmas();
    either_types();
    if (!m_b.seal_types()) return std::move(diags());
    for (const TypedList& sec : m_ast.constants) constants(sec);
    type_predicate_pragmas();
    for (const auto& p : m_ast.predicates) predicate(p);
    for (const auto& f : m_ast.functions) function(f);
    std::vector<SchemaId> ids;
    for (const auto& a : m_ast.actions) ids.push_back(declare_action(a));
    pddl::ActionContext context{m_b, m_type_predicates, m_ast.action_costs || m_ast.total_cost};
    for (std::size_t i = 0; i < ids.size(); ++i) {
      if (!ids[i].valid()) continue;
      Schema schema = d().schema(ids[i]);
      pddl::resolve_action(m_ast.actions[i], schema, context);
      m_b.set_schema(ids[i], std::move(schema));
    }
    for (const auto& dv : m_ast.derived) derived(dv, context);
    declaration_pragmas();
    if (diags().has_errors()) return std::move(diags());
    return std::move(m_b).build();
  }

 private:
  Diagnostics& diags() { return m_b.diagnostics(); }
  const Domain& d() const { return m_b.partial(); }
  SourceRange range(std::uint32_t b, std::uint32_t e) const { return {m_file, b, e}; }
  SourceRange word_range(const Pragma& pr, std::size_t k) const {
    return range(pr.word_ranges[k].first, pr.word_ranges[k].second);
  }
  TypeId resolve_type(const TypeRef& t) { return pddl::resolve_type(d(), t, diags()); }

  // `(:derived (p ?x ...) body)`: the body resolved as a precondition over the head's variables.
  void derived(const pddl::Derived& dv, const pddl::ActionContext& context) {
    pddl::report(dv.action.name_findings, diags());
    if (!dv.action.named) return;
    const Name& head = dv.action.name;
    const domain::PredicateId p = d().find_predicate(head.text);
    if (!p.valid()) {
      auto& diag = diags().error(
          "E204", fmt::format("unknown predicate '{}' (a derived predicate is declared in :predicates)", head.text),
          head.range);
      note_did_you_mean(diag, head.text, d().predicate_names());
      return;
    }
    Schema s;
    s.name = head.text;
    pddl::resolve_action(dv.action, s, context);
    const auto& declared = d().predicate(p).params;
    if (s.params.size() != declared.size()) {
      diags().error("E205",
                    fmt::format("derived predicate '{}' takes {} argument(s), its :derived head has {}", head.text,
                                declared.size(), s.params.size()),
                    head.range);
      return;
    }
    domain::Axiom a{p, std::move(s.params), declared.size(), std::move(s.precondition)};
    pddl::lift_existentials(a.params, a.body);
    m_b.add_axiom(std::move(a), dv.range);
  }

  TypeId pragma_type(const Pragma& pr, std::size_t k) {
    TypeId t = d().find_type(pr.words[k]);
    if (!t.valid()) {
      auto& diag =
          diags().error("E203", fmt::format("unknown type '{}' in a t2r comment", pr.words[k]), word_range(pr, k));
      note_did_you_mean(diag, pr.words[k], d().type_names());
    }
    return t;
  }

  TypeId mention_type(const Name& n) {
    TypeId t = m_b.find_type(n.text);
    if (t.valid()) return t;
    return m_b.add_type(n.text, n.range);
  }

  // A type declared twice (`area - object` and later `area - surface`, as IPC's storage does; Fast Downward and VAL
  // read it) belongs to every parent it is given, `object` only when it has no other (W153).
  void types(const TypedList& sec) {
    pddl::report(sec.findings, diags());
    std::vector<const TypedName*> declared;  // the first declaration of each type, in order
    std::map<std::string, std::vector<const TypedName*>> all;
    for (const auto& tn : sec.names) {
      const Name& n = tn.name;
      const TypeRef& t = tn.type;
      if (is_word(n, "object")) {
        if (t.kind != TypeRef::Kind::Object && !(t.kind == TypeRef::Kind::Named && is_word(t.name, "object")))
          diags().error("E153", "'object' is the root type and has no parent", n.range);
        continue;
      }
      auto& decls = all[to_lower(n.text)];
      if (decls.empty()) {
        declared.push_back(&tn);
      } else {
        diags()
            .warning("W153", fmt::format("type '{}' is declared again; it belongs to each parent it is given", n.text),
                     n.range)
            .note("first declared here", decls.front()->name.range);
      }
      decls.push_back(&tn);
    }
    for (const TypedName* first : declared) {
      const auto& decls = all[to_lower(first->name.text)];
      auto to_object = [](const TypeRef& t) {
        return t.kind == TypeRef::Kind::Object || (t.kind == TypeRef::Kind::Named && is_word(t.name, "object"));
      };
      const bool only_object =
          std::all_of(decls.begin(), decls.end(), [&](const TypedName* d) { return to_object(d->type); });
      TypeId child = mention_type(first->name);
      for (const TypedName* d : decls) {
        const TypeRef& t = d->type;
        if (t.kind == TypeRef::Kind::Either || t.kind == TypeRef::Kind::Malformed) continue;  // reported
        if (to_object(t)) {
          if (only_object)
            m_b.add_parent(child, Domain::object_type(),
                           t.kind == TypeRef::Kind::Object ? d->name.range : t.name.range);
        } else {
          m_b.add_parent(child, mention_type(t.name), t.name.range);
        }
      }
    }
  }

  void also_pragmas() {
    for (const Pragma& pr : m_ast.pragmas) {
      if (pr.key != "also") continue;
      if (pr.words.size() != 2) {
        diags().warning("W151", "ignored 't2r:also' comment: expected 't2r:also MEMBER GROUP'",
                        range(pr.begin, pr.end));
        continue;
      }
      TypeId m = pragma_type(pr, 0), g = pragma_type(pr, 1);
      if (m.valid() && g.valid()) m_b.add_parent(m, g, word_range(pr, 1));
    }
  }

  // Every `(either a b)` outside :types becomes a group with members a and b.
  void either_types() {
    for (const auto& e : m_ast.eithers) {
      if (m_b.find_type(e.name).valid()) continue;
      std::vector<TypeId> members;
      bool ok = true;
      for (const auto& m : e.members) {
        if (!m) {
          ok = false;
          continue;
        }
        TypeId id = is_word(*m, "object") ? Domain::object_type() : m_b.find_type(m->text);
        if (!id.valid()) {
          auto& diag = diags().error("E203", fmt::format("unknown type '{}'", m->text), m->range);
          note_did_you_mean(diag, m->text, d().type_names());
          ok = false;
        }
        members.push_back(id);
      }
      if (!ok) continue;
      TypeId g = m_b.add_type(e.name, e.range);
      for (TypeId m : members) m_b.add_parent(m, g, e.range);
    }
  }

  void constants(const TypedList& sec) {
    pddl::report(sec.findings, diags());
    for (const auto& tn : sec.names) {
      TypeId t = resolve_type(tn.type);
      if (t.valid()) m_b.add_constant(tn.name.text, t, tn.name.range);
    }
  }

  void type_predicate_pragmas() {
    for (const Pragma& pr : m_ast.pragmas) {
      if (pr.key == "type-predicate") {
        if (pr.words.size() != 2) {
          diags().warning("W151", "ignored 't2r:type-predicate' comment: expected 't2r:type-predicate PREDICATE GROUP'",
                          range(pr.begin, pr.end));
          continue;
        }
        TypeId g = pragma_type(pr, 1);
        if (g.valid()) m_type_predicates[to_lower(pr.words[0])] = g;
      } else if (pr.key == "signature") {
        if (pr.words.empty()) continue;
        std::vector<TypeId> ts;
        bool ok = true;
        for (std::size_t k = 1; k < pr.words.size(); ++k) {
          TypeId t = pragma_type(pr, k);
          ok = ok && t.valid();
          ts.push_back(t);
        }
        if (ok) m_signatures[to_lower(pr.words[0])] = {ts, range(pr.begin, pr.end)};
      } else if (pr.key != "also" && pr.key != "declare") {
        diags().warning("W151", fmt::format("ignored unknown t2r comment 't2r:{}'", pr.key), range(pr.begin, pr.end));
      }
    }
  }

  std::vector<Parameter> parameters(const TypedList& list) {
    pddl::report(list.findings, diags());
    std::vector<Parameter> out;
    for (const auto& tn : list.names) out.push_back(Parameter{tn.name.text.substr(1), resolve_type(tn.type)});
    return out;
  }
  static bool all_typed(const std::vector<Parameter>& ps) {
    return std::all_of(ps.begin(), ps.end(), [](const Parameter& x) { return x.type.valid(); });
  }

  void predicate(const pddl::PredicateDecl& p) {
    pddl::report(p.findings, diags());
    if (!p.ok) return;
    const Name& name = p.name;
    domain::Predicate pred{name.text, parameters(p.params)};
    if (m_type_predicates.count(to_lower(name.text))) {
      if (pred.params.size() != 1)
        diags().error("E205", fmt::format("type predicate '{}' must take one argument", name.text), p.range);
      return;
    }
    if (!all_typed(pred.params)) return;
    auto sig = m_signatures.find(to_lower(name.text));
    if (sig != m_signatures.end()) {
      if (sig->second.first.size() != pred.params.size()) {
        diags().error("E205",
                      fmt::format("t2r:signature of '{}' has {} type(s), the predicate {}", name.text,
                                  sig->second.first.size(), pred.params.size()),
                      sig->second.second);
      } else {
        for (std::size_t k = 0; k < pred.params.size(); ++k) pred.params[k].type = sig->second.first[k];
      }
    }
    m_b.add_predicate(std::move(pred), name.range);
  }

  // Any function but total-cost may only be read by action costs; cost() reports one an action changes.
  void function(const pddl::FunctionDecl& f) {
    pddl::report(f.findings, diags());
    if (!f.ok) return;
    domain::Function fn{f.name.text, parameters(f.params)};
    if (!all_typed(fn.params)) return;
    if (is_word(f.name, "total-cost")) {
      diags().error("E201", fmt::format("duplicate function '{}'", f.name.text), f.name.range);
      return;
    }
    m_b.add_function(std::move(fn), f.name.range);
  }

  // Reserves the schema's id so that operation declarations and duplicates can be checked before bodies are read.
  SchemaId declare_action(const pddl::Action& a) {
    pddl::report(a.name_findings, diags());
    if (!a.named) return SchemaId::none();
    return m_b.add_schema(Schema{a.name.text, {}, {}, {}, 1}, a.name.range);
  }

  void declaration_pragmas() {
    for (const Pragma& pr : m_ast.pragmas) {
      if (pr.key != "declare") continue;
      if (pr.words.size() < 2) {
        diags().warning("W151", "ignored 't2r:declare' comment: expected 't2r:declare GROUP OPERATION...'",
                        range(pr.begin, pr.end));
        continue;
      }
      TypeId g = pragma_type(pr, 0);
      domain::OperationDeclaration decl{g, {}};
      bool ok = g.valid();
      for (std::size_t k = 1; k < pr.words.size(); ++k) {
        SchemaId s = d().find_schema(pr.words[k]);
        if (!s.valid()) {
          auto& diag =
              diags().error("E208", fmt::format("operation declaration names an unknown operation '{}'", pr.words[k]),
                            word_range(pr, k));
          note_did_you_mean(diag, pr.words[k], d().schema_names());
          ok = false;
          continue;
        }
        decl.operations.push_back(s);
      }
      if (ok) m_b.add_declaration(std::move(decl), range(pr.begin, pr.end));
    }
  }

  const pddl::DomainAst& m_ast;
  SourceFilePtr m_file;
  DomainBuilder m_b;
  pddl::TypePredicates m_type_predicates;  // from t2r:type-predicate comments
  std::unordered_map<std::string, std::pair<std::vector<TypeId>, SourceRange>> m_signatures;  // t2r:signature
};

}  // namespace

Expected<DomainPtr> parse_pddl_domain(SourceFilePtr file) {
  Diagnostics ds;
  auto ast = pddl::read_domain(file, ds);
  if (!ast) return ds;
  return DomainResolver(*ast, file, std::move(ds)).run();
}

}  // namespace t2r::translators
