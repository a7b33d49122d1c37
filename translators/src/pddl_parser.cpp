#include <algorithm>
#include <cctype>
#include <charconv>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <fmt/format.h>

#include "pddl_sexpr.hpp"
#include "t2r/domain/names.hpp"
#include "t2r/translators/pddl.hpp"

namespace t2r::translators {

using domain::Constant;
using domain::Diagnostic;
using domain::Diagnostics;
using domain::Domain;
using domain::DomainBuilder;
using domain::DomainPtr;
using domain::Effect;
using domain::Expected;
using domain::Function;
using domain::FunctionId;
using domain::FunctionValue;
using domain::Literal;
using domain::ObjectId;
using domain::Parameter;
using domain::Predicate;
using domain::PredicateId;
using domain::Schema;
using domain::SchemaId;
using domain::SourceFilePtr;
using domain::SourceRange;
using domain::TaskBuilder;
using domain::TaskPtr;
using domain::Term;
using domain::to_lower;
using domain::TypeId;
using pddl::Pragma;
using pddl::SExpr;

namespace {

std::string describe(const SExpr& e) {
  if (e.is_atom()) return fmt::format("'{}'", e.atom);
  if (e.items.empty()) return "'()'";
  if (e.items[0].is_atom()) return fmt::format("'({} ...)'", e.items[0].atom);
  return "a nested list";
}

bool same_vars(const std::vector<Parameter>& a, const std::vector<Parameter>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](const Parameter& x, const Parameter& y) { return x.name == y.name && x.type == y.type; });
}

bool has_syntax_errors(const Diagnostics& ds) {
  return std::any_of(ds.begin(), ds.end(),
                     [](const Diagnostic& d) { return d.code == "E151" || d.code == "E152" || d.code == "E550"; });
}

const std::vector<std::string> supported_requirements = {
    ":strips", ":typing", ":negative-preconditions", ":equality", ":conditional-effects", ":action-costs", ":adl"};
const std::vector<std::string> unsupported_requirements = {":disjunctive-preconditions",
                                                           ":existential-preconditions",
                                                           ":universal-preconditions",
                                                           ":quantified-preconditions",
                                                           ":fluents",
                                                           ":numeric-fluents",
                                                           ":object-fluents",
                                                           ":durative-actions",
                                                           ":duration-inequalities",
                                                           ":continuous-effects",
                                                           ":derived-predicates",
                                                           ":timed-initial-literals",
                                                           ":preferences",
                                                           ":constraints"};

struct TypedName {
  const SExpr* name = nullptr;
  const SExpr* type = nullptr;  // null: `object`
};

// What both readers share: the file, the diagnostics and the PDDL conventions for typed lists and terms.
class Reader {
 public:
  Reader(SourceFilePtr file, Diagnostics& ds) : m_file(std::move(file)), m_ds(ds) {}

  SourceRange range(const SExpr& e) const { return {m_file, e.begin, e.end}; }
  SourceRange range(std::uint32_t b, std::uint32_t e) const { return {m_file, b, e}; }
  Diagnostic& error(const char* code, std::string message, const SExpr& e) {
    return m_ds.error(code, std::move(message), range(e));
  }
  Diagnostic& error(const char* code, std::string message, SourceRange r) {
    return m_ds.error(code, std::move(message), std::move(r));
  }
  void hint(Diagnostic& d, std::string_view name, const std::vector<std::string>& candidates) {
    std::string h = domain::did_you_mean(domain::suggest(name, candidates));
    if (!h.empty()) d.note(h);
  }

  // `a b - t c - (either u v) d`: names with their types; untyped names are `object`.
  std::vector<TypedName> typed_list(const std::vector<SExpr>& items, std::size_t from, bool variables,
                                    bool allow_either) {
    std::vector<TypedName> out;
    std::size_t pending = 0;  // names of out waiting for a type
    for (std::size_t i = from; i < items.size(); ++i) {
      const SExpr& e = items[i];
      if (e.is("-")) {
        if (i + 1 >= items.size()) {
          error("E153", "expected a type after '-'", e);
          break;
        }
        const SExpr& t = items[++i];
        if (pending == 0) error("E153", "'-' must follow the names it gives a type to", e);
        if (t.is_list) {
          if (!t.head_is("either")) {
            error("E153", fmt::format("expected a type name after '-', found {}", describe(t)), t);
          } else if (!allow_either) {
            error("E155", "'either' is not supported in :types (a type's parents are written one by one)", t);
          } else {
            for (std::size_t k = 1; k < t.items.size(); ++k) {
              if (t.items[k].is_list) error("E153", "expected a type name inside 'either'", t.items[k]);
            }
            if (t.items.size() < 2) error("E153", "'either' needs at least one type", t);
          }
        }
        for (std::size_t k = out.size() - pending; k < out.size(); ++k) out[k].type = &t;
        pending = 0;
        continue;
      }
      if (e.is_list) {
        error("E153", fmt::format("expected a {}, found {}", variables ? "variable such as '?x'" : "name", describe(e)),
              e);
        continue;
      }
      bool var = !e.atom.empty() && e.atom[0] == '?';
      if (variables && !var) {
        error("E153", fmt::format("expected a variable such as '?{}', found '{}'", e.atom, e.atom), e);
        continue;
      }
      if (!variables && var) {
        error("E153", fmt::format("expected a name, found the variable '{}'", e.atom), e);
        continue;
      }
      if (var && e.atom.size() == 1) {
        error("E153", "a variable needs a name after '?'", e);
        continue;
      }
      out.push_back({&e, nullptr});
      ++pending;
    }
    return out;
  }

  // The type a type expression denotes in `d` (either-types were added as groups beforehand).
  TypeId resolve_type(const Domain& d, const SExpr* t) {
    if (!t) return Domain::object_type();
    if (t->is_list) {
      if (!t->head_is("either") || t->items.size() < 2) return TypeId::none();
      TypeId id = d.find_type(either_name(*t));
      return id;
    }
    TypeId id = d.find_type(t->atom);
    if (!id.valid()) {
      auto& diag = error("E203", fmt::format("unknown type '{}'", t->atom), *t);
      hint(diag, t->atom, d.type_names());
    }
    return id;
  }

  // The group that stands for `(either a b)`: named after its members in the order written, lower case.
  static std::string either_name(const SExpr& t) {
    if (t.items.size() == 2 && t.items[1].is_atom()) return t.items[1].atom;
    std::string n = "either";
    for (std::size_t k = 1; k < t.items.size(); ++k) {
      if (t.items[k].is_atom()) {
        n += '-';
        n += to_lower(t.items[k].atom);
      }
    }
    return n;
  }

  // Requirements: unknown ones are errors (E154), known ones outside our fragment too (E155).
  void requirements(const SExpr& sec) {
    for (std::size_t i = 1; i < sec.items.size(); ++i) {
      const SExpr& r = sec.items[i];
      if (r.is_list) {
        error("E153", fmt::format("expected a requirement such as ':strips', found {}", describe(r)), r);
        continue;
      }
      std::string low = to_lower(r.atom);
      if (std::find(supported_requirements.begin(), supported_requirements.end(), low) !=
          supported_requirements.end()) {
        if (low == ":action-costs") m_action_costs = true;
        continue;
      }
      if (std::find(unsupported_requirements.begin(), unsupported_requirements.end(), low) !=
          unsupported_requirements.end()) {
        error("E155",
              fmt::format("requirement '{}' is not supported (supported: {})", r.atom,
                          fmt::join(supported_requirements, " ")),
              r);
        continue;
      }
      auto& d = error("E154", fmt::format("unknown requirement '{}'", r.atom), r);
      std::vector<std::string> all = supported_requirements;
      all.insert(all.end(), unsupported_requirements.begin(), unsupported_requirements.end());
      hint(d, r.atom, all);
    }
  }

  // `(name NAME)` as the second item of `(define ...)`.
  const SExpr* header(const SExpr& def, const char* kind, const char* other) {
    if (def.items.size() < 2 || !def.items[1].is_list || def.items[1].items.empty()) {
      error("E153", fmt::format("expected '({} NAME)' after 'define'", kind),
            def.items.size() >= 2 ? def.items[1] : def);
      return nullptr;
    }
    const SExpr& h = def.items[1];
    if (h.head_is(other)) {
      error("E153", fmt::format("this is a {} file, but a {} was expected", other, kind), h);
      return nullptr;
    }
    if (!h.head_is(kind) || h.items.size() != 2 || h.items[1].is_list) {
      error("E153", fmt::format("expected '({} NAME)' after 'define', found {}", kind, describe(h)), h);
      return nullptr;
    }
    return &h.items[1];
  }

  // A problem given as the domain (or the other way round): its sections would only repeat that as more errors.
  static bool other_kind(const SExpr& def, const char* other) {
    return def.items.size() >= 2 && def.items[1].is_list && def.items[1].head_is(other);
  }

  const SExpr* define(const pddl::Parsed& p, const char* kind) {
    if (p.top.empty()) {
      error("E153", fmt::format("expected '(define ({} NAME) ...)', but the file has no PDDL", kind), range(0, 0));
      return nullptr;
    }
    const SExpr& def = p.top[0];
    if (!def.head_is("define")) {
      error("E153", fmt::format("expected '(define ({} NAME) ...)', found {}", kind, describe(def)), def);
      return nullptr;
    }
    if (p.top.size() > 1)
      error("E153", fmt::format("unexpected {} after the end of the definition", describe(p.top[1])), p.top[1]);
    return &def;
  }

  bool action_costs() const { return m_action_costs; }

 protected:
  SourceFilePtr m_file;
  Diagnostics& m_ds;
  bool m_action_costs = false;
};

// Variables in scope: the schema's parameters, then the variables of the enclosing foralls.
struct Scope {
  std::vector<Parameter> vars;
  std::vector<std::uint32_t> var_begin;  // position of each declaration

  std::optional<std::uint32_t> find(std::string_view name) const {
    for (std::size_t i = vars.size(); i-- > 0;) {
      if (to_lower(vars[i].name) == to_lower(name)) return static_cast<std::uint32_t>(i);
    }
    return std::nullopt;
  }
};

class DomainReader : public Reader {
 public:
  using Reader::Reader;

  Expected<DomainPtr> run() {
    pddl::Parsed p = pddl::parse_sexpr(m_file, m_ds);
    if (has_syntax_errors(m_ds)) return std::move(m_ds);
    const SExpr* def = define(p, "domain");
    if (!def) return std::move(m_ds);
    const SExpr* name = header(*def, "domain", "problem");
    if (other_kind(*def, "problem")) return std::move(m_ds);
    m_name = name ? name->atom : std::string("unnamed");
    m_pragmas = std::move(p.pragmas);

    std::vector<const SExpr*> types, constants, predicates, functions, actions;
    for (std::size_t i = 2; i < def->items.size(); ++i) {
      const SExpr& sec = def->items[i];
      if (!sec.is_list || sec.items.empty() || sec.items[0].is_list) {
        error("E153", fmt::format("expected a section such as '(:predicates ...)', found {}", describe(sec)), sec);
      } else if (sec.head_is(":requirements")) {
        requirements(sec);
      } else if (sec.head_is(":types")) {
        types.push_back(&sec);
      } else if (sec.head_is(":constants")) {
        constants.push_back(&sec);
      } else if (sec.head_is(":predicates")) {
        predicates.push_back(&sec);
      } else if (sec.head_is(":functions")) {
        functions.push_back(&sec);
      } else if (sec.head_is(":action")) {
        actions.push_back(&sec);
      } else if (sec.head_is(":durative-action") || sec.head_is(":derived") || sec.head_is(":process") ||
                 sec.head_is(":event") || sec.head_is(":constraints")) {
        error("E155", fmt::format("'{}' is not supported (only :action)", sec.items[0].atom), sec.items[0]);
      } else {
        auto& d = error("E153", fmt::format("unknown domain section '{}'", sec.items[0].atom), sec.items[0]);
        hint(d, sec.items[0].atom, {":requirements", ":types", ":constants", ":predicates", ":functions", ":action"});
      }
    }

    // Phase 1: the types alone, so that the closure is known when literals are checked with precise positions.
    DomainBuilder tb(m_name, m_file);
    for (const SExpr* sec : types) read_types(tb, *sec);
    for (const Pragma& pr : m_pragmas) {
      if (pr.key != "also") continue;
      if (pr.words.size() != 2) {
        m_ds.warning("W151", "ignored 't2r:also' comment: expected 't2r:also MEMBER GROUP'", range(pr.begin, pr.end));
        continue;
      }
      TypeId m = pragma_type(tb.partial(), pr, 0), g = pragma_type(tb.partial(), pr, 1);
      if (m.valid() && g.valid()) tb.add_parent(m, g, range(pr.word_ranges[1].first, pr.word_ranges[1].second));
    }
    add_either_types(tb, *def);
    auto built = std::move(tb).build();
    m_ds.append(built.diagnostics());
    if (!built) return std::move(m_ds);
    m_types = built.value();
    const Domain& td = *m_types;

    for (const SExpr* sec : constants) read_constants(*sec);
    read_type_predicate_pragmas();
    for (const SExpr* sec : predicates) read_predicates(*sec);
    for (const SExpr* sec : functions) read_functions(*sec);
    for (const SExpr* a : actions) declare_action(*a);
    for (std::size_t i = 0; i < actions.size(); ++i) {
      if (m_schema_slot[i] >= 0) read_action(*actions[i], static_cast<std::size_t>(m_schema_slot[i]));
    }
    read_declarations();
    if (m_ds.has_errors()) return std::move(m_ds);

    // Phase 2: the whole domain, in the same order, so ids agree with the ones used above.
    DomainBuilder b(m_name, m_file);
    for (std::size_t t = 1; t < td.types().size(); ++t) b.add_type(td.types()[t].name, td.locations().types[t]);
    for (std::size_t t = 1; t < td.types().size(); ++t) {
      for (TypeId parent : td.types()[t].parents) b.add_parent(TypeId{static_cast<std::uint32_t>(t)}, parent);
    }
    for (std::size_t i = 0; i < m_constants.size(); ++i)
      b.add_constant(m_constants[i].name, m_constants[i].type, m_constant_ranges[i]);
    for (std::size_t i = 0; i < m_predicates.size(); ++i) b.add_predicate(m_predicates[i], m_predicate_ranges[i]);
    for (std::size_t i = 0; i < m_functions.size(); ++i) b.add_function(m_functions[i], m_function_ranges[i]);
    for (std::size_t i = 0; i < m_schemas.size(); ++i) b.add_schema(m_schemas[i], m_schema_ranges[i]);
    for (std::size_t i = 0; i < m_declarations.size(); ++i)
      b.add_declaration(m_declarations[i], m_declaration_ranges[i]);
    Diagnostics warnings = m_ds;
    auto result = std::move(b).build();
    if (!result) {
      warnings.append(result.diagnostics());
      return warnings;
    }
    DomainPtr d = result.value();
    warnings.append(result.diagnostics());
    return Expected<DomainPtr>(std::move(d), std::move(warnings));
  }

 private:
  TypeId pragma_type(const Domain& d, const Pragma& pr, std::size_t k) {
    TypeId t = d.find_type(pr.words[k]);
    if (!t.valid()) {
      auto& diag = error("E203", fmt::format("unknown type '{}' in a t2r comment", pr.words[k]),
                         range(pr.word_ranges[k].first, pr.word_ranges[k].second));
      hint(diag, pr.words[k], d.type_names());
    }
    return t;
  }

  TypeId mention_type(DomainBuilder& b, const SExpr& e) {
    TypeId t = b.find_type(e.atom);
    if (t.valid()) return t;
    return b.add_type(e.atom, range(e));
  }

  void read_types(DomainBuilder& b, const SExpr& sec) {
    for (const TypedName& tn : typed_list(sec.items, 1, false, false)) {
      const SExpr& n = *tn.name;
      if (n.is("object")) {
        if (tn.type && !tn.type->is("object")) error("E153", "'object' is the root type and has no parent", n);
        continue;
      }
      if (m_declared_types.count(to_lower(n.atom))) {
        error("E201", fmt::format("duplicate type '{}'", n.atom), n)
            .note("first declared here", m_declared_types[to_lower(n.atom)]);
        continue;
      }
      m_declared_types[to_lower(n.atom)] = range(n);
      TypeId child = mention_type(b, n);
      if (tn.type && tn.type->is_list) continue;  // either, reported
      TypeId parent =
          tn.type ? (tn.type->is("object") ? Domain::object_type() : mention_type(b, *tn.type)) : Domain::object_type();
      b.add_parent(child, parent, tn.type ? range(*tn.type) : range(n));
    }
  }

  // Every `(either a b)` outside :types becomes a group with members a and b.
  void add_either_types(DomainBuilder& b, const SExpr& def) {
    std::vector<const SExpr*> stack{&def};
    while (!stack.empty()) {
      const SExpr* e = stack.back();
      stack.pop_back();
      if (!e->is_list || e->head_is(":types")) continue;
      if (e->head_is("either") && e->items.size() > 2) {
        std::string name = either_name(*e);
        if (b.find_type(name).valid()) continue;
        std::vector<TypeId> members;
        bool ok = true;
        for (std::size_t k = 1; k < e->items.size(); ++k) {
          if (!e->items[k].is_atom()) {
            ok = false;
            continue;
          }
          TypeId m = e->items[k].is("object") ? Domain::object_type() : b.find_type(e->items[k].atom);
          if (!m.valid()) {
            auto& diag = error("E203", fmt::format("unknown type '{}'", e->items[k].atom), e->items[k]);
            hint(diag, e->items[k].atom, b.partial().type_names());
            ok = false;
          }
          members.push_back(m);
        }
        if (!ok) continue;
        TypeId g = b.add_type(name, range(*e));
        for (TypeId m : members) b.add_parent(m, g, range(*e));
        continue;
      }
      for (const SExpr& c : e->items) stack.push_back(&c);
    }
  }

  void read_constants(const SExpr& sec) {
    for (const TypedName& tn : typed_list(sec.items, 1, false, true)) {
      TypeId t = resolve_type(*m_types, tn.type);
      if (!t.valid()) continue;
      ObjectId id{static_cast<std::uint32_t>(m_constants.size())};
      if (!m_constant_names.insert(tn.name->atom, id)) {
        error("E201", fmt::format("duplicate constant '{}'", tn.name->atom), *tn.name)
            .note("first declared here", m_constant_ranges[m_constant_names.find(tn.name->atom).index()]);
        continue;
      }
      m_constants.push_back(Constant{tn.name->atom, t});
      m_constant_ranges.push_back(range(*tn.name));
    }
  }

  void read_type_predicate_pragmas() {
    for (const Pragma& pr : m_pragmas) {
      if (pr.key == "type-predicate") {
        if (pr.words.size() != 2) {
          m_ds.warning("W151", "ignored 't2r:type-predicate' comment: expected 't2r:type-predicate PREDICATE GROUP'",
                       range(pr.begin, pr.end));
          continue;
        }
        TypeId g = pragma_type(*m_types, pr, 1);
        if (g.valid()) m_type_predicates[to_lower(pr.words[0])] = g;
      } else if (pr.key == "signature") {
        if (pr.words.empty()) continue;
        std::vector<TypeId> ts;
        bool ok = true;
        for (std::size_t k = 1; k < pr.words.size(); ++k) {
          TypeId t = pragma_type(*m_types, pr, k);
          ok = ok && t.valid();
          ts.push_back(t);
        }
        if (ok) m_signatures[to_lower(pr.words[0])] = {ts, range(pr.begin, pr.end)};
      } else if (pr.key != "also" && pr.key != "declare") {
        m_ds.warning("W151", fmt::format("ignored unknown t2r comment 't2r:{}'", pr.key), range(pr.begin, pr.end));
      }
    }
  }

  void read_predicates(const SExpr& sec) {
    for (std::size_t i = 1; i < sec.items.size(); ++i) {
      const SExpr& p = sec.items[i];
      if (!p.is_list || p.items.empty() || p.items[0].is_list || p.items[0].atom[0] == '?') {
        error("E153", fmt::format("expected a predicate such as '(at ?x - ball ?r - room)', found {}", describe(p)), p);
        continue;
      }
      const SExpr& name = p.items[0];
      Predicate pred{name.atom, {}};
      for (const TypedName& tn : typed_list(p.items, 1, true, true)) {
        pred.params.push_back(Parameter{tn.name->atom.substr(1), resolve_type(*m_types, tn.type)});
      }
      if (m_type_predicates.count(to_lower(name.atom))) {
        if (pred.params.size() != 1)
          error("E205", fmt::format("type predicate '{}' must take one argument", name.atom), p);
        continue;
      }
      if (std::any_of(pred.params.begin(), pred.params.end(), [](const Parameter& x) { return !x.type.valid(); }))
        continue;
      auto sig = m_signatures.find(to_lower(name.atom));
      if (sig != m_signatures.end()) {
        if (sig->second.first.size() != pred.params.size()) {
          error("E205",
                fmt::format("t2r:signature of '{}' has {} type(s), the predicate {}", name.atom,
                            sig->second.first.size(), pred.params.size()),
                sig->second.second);
        } else {
          for (std::size_t k = 0; k < pred.params.size(); ++k) pred.params[k].type = sig->second.first[k];
        }
      }
      PredicateId id{static_cast<std::uint32_t>(m_predicates.size())};
      if (!m_predicate_names.insert(name.atom, id)) {
        error("E201", fmt::format("duplicate predicate '{}'", name.atom), name)
            .note("first declared here", m_predicate_ranges[m_predicate_names.find(name.atom).index()]);
        continue;
      }
      m_predicates.push_back(std::move(pred));
      m_predicate_ranges.push_back(range(name));
    }
  }

  void read_functions(const SExpr& sec) {
    for (std::size_t i = 1; i < sec.items.size(); ++i) {
      const SExpr& f = sec.items[i];
      if (f.is("-")) {
        if (i + 1 < sec.items.size() && sec.items[i + 1].is("number")) {
          ++i;
          continue;
        }
        error("E155", "only functions of type 'number' are supported", f);
        continue;
      }
      if (f.head_is("total-cost") && f.items.size() == 1) {
        m_total_cost = true;
        continue;
      }
      if (!f.is_list || f.items.empty() || f.items[0].is_list || f.items[0].atom[0] == '?') {
        error("E153", fmt::format("expected a function such as '(road-length ?a ?b - place)', found {}", describe(f)),
              f);
        continue;
      }
      // Any other function may only be read by action costs; read_action reports one an action changes.
      const SExpr& name = f.items[0];
      Function fn{name.atom, {}};
      for (const TypedName& tn : typed_list(f.items, 1, true, true))
        fn.params.push_back(Parameter{tn.name->atom.substr(1), resolve_type(*m_types, tn.type)});
      if (std::any_of(fn.params.begin(), fn.params.end(), [](const Parameter& x) { return !x.type.valid(); })) continue;
      FunctionId id{static_cast<std::uint32_t>(m_functions.size())};
      if (name.is("total-cost") || !m_function_names.insert(name.atom, id)) {
        auto& d = error("E201", fmt::format("duplicate function '{}'", name.atom), name);
        if (!name.is("total-cost"))
          d.note("first declared here", m_function_ranges[m_function_names.find(name.atom).index()]);
        continue;
      }
      m_functions.push_back(std::move(fn));
      m_function_ranges.push_back(range(name));
    }
  }

  // Reserves the schema's id so that operation declarations and duplicates can be checked before bodies are read.
  void declare_action(const SExpr& a) {
    if (a.items.size() < 2 || a.items[1].is_list) {
      error("E153", "expected the action's name after ':action'", a.items.size() >= 2 ? a.items[1] : a.items[0]);
      m_schema_slot.push_back(-1);
      return;
    }
    const SExpr& name = a.items[1];
    SchemaId id{static_cast<std::uint32_t>(m_schemas.size())};
    if (!m_schema_names.insert(name.atom, id)) {
      error("E201", fmt::format("duplicate operation '{}'", name.atom), name)
          .note("first declared here", m_schema_ranges[m_schema_names.find(name.atom).index()]);
      m_schema_slot.push_back(-1);
      return;
    }
    m_schemas.push_back(Schema{name.atom, {}, {}, {}, 1});
    m_schema_ranges.push_back(range(name));
    m_schema_slot.push_back(static_cast<int>(id.value));
  }

  void read_action(const SExpr& a, std::size_t slot) {
    Schema& s = m_schemas[slot];
    const SExpr* params = nullptr;
    const SExpr* pre = nullptr;
    const SExpr* eff = nullptr;
    for (std::size_t i = 2; i < a.items.size(); i += 2) {
      const SExpr& key = a.items[i];
      if (i + 1 >= a.items.size()) {
        error("E153", fmt::format("expected a value after {}", describe(key)), key);
        break;
      }
      const SExpr& val = a.items[i + 1];
      if (key.is(":parameters")) {
        params = &val;
      } else if (key.is(":precondition")) {
        pre = &val;
      } else if (key.is(":effect")) {
        eff = &val;
      } else {
        auto& d = error("E153", fmt::format("unknown action part {}", describe(key)), key);
        if (key.is_atom()) hint(d, key.atom, {":parameters", ":precondition", ":effect"});
      }
    }
    Scope scope;
    if (params) {
      if (!params->is_list) {
        error("E153", fmt::format("expected a parameter list such as '(?x - ball)', found {}", describe(*params)),
              *params);
      } else {
        for (const TypedName& tn : typed_list(params->items, 0, true, true)) {
          TypeId t = resolve_type(*m_types, tn.type);
          if (!t.valid()) t = Domain::object_type();  // reported; keep going to find more errors
          if (scope.find(tn.name->atom.substr(1))) {
            error("E201", fmt::format("duplicate parameter '{}' of '{}'", tn.name->atom, s.name), *tn.name);
          }
          scope.vars.push_back(Parameter{tn.name->atom.substr(1), t});
          scope.var_begin.push_back(tn.name->begin);
        }
      }
    }
    if (pre) {
      retype_by_type_predicates(*pre, scope, 0);
      condition(*pre, scope, s.precondition.literals, "precondition", 0);
    }
    s.params = scope.vars;
    m_saw_cost = false;
    if (eff) {
      std::vector<Effect> effects;
      effect(*eff, scope, {}, {}, effects, s, true);
      s.effects = std::move(effects);
    }
    if (!m_saw_cost && (m_action_costs || m_total_cost)) s.cost = 0;  // PDDL: without an increase it costs nothing
  }

  // `(is-sliceable ?x)` written by write_pddl_domain for a group that the PDDL type tree cannot express: the
  // variable gets the group back as its type and the literal is dropped (see condition()).
  void retype_by_type_predicates(const SExpr& c, Scope& scope, std::size_t first_var) {
    if (m_type_predicates.empty()) return;
    if (c.head_is("and")) {
      for (std::size_t i = 1; i < c.items.size(); ++i) retype_by_type_predicates(c.items[i], scope, first_var);
      return;
    }
    if (!c.is_list || c.items.size() != 2 || !c.items[0].is_atom() || !c.items[1].is_atom()) return;
    auto it = m_type_predicates.find(to_lower(c.items[0].atom));
    if (it == m_type_predicates.end()) return;
    auto v = scope.find(c.items[1].atom.size() > 1 ? c.items[1].atom.substr(1) : std::string());
    if (c.items[1].atom[0] == '?' && v && *v >= first_var) scope.vars[*v].type = it->second;
  }

  bool compatible(TypeId have, TypeId want) const {
    const Domain& d = *m_types;
    if (d.is_subtype(have, want)) return true;
    for (TypeId c : d.categories()) {
      if (d.is_subtype(c, have) && !d.is_subtype(c, want)) return false;
    }
    return true;
  }

  std::optional<std::pair<Term, TypeId>> term(const SExpr& e, const Scope& scope) {
    if (e.is_list) {
      error("E153", fmt::format("expected a variable or constant, found {}", describe(e)), e);
      return std::nullopt;
    }
    if (e.atom[0] == '?') {
      auto v = scope.find(e.atom.substr(1));
      if (!v) {
        auto& d = error("E207", fmt::format("undefined variable '{}'", e.atom), e);
        std::vector<std::string> names;
        for (const auto& p : scope.vars) names.push_back(fmt::format("?{}", p.name));
        hint(d, e.atom, names);
        return std::nullopt;
      }
      return std::make_pair(Term::variable(*v), scope.vars[*v].type);
    }
    ObjectId c = m_constant_names.find(e.atom);
    if (!c.valid()) {
      auto& d = error("E207", fmt::format("unknown constant '{}' (a domain may only name its :constants)", e.atom), e);
      std::vector<std::string> names;
      for (const auto& k : m_constants) names.push_back(k.name);
      hint(d, e.atom, names);
      return std::nullopt;
    }
    return std::make_pair(Term::constant(c), m_constants[c.index()].type);
  }

  // `(p t...)`, `(= a b)` and their negations. Returns false when the literal was dropped or is wrong.
  bool literal(const SExpr& e, const Scope& scope, bool negated, Literal& out, const char* where, bool in_effect) {
    if (e.head_is("not")) {
      if (e.items.size() != 2 || !e.items[1].is_list) {
        error("E153", "'not' takes exactly one literal", e);
        return false;
      }
      return literal(e.items[1], scope, !negated, out, where, in_effect);
    }
    if (!e.is_list || e.items.empty() || e.items[0].is_list) {
      error("E153", fmt::format("expected a literal such as '(at ?b ?r)' in the {}, found {}", where, describe(e)), e);
      return false;
    }
    const SExpr& head = e.items[0];
    std::vector<std::pair<Term, TypeId>> args;
    bool ok = true;
    for (std::size_t i = 1; i < e.items.size(); ++i) {
      auto t = term(e.items[i], scope);
      if (!t) {
        ok = false;
        continue;
      }
      args.push_back(*t);
    }
    if (head.is("=")) {
      if (in_effect) {
        error("E209", "an effect cannot be an equality", e);
        return false;
      }
      if (e.items.size() != 3) {
        error("E205", fmt::format("'=' takes 2 arguments, {} given", e.items.size() - 1), e);
        return false;
      }
      if (!ok) return false;
      out = Literal{Literal::Kind::Equality, negated, PredicateId::none(), {args[0].first, args[1].first}};
      return true;
    }
    if (m_type_predicates.count(to_lower(head.atom))) return false;  // handled by retype_by_type_predicates
    PredicateId p = m_predicate_names.find(head.atom);
    if (!p.valid()) {
      auto& d = error("E204", fmt::format("unknown predicate '{}'", head.atom), head);
      std::vector<std::string> names;
      for (const auto& q : m_predicates) names.push_back(q.name);
      hint(d, head.atom, names);
      if (m_types->find_type(head.atom).valid())
        d.note(fmt::format("'{}' is a type; use a typed parameter instead of a type predicate", head.atom));
      return false;
    }
    const Predicate& pred = m_predicates[p.index()];
    if (pred.params.size() != e.items.size() - 1) {
      error("E205",
            fmt::format("predicate '{}' takes {} argument(s), {} given", pred.name, pred.params.size(),
                        e.items.size() - 1),
            e)
          .note("declared here", m_predicate_ranges[p.index()]);
      return false;
    }
    if (!ok) return false;
    for (std::size_t i = 0; i < args.size(); ++i) {
      if (!compatible(args[i].second, pred.params[i].type)) {
        error("E206",
              fmt::format("argument {} of '{}' must be {}, but '{}' is {}", i + 1, pred.name,
                          m_types->type(pred.params[i].type).name, e.items[i + 1].atom,
                          m_types->type(args[i].second).name),
              e.items[i + 1]);
        ok = false;
      }
    }
    if (!ok) return false;
    std::vector<Term> terms;
    for (const auto& a : args) terms.push_back(a.first);
    out = Literal{Literal::Kind::Atom, negated, p, std::move(terms)};
    return true;
  }

  // A conjunction of literals; anything else is outside the supported fragment.
  void condition(const SExpr& c, const Scope& scope, std::vector<Literal>& out, const char* where, int depth) {
    if (c.is_list && c.items.empty()) return;  // `()`: true
    if (c.head_is("and")) {
      for (std::size_t i = 1; i < c.items.size(); ++i) condition(c.items[i], scope, out, where, depth + 1);
      return;
    }
    for (const char* k : {"or", "imply", "exists", "forall", "when"}) {
      if (c.head_is(k)) {
        error("E155",
              fmt::format("'{}' in a {} is not supported: conditions are conjunctions of literals", c.items[0].atom,
                          where),
              c.items[0]);
        return;
      }
    }
    if (c.head_is("not") && c.items.size() == 2 && c.items[1].is_list &&
        (c.items[1].head_is("and") || c.items[1].head_is("or") || c.items[1].head_is("forall") ||
         c.items[1].head_is("exists") || c.items[1].head_is("imply"))) {
      error("E155", fmt::format("a negated '{}' in a {} is not supported", c.items[1].items[0].atom, where), c);
      return;
    }
    Literal l;
    if (literal(c, scope, false, l, where, false)) out.push_back(std::move(l));
  }

  // Flattens an effect into the model's Effects: consecutive plain literals share one unconditional Effect; each
  // `when` (under its foralls) is an Effect of its own.
  void effect(const SExpr& e, Scope& scope, std::vector<Parameter> forall, std::vector<Literal> when,
              std::vector<Effect>& out, Schema& s, bool top) {
    if (e.is_list && e.items.empty()) return;
    if (e.head_is("and")) {
      for (std::size_t i = 1; i < e.items.size(); ++i) effect(e.items[i], scope, forall, when, out, s, top);
      return;
    }
    if (e.head_is("forall")) {
      if (e.items.size() != 3 || !e.items[1].is_list) {
        error("E153", "expected '(forall (?x - type ...) effect)'", e);
        return;
      }
      Scope inner = scope;
      std::vector<Parameter> vars = forall;
      for (const TypedName& tn : typed_list(e.items[1].items, 0, true, true)) {
        TypeId t = resolve_type(*m_types, tn.type);
        if (!t.valid()) t = Domain::object_type();
        inner.vars.push_back(Parameter{tn.name->atom.substr(1), t});
        inner.var_begin.push_back(tn.name->begin);
        vars.push_back(inner.vars.back());
      }
      std::size_t first = scope.vars.size();
      // Type predicates of the forall's own variables sit in its when-condition.
      if (e.items[2].head_is("when") && e.items[2].items.size() == 3)
        retype_by_type_predicates(e.items[2].items[1], inner, first);
      vars.assign(inner.vars.begin() + static_cast<std::ptrdiff_t>(s.params.size()), inner.vars.end());
      std::size_t saved = m_forall_start;
      m_forall_start = out.size();
      effect(e.items[2], inner, vars, when, out, s, false);
      m_forall_start = saved;
      return;
    }
    if (e.head_is("when")) {
      if (e.items.size() != 3) {
        error("E153", "expected '(when condition effect)'", e);
        return;
      }
      if (!when.empty()) {
        error("E155", "a 'when' inside a 'when' is not supported", e.items[0]);
        return;
      }
      std::vector<Literal> cond;
      condition(e.items[1], scope, cond, "effect condition", 0);
      Effect eff{forall, {cond}, {}};
      conditional_body(e.items[2], scope, eff.literals);
      out.push_back(std::move(eff));
      return;
    }
    if (e.head_is("increase")) {
      cost(e, scope, top && forall.empty(), s);
      return;
    }
    for (const char* k : {"or", "exists", "imply", "assign", "decrease", "scale-up", "scale-down"}) {
      if (e.head_is(k)) {
        error("E155", fmt::format("'{}' in an effect is not supported", e.items[0].atom), e.items[0]);
        return;
      }
    }
    Literal l;
    if (!literal(e, scope, false, l, "effect", true)) return;
    if (!forall.empty()) {
      // `(forall (?x) (and l1 l2))` without a condition: one Effect per forall.
      if (out.size() <= m_forall_start || !same_vars(out.back().forall, forall) || !out.back().when.empty())
        out.push_back(Effect{forall, {}, {}});
      out.back().literals.push_back(std::move(l));
      return;
    }
    if (out.empty() || out.back().conditional()) out.push_back(Effect{});
    out.back().literals.push_back(std::move(l));
  }

  void conditional_body(const SExpr& e, const Scope& scope, std::vector<Literal>& out) {
    if (e.is_list && e.items.empty()) return;
    if (e.head_is("and")) {
      for (std::size_t i = 1; i < e.items.size(); ++i) conditional_body(e.items[i], scope, out);
      return;
    }
    if (e.head_is("forall") || e.head_is("when")) {
      error("E155", fmt::format("'{}' inside a 'when' is not supported", e.items[0].atom), e.items[0]);
      return;
    }
    if (e.head_is("increase")) {
      error("E155", "conditional costs are not supported", e.items[0]);
      return;
    }
    Literal l;
    if (literal(e, scope, false, l, "effect", true)) out.push_back(std::move(l));
  }

  // `(increase (total-cost) N)` or `(increase (total-cost) (f t...))` with a function the task gives values.
  void cost(const SExpr& e, const Scope& scope, bool allowed, Schema& s) {
    if (e.items.size() != 3 || !e.items[1].head_is("total-cost") || e.items[1].items.size() != 1) {
      if (e.items.size() == 3 && e.items[1].is_list && !e.items[1].items.empty() && e.items[1].items[0].is_atom() &&
          m_function_names.find(e.items[1].items[0].atom).valid()) {
        error("E155",
              fmt::format("function '{}' is changed by an action; functions may only give action costs",
                          e.items[1].items[0].atom),
              e.items[1]);
        return;
      }
      error("E155", "only '(increase (total-cost) N)' or '(increase (total-cost) (f ?x ...))' is supported", e);
      return;
    }
    if (!allowed) {
      error("E155", "action costs inside 'forall' or 'when' are not supported", e);
      return;
    }
    if (!m_action_costs && !m_total_cost) {
      m_ds.warning("W152", "action cost without ':action-costs' or '(total-cost)' in :functions", range(e));
    }
    if (m_saw_cost) error("E153", "more than one '(increase (total-cost) ...)' in the action", e);
    m_saw_cost = true;
    const SExpr& n = e.items[2];
    if (n.is_list) {
      function_cost(n, scope, s);
      return;
    }
    std::uint32_t v = 0;
    auto [ptr, ec] = std::from_chars(n.atom.data(), n.atom.data() + n.atom.size(), v);
    if (ec != std::errc() || ptr != n.atom.data() + n.atom.size()) {
      error("E153", fmt::format("expected a non-negative integer cost, found '{}'", n.atom), n);
      return;
    }
    s.cost = v;
  }

  void function_cost(const SExpr& n, const Scope& scope, Schema& s) {
    if (n.items.empty() || n.items[0].is_list) {
      error("E153", fmt::format("expected a cost such as '(road-length ?a ?b)', found {}", describe(n)), n);
      return;
    }
    const SExpr& head = n.items[0];
    for (const char* op : {"+", "-", "*", "/"}) {
      if (head.is(op)) {
        error("E155", "only a number or one function such as '(road-length ?a ?b)' is supported as a cost", n);
        return;
      }
    }
    FunctionId f = m_function_names.find(head.atom);
    if (!f.valid()) {
      auto& d = error("E204", fmt::format("unknown function '{}'", head.atom), head);
      std::vector<std::string> names;
      for (const auto& g : m_functions) names.push_back(g.name);
      hint(d, head.atom, names);
      return;
    }
    const Function& fn = m_functions[f.index()];
    if (fn.params.size() != n.items.size() - 1) {
      error("E205",
            fmt::format("function '{}' takes {} argument(s), {} given", fn.name, fn.params.size(), n.items.size() - 1),
            n)
          .note("declared here", m_function_ranges[f.index()]);
      return;
    }
    std::vector<Term> args;
    for (std::size_t i = 1; i < n.items.size(); ++i) {
      auto t = term(n.items[i], scope);
      if (!t) return;
      if (!compatible(t->second, fn.params[i - 1].type)) {
        error("E206",
              fmt::format("argument {} of '{}' must be {}, but '{}' is {}", i, fn.name,
                          m_types->type(fn.params[i - 1].type).name, n.items[i].atom, m_types->type(t->second).name),
              n.items[i]);
        return;
      }
      args.push_back(t->first);
    }
    s.cost_function = f;
    s.cost_args = std::move(args);
  }

  void read_declarations() {
    for (const Pragma& pr : m_pragmas) {
      if (pr.key != "declare") continue;
      if (pr.words.size() < 2) {
        m_ds.warning("W151", "ignored 't2r:declare' comment: expected 't2r:declare GROUP OPERATION...'",
                     range(pr.begin, pr.end));
        continue;
      }
      TypeId g = pragma_type(*m_types, pr, 0);
      domain::OperationDeclaration decl{g, {}};
      bool ok = g.valid();
      for (std::size_t k = 1; k < pr.words.size(); ++k) {
        SchemaId s = m_schema_names.find(pr.words[k]);
        if (!s.valid()) {
          auto& d = error("E208", fmt::format("operation declaration names an unknown operation '{}'", pr.words[k]),
                          range(pr.word_ranges[k].first, pr.word_ranges[k].second));
          std::vector<std::string> names;
          for (const auto& sc : m_schemas) names.push_back(sc.name);
          hint(d, pr.words[k], names);
          ok = false;
          continue;
        }
        decl.operations.push_back(s);
      }
      if (!ok) continue;
      m_declarations.push_back(std::move(decl));
      m_declaration_ranges.push_back(range(pr.begin, pr.end));
    }
  }

  std::string m_name;
  std::vector<Pragma> m_pragmas;
  DomainPtr m_types;
  std::unordered_map<std::string, SourceRange> m_declared_types;
  std::unordered_map<std::string, TypeId> m_type_predicates;
  std::unordered_map<std::string, std::pair<std::vector<TypeId>, SourceRange>> m_signatures;
  std::vector<Constant> m_constants;
  std::vector<SourceRange> m_constant_ranges;
  domain::NameTable<ObjectId> m_constant_names;
  std::vector<Predicate> m_predicates;
  std::vector<SourceRange> m_predicate_ranges;
  domain::NameTable<PredicateId> m_predicate_names;
  std::vector<Schema> m_schemas;
  std::vector<SourceRange> m_schema_ranges;
  std::vector<int> m_schema_slot;
  domain::NameTable<SchemaId> m_schema_names;
  std::vector<domain::OperationDeclaration> m_declarations;
  std::vector<SourceRange> m_declaration_ranges;
  std::vector<Function> m_functions;
  std::vector<SourceRange> m_function_ranges;
  domain::NameTable<FunctionId> m_function_names;
  bool m_total_cost = false;
  bool m_saw_cost = false;
  std::size_t m_forall_start = 0;
};

class ProblemReader : public Reader {
 public:
  ProblemReader(SourceFilePtr file, Diagnostics& ds, DomainPtr d) : Reader(std::move(file), ds), m_d(std::move(d)) {}

  Expected<TaskPtr> run() {
    pddl::Parsed p = pddl::parse_sexpr(m_file, m_ds);
    if (has_syntax_errors(m_ds)) return std::move(m_ds);
    const SExpr* def = define(p, "problem");
    if (!def) return std::move(m_ds);
    const SExpr* name = header(*def, "problem", "domain");
    if (other_kind(*def, "domain")) return std::move(m_ds);
    TaskBuilder b(m_d, name ? name->atom : std::string("unnamed"), m_file);
    for (const Pragma& pr : p.pragmas) {
      if (pr.key == "directive") b.set_directive(pr.rest);
      if (pr.key == "type-predicate" && !pr.words.empty()) m_type_predicates.push_back(to_lower(pr.words[0]));
    }
    const SExpr* objects = nullptr;
    const SExpr* init = nullptr;
    const SExpr* goal = nullptr;
    for (std::size_t i = 2; i < def->items.size(); ++i) {
      const SExpr& sec = def->items[i];
      if (!sec.is_list || sec.items.empty() || sec.items[0].is_list) {
        error("E153", fmt::format("expected a section such as '(:init ...)', found {}", describe(sec)), sec);
      } else if (sec.head_is(":domain")) {
        if (sec.items.size() != 2 || sec.items[1].is_list) {
          error("E153", "expected '(:domain NAME)'", sec);
        } else if (to_lower(sec.items[1].atom) != to_lower(m_d->name())) {
          m_ds.warning(
              "W150",
              fmt::format("the problem is for domain '{}', but the domain is '{}'", sec.items[1].atom, m_d->name()),
              range(sec.items[1]));
        }
      } else if (sec.head_is(":requirements")) {
        requirements(sec);
      } else if (sec.head_is(":objects")) {
        if (objects) error("E153", "a second ':objects' section", sec.items[0]);
        objects = &sec;
      } else if (sec.head_is(":init")) {
        if (init) error("E153", "a second ':init' section", sec.items[0]);
        init = &sec;
      } else if (sec.head_is(":goal")) {
        if (goal) error("E153", "a second ':goal' section", sec.items[0]);
        goal = &sec;
      } else if (sec.head_is(":metric")) {
        metric(sec);
      } else if (sec.head_is(":constraints")) {
        error("E155", "':constraints' is not supported", sec.items[0]);
      } else {
        auto& d = error("E153", fmt::format("unknown problem section '{}'", sec.items[0].atom), sec.items[0]);
        hint(d, sec.items[0].atom, {":domain", ":requirements", ":objects", ":init", ":goal", ":metric"});
      }
    }
    if (objects) {
      for (const TypedName& tn : typed_list(objects->items, 1, false, false)) {
        TypeId t = resolve_type(*m_d, tn.type);
        if (t.valid()) b.add_object(tn.name->atom, t, range(*tn.name));
      }
    }
    m_ds.append(b.diagnostics());
    b.diagnostics() = Diagnostics{};
    if (init) {
      for (std::size_t i = 1; i < init->items.size(); ++i) init_fact(b, init->items[i]);
    }
    if (!goal) {
      error("E153", "the problem has no ':goal'", *def);
    } else if (goal->items.size() != 2) {
      error("E153", "expected '(:goal CONDITION)'", *goal);
    } else {
      goal_condition(b, goal->items[1]);
    }
    Diagnostics ds = m_ds;
    ds.append(b.diagnostics());
    b.diagnostics() = Diagnostics{};
    if (ds.has_errors()) return ds;
    auto t = std::move(b).build();
    ds.append(t.diagnostics());
    if (!t) return ds;
    TaskPtr task = t.value();
    return Expected<TaskPtr>(std::move(task), std::move(ds));
  }

 private:
  void metric(const SExpr& sec) {
    if (sec.items.size() == 3 && sec.items[1].is("minimize") && sec.items[2].head_is("total-cost") &&
        sec.items[2].items.size() == 1)
      return;
    error("E155", "only '(:metric minimize (total-cost))' is supported", sec);
  }

  std::optional<domain::GroundAtom> ground_atom(TaskBuilder& b, const SExpr& e, const char* where) {
    if (!e.is_list || e.items.empty() || e.items[0].is_list) {
      error("E153", fmt::format("expected an atom such as '(at ball1 rooma)' in {}, found {}", where, describe(e)), e);
      return std::nullopt;
    }
    const SExpr& head = e.items[0];
    PredicateId p = m_d->find_predicate(head.atom);
    bool ok = true;
    if (!p.valid()) {
      auto& d = error("E204", fmt::format("unknown predicate '{}'", head.atom), head);
      hint(d, head.atom, m_d->predicate_names());
      ok = false;
    }
    domain::GroundAtom a{p, {}};
    std::vector<const SExpr*> arg_exprs;
    for (std::size_t i = 1; i < e.items.size(); ++i) {
      const SExpr& arg = e.items[i];
      if (arg.is_list || arg.atom[0] == '?') {
        error("E153", fmt::format("expected an object name, found {}", describe(arg)), arg);
        ok = false;
        continue;
      }
      ObjectId o = b.find_object(arg.atom);
      if (!o.valid()) {
        auto& d = error("E210", fmt::format("undeclared object '{}' in {}", arg.atom, where), arg);
        hint(d, arg.atom, b.partial().object_names());
        ok = false;
        continue;
      }
      a.args.push_back(o);
      arg_exprs.push_back(&arg);
    }
    if (!ok) return std::nullopt;
    // Arity and types are checked here rather than by TaskBuilder so that errors point at the argument.
    const Predicate& pred = m_d->predicate(p);
    if (pred.params.size() != a.args.size()) {
      error("E205",
            fmt::format("predicate '{}' takes {} argument(s), {} given", pred.name, pred.params.size(), a.args.size()),
            e);
      return std::nullopt;
    }
    for (std::size_t i = 0; i < a.args.size(); ++i) {
      const auto& obj = b.partial().object(a.args[i]);
      if (!m_d->is_subtype(obj.type, pred.params[i].type)) {
        error("E206",
              fmt::format("argument {} of '{}' must be {}, but '{}' is {}", i + 1, pred.name,
                          m_d->type(pred.params[i].type).name, obj.name, m_d->type(obj.type).name),
              *arg_exprs[i]);
        ok = false;
      }
    }
    if (!ok) return std::nullopt;
    return a;
  }

  // `(= (road-length a b) 5)`: a value of a function the domain's action costs read.
  void function_value(TaskBuilder& b, const SExpr& e) {
    if (e.items.size() != 3 || !e.items[1].is_list || e.items[1].items.empty() || e.items[1].items[0].is_list) {
      error("E153", "expected a function value such as '(= (road-length a b) 5)'", e);
      return;
    }
    const SExpr& term = e.items[1];
    const SExpr& head = term.items[0];
    FunctionId f = m_d->find_function(head.atom);
    if (!f.valid()) {
      auto& d = error("E204", fmt::format("unknown function '{}'", head.atom), head);
      std::vector<std::string> names{"total-cost"};
      for (const auto& g : m_d->functions()) names.push_back(g.name);
      hint(d, head.atom, names);
      return;
    }
    FunctionValue v{f, {}, 0};
    bool ok = true;
    for (std::size_t i = 1; i < term.items.size(); ++i) {
      const SExpr& a = term.items[i];
      ObjectId o = a.is_atom() ? b.find_object(a.atom) : ObjectId::none();
      if (!o.valid()) {
        auto& d = error("E210", fmt::format("undeclared object {} in a function value", describe(a)), a);
        if (a.is_atom()) hint(d, a.atom, b.partial().object_names());
        ok = false;
        continue;
      }
      v.args.push_back(o);
    }
    const SExpr& n = e.items[2];
    auto [ptr, ec] = n.is_atom() ? std::from_chars(n.atom.data(), n.atom.data() + n.atom.size(), v.value)
                                 : std::from_chars_result{nullptr, std::errc::invalid_argument};
    if (ec != std::errc() || ptr != n.atom.data() + n.atom.size()) {
      error("E153",
            fmt::format("expected a non-negative integer value of '{}' (action costs are whole numbers), found {}",
                        head.atom, describe(n)),
            n);
      ok = false;
    }
    if (ok) b.add_function_value(std::move(v), range(e));
  }

  void init_fact(TaskBuilder& b, const SExpr& e) {
    if (e.head_is("=")) {
      if (e.items.size() == 3 && e.items[1].head_is("total-cost") && e.items[2].is_atom()) return;
      function_value(b, e);
      return;
    }
    if (e.head_is("not")) {
      error("E153", "the initial state lists true atoms only (everything else is false)", e.items[0]);
      return;
    }
    if (e.head_is("at") && e.items.size() == 3 && e.items[1].is_atom() && !m_d->find_predicate("at").valid() &&
        std::isdigit(static_cast<unsigned char>(e.items[1].atom[0]))) {
      error("E155", "timed initial literals are not supported", e.items[0]);
      return;
    }
    if (e.is_list && !e.items.empty() && e.items[0].is_atom() &&
        std::find(m_type_predicates.begin(), m_type_predicates.end(), to_lower(e.items[0].atom)) !=
            m_type_predicates.end())
      return;  // a type predicate fact, implied by the objects' types
    auto a = ground_atom(b, e, "the initial state");
    if (a) b.add_init(std::move(*a), range(e));
  }

  void goal_condition(TaskBuilder& b, const SExpr& c) {
    if (c.is_list && c.items.empty()) return;
    if (c.head_is("and")) {
      for (std::size_t i = 1; i < c.items.size(); ++i) goal_condition(b, c.items[i]);
      return;
    }
    for (const char* k : {"or", "imply", "exists", "forall", "="}) {
      if (c.head_is(k)) {
        error("E155",
              fmt::format("'{}' in the goal is not supported: goals are conjunctions of literals", c.items[0].atom),
              c.items[0]);
        return;
      }
    }
    bool negated = false;
    const SExpr* e = &c;
    if (c.head_is("not")) {
      if (c.items.size() != 2 || !c.items[1].is_list || c.items[1].head_is("and") || c.items[1].head_is("or") ||
          c.items[1].head_is("not") || c.items[1].head_is("=")) {
        error("E155", "'not' in the goal must hold a single atom", c);
        return;
      }
      negated = true;
      e = &c.items[1];
    }
    auto a = ground_atom(b, *e, "the goal");
    if (a) b.add_goal(domain::GroundLiteral{negated, std::move(*a)}, range(c));
  }

  DomainPtr m_d;
  std::vector<std::string> m_type_predicates;
};

}  // namespace

Expected<DomainPtr> parse_pddl_domain(SourceFilePtr file) {
  Diagnostics ds;
  return DomainReader(std::move(file), ds).run();
}

Expected<TaskPtr> parse_pddl_problem(SourceFilePtr file, DomainPtr domain) {
  Diagnostics ds;
  return ProblemReader(std::move(file), ds, std::move(domain)).run();
}

}  // namespace t2r::translators
