// S-expressions to the PDDL syntax tree: the file's shape, its sections and requirements; nothing is looked up.
#include <algorithm>
#include <charconv>
#include <iterator>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "literal_resolver.hpp"
#include "pddl_ast.hpp"
#include "t2r/domain/names.hpp"

namespace t2r::translators::pddl {

using domain::Diagnostic;
using domain::Diagnostics;
using domain::SourceFilePtr;
using domain::SourceRange;
using domain::to_lower;

void report(const Diagnostics& findings, Diagnostics& diags) { diags.append(findings); }

std::string shown(const Term& t) { return t.list ? t.name.text : fmt::format("'{}'", t.name.text); }

bool is_word(const Name& n, std::string_view lower) { return domain::equals_lower(n.text, lower); }

bool Formula::head_is(std::string_view lower) const { return has_head() && is_word(head, lower); }

std::string Formula::shown() const {
  switch (kind) {
    case Kind::Word: return fmt::format("'{}'", head.text);
    case Kind::Empty: return "'()'";
    case Kind::Nested: return "a nested list";
    default: return fmt::format("'({} ...)'", head.text);
  }
}

std::optional<std::uint32_t> whole_number(std::string_view text) {
  std::uint32_t v = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
  return v;
}

namespace {

std::string describe(const SExpr& e) {
  if (e.is_atom()) return fmt::format("'{}'", e.atom);
  if (e.items.empty()) return "'()'";
  if (e.items[0].is_atom()) return fmt::format("'({} ...)'", e.items[0].atom);
  return "a nested list";
}

bool has_syntax_errors(const Diagnostics& ds) {
  return std::any_of(ds.begin(), ds.end(),
                     [](const Diagnostic& d) { return d.code == "E151" || d.code == "E152" || d.code == "E550"; });
}

const std::vector<std::string> supported_requirements = {":strips",
                                                         ":typing",
                                                         ":negative-preconditions",
                                                         ":disjunctive-preconditions",
                                                         ":existential-preconditions",
                                                         ":universal-preconditions",
                                                         ":quantified-preconditions",
                                                         ":equality",
                                                         ":conditional-effects",
                                                         ":action-costs",
                                                         ":derived-predicates",
                                                         ":adl"};
const std::vector<std::string> unsupported_requirements = {":fluents",
                                                           ":numeric-fluents",
                                                           ":object-fluents",
                                                           ":durative-actions",
                                                           ":duration-inequalities",
                                                           ":continuous-effects",
                                                           ":timed-initial-literals",
                                                           ":preferences",
                                                           ":constraints"};

// The group that stands for `(either a b)`: named after its members in the order written, lower case.
std::string either_name(const SExpr& t) {
  if (t.items.size() == 2 && t.items[1].is_atom()) return std::string(t.items[1].atom);
  std::string n = "either";
  for (std::size_t k = 1; k < t.items.size(); ++k) {
    if (t.items[k].is_atom()) {
      n += '-';
      n += to_lower(t.items[k].atom);
    }
  }
  return n;
}

class Reader {
 public:
  Reader(SourceFilePtr file, Diagnostics& ds) : m_file(std::move(file)), m_ds(ds) {}

  SourceRange range(const SExpr& e) const { return {m_file, e.begin, e.end}; }
  SourceRange range(std::uint32_t b, std::uint32_t e) const { return {m_file, b, e}; }
  Name name(const SExpr& e) const { return {std::string(e.atom), range(e)}; }
  Diagnostic& error(const char* code, std::string message, const SExpr& e, Diagnostics* to = nullptr) {
    return (to ? *to : m_ds).error(code, std::move(message), range(e));
  }

  // A type is named by a word as any name is: a variable or the '-' between names and types names none, and a type
  // named so would be written out where it cannot be read back (`cookware - ?pickable` declared a type '?pickable'
  // that `?pickable - object` then failed to declare). Such a reference is Malformed, reported by type_word only.
  static bool is_type_word(const SExpr& t) { return t.is_atom() && !t.is("-") && !t.is_variable(); }
  void type_word(const SExpr& t, Diagnostics* f) {
    if (!is_type_word(t)) error("E153", fmt::format("expected a type name, found '{}'", t.atom), t, f);
  }

  TypeRef type_ref(const SExpr& t) const {
    if (t.is_atom() && is_type_word(t)) return {TypeRef::Kind::Named, name(t), {}};
    if (t.head_is("either") && t.items.size() >= 2) return {TypeRef::Kind::Either, {{}, range(t)}, either_name(t)};
    return {TypeRef::Kind::Malformed, {{}, range(t)}, {}};
  }

  // `a b - t c - (either u v) d`: names with their types; untyped names are `object`.
  TypedList typed_list(const std::vector<SExpr>& items, std::size_t from, bool variables, bool allow_either) {
    TypedList out;
    Diagnostics* f = &out.findings;
    std::size_t pending = 0;  // names of out waiting for a type
    for (std::size_t i = from; i < items.size(); ++i) {
      const SExpr& e = items[i];
      if (e.is("-")) {
        if (i + 1 >= items.size()) {
          error("E153", "expected a type after '-'", e, f);
          break;
        }
        const SExpr& t = items[++i];
        if (pending == 0) error("E153", "'-' must follow the names it gives a type to", e, f);
        if (t.is_list) {
          if (!t.head_is("either")) {
            error("E153", fmt::format("expected a type name after '-', found {}", describe(t)), t, f);
          } else if (!allow_either) {
            error("E155", "'either' is not supported in :types (a type's parents are written one by one)", t, f);
          } else {
            for (std::size_t k = 1; k < t.items.size(); ++k) {
              if (t.items[k].is_list)
                error("E153", "expected a type name inside 'either'", t.items[k], f);
              else
                type_word(t.items[k], f);
            }
            if (t.items.size() < 2) error("E153", "'either' needs at least one type", t, f);
          }
        } else {
          type_word(t, f);
        }
        for (std::size_t k = out.names.size() - pending; k < out.names.size(); ++k) out.names[k].type = type_ref(t);
        pending = 0;
        continue;
      }
      if (e.is_list) {
        error("E153", fmt::format("expected a {}, found {}", variables ? "variable such as '?x'" : "name", describe(e)),
              e, f);
        continue;
      }
      bool var = e.is_variable();
      if (variables && !var) {
        error("E153", fmt::format("expected a variable such as '?{}', found '{}'", e.atom, e.atom), e, f);
        continue;
      }
      if (!variables && var) {
        error("E153", fmt::format("expected a name, found the variable '{}'", e.atom), e, f);
        continue;
      }
      if (var && e.atom.size() == 1) {
        error("E153", "a variable needs a name after '?'", e, f);
        continue;
      }
      out.names.push_back({name(e), {}});
      ++pending;
    }
    return out;
  }

  Term term(const SExpr& e) const {
    if (e.is_atom()) return {false, name(e)};
    return {true, {describe(e), range(e)}};
  }

  Formula formula(const SExpr& e) {
    Formula f;
    f.range = range(e);
    if (e.is_atom()) {
      f.kind = Formula::Kind::Word;
      f.head = name(e);
      return f;
    }
    f.items = e.items.size();
    if (e.items.empty()) {
      f.kind = Formula::Kind::Empty;
      return f;
    }
    if (e.items[0].is_list) {
      f.kind = Formula::Kind::Nested;
      return f;
    }
    using K = Formula::Kind;
    static const std::pair<const char*, K> heads[] = {
        {"and", K::And},       {"or", K::Or},     {"not", K::Not}, {"imply", K::Imply},       {"exists", K::Exists},
        {"forall", K::Forall}, {"when", K::When}, {"=", K::Equal}, {"increase", K::Increase},
    };
    f.kind = K::Atom;
    for (const auto& [word, kind] : heads) {
      if (e.items[0].is(word)) f.kind = kind;
    }
    f.head = name(e.items[0]);
    f.args.reserve(e.items.size() - 1);
    for (std::size_t i = 1; i < e.items.size(); ++i) f.args.push_back(term(e.items[i]));
    // An atom's items are its terms; everything else may nest (a large :init holds atoms only).
    if (f.kind != K::Atom) {
      f.parts.reserve(e.items.size() - 1);
      for (std::size_t i = 1; i < e.items.size(); ++i) f.parts.push_back(formula(e.items[i]));
    }
    if ((f.kind == K::Exists || f.kind == K::Forall) && e.items.size() >= 2 && e.items[1].is_list)
      f.vars = typed_list(e.items[1].items, 0, true, true);
    return f;
  }

  // Requirements: unknown ones are errors (E154), known ones outside our fragment too (E155).
  bool requirements(const SExpr& sec) {
    bool action_costs = false;
    for (std::size_t i = 1; i < sec.items.size(); ++i) {
      const SExpr& r = sec.items[i];
      if (r.is_list) {
        error("E153", fmt::format("expected a requirement such as ':strips', found {}", describe(r)), r);
        continue;
      }
      std::string low = to_lower(r.atom);
      if (std::find(supported_requirements.begin(), supported_requirements.end(), low) !=
          supported_requirements.end()) {
        if (low == ":action-costs") action_costs = true;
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
      note_did_you_mean(d, r.atom, all);
    }
    return action_costs;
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

  // The `(define ...)` of a file of `kind` with its header checked, or null when there is nothing more to read.
  SExpr* define(Parsed& p, const char* kind, const char* other, std::string& name_out) {
    if (has_syntax_errors(m_ds)) return nullptr;
    if (p.top.empty()) {
      m_ds.error("E153", fmt::format("expected '(define ({} NAME) ...)', but the file has no PDDL", kind), range(0, 0));
      return nullptr;
    }
    SExpr& def = p.top[0];
    if (!def.head_is("define")) {
      error("E153", fmt::format("expected '(define ({} NAME) ...)', found {}", kind, describe(def)), def);
      return nullptr;
    }
    if (p.top.size() > 1)
      error("E153", fmt::format("unexpected {} after the end of the definition", describe(p.top[1])), p.top[1]);
    const SExpr* name = header(def, kind, other);
    if (other_kind(def, other)) return nullptr;
    name_out = name ? name->atom : std::string("unnamed");
    return &def;
  }

 protected:
  SourceFilePtr m_file;
  Diagnostics& m_ds;
};

class DomainReader : public Reader {
 public:
  using Reader::Reader;

  std::optional<DomainAst> run() {
    Parsed p = parse_sexpr(m_file, m_ds);
    DomainAst ast;
    const SExpr* def = define(p, "domain", "problem", ast.name);
    if (!def) return std::nullopt;
    ast.pragmas = std::move(p.pragmas);
    for (std::size_t i = 2; i < def->items.size(); ++i) {
      const SExpr& sec = def->items[i];
      if (!sec.is_list || sec.items.empty() || sec.items[0].is_list) {
        error("E153", fmt::format("expected a section such as '(:predicates ...)', found {}", describe(sec)), sec);
      } else if (sec.head_is(":requirements")) {
        ast.action_costs = requirements(sec) || ast.action_costs;
      } else if (sec.head_is(":types")) {
        ast.types.push_back(typed_list(sec.items, 1, false, false));
      } else if (sec.head_is(":constants")) {
        ast.constants.push_back(typed_list(sec.items, 1, false, true));
      } else if (sec.head_is(":predicates")) {
        for (std::size_t k = 1; k < sec.items.size(); ++k) ast.predicates.push_back(predicate(sec.items[k]));
      } else if (sec.head_is(":functions")) {
        functions(sec, ast);
      } else if (sec.head_is(":action")) {
        ast.actions.push_back(action(sec));
      } else if (sec.head_is(":derived")) {
        ast.derived.push_back(derived(sec));
      } else if (sec.head_is(":durative-action") || sec.head_is(":process") || sec.head_is(":event") ||
                 sec.head_is(":constraints")) {
        error("E155", fmt::format("'{}' is not supported (only :action and :derived)", sec.items[0].atom),
              sec.items[0]);
      } else {
        auto& d = error("E153", fmt::format("unknown domain section '{}'", sec.items[0].atom), sec.items[0]);
        note_did_you_mean(
            d, sec.items[0].atom,
            {":requirements", ":types", ":constants", ":predicates", ":functions", ":action", ":derived"});
      }
    }
    ast.eithers = eithers(*def);
    return ast;
  }

 private:
  PredicateDecl predicate(const SExpr& p) {
    PredicateDecl out;
    if (!p.is_list || p.items.empty() || p.items[0].is_list || p.items[0].is_variable()) {
      error("E153", fmt::format("expected a predicate such as '(at ?x - ball ?r - room)', found {}", describe(p)), p,
            &out.findings);
      return out;
    }
    out.ok = true;
    out.name = name(p.items[0]);
    out.range = range(p);
    out.params = typed_list(p.items, 1, true, true);
    return out;
  }

  void functions(const SExpr& sec, DomainAst& ast) {
    for (std::size_t i = 1; i < sec.items.size(); ++i) {
      const SExpr& f = sec.items[i];
      FunctionDecl out;
      if (f.is("-")) {
        if (i + 1 < sec.items.size() && sec.items[i + 1].is("number")) {
          ++i;
          continue;
        }
        error("E155", "only functions of type 'number' are supported", f, &out.findings);
      } else if (f.head_is("total-cost") && f.items.size() == 1) {
        ast.total_cost = true;
        continue;
      } else if (!f.is_list || f.items.empty() || f.items[0].is_list || f.items[0].is_variable()) {
        error("E153", fmt::format("expected a function such as '(road-length ?a ?b - place)', found {}", describe(f)),
              f, &out.findings);
      } else {
        out.ok = true;
        out.name = name(f.items[0]);
        out.params = typed_list(f.items, 1, true, true);
      }
      ast.functions.push_back(std::move(out));
    }
  }

  Action action(const SExpr& a) {
    Action out;
    if (a.items.size() < 2 || a.items[1].is_list) {
      error("E153", "expected the action's name after ':action'", a.items.size() >= 2 ? a.items[1] : a.items[0],
            &out.name_findings);
      return out;
    }
    out.named = true;
    out.name = name(a.items[1]);
    const SExpr* params = nullptr;
    for (std::size_t i = 2; i < a.items.size(); i += 2) {
      const SExpr& key = a.items[i];
      if (i + 1 >= a.items.size()) {
        error("E153", fmt::format("expected a value after {}", describe(key)), key, &out.findings);
        break;
      }
      const SExpr& val = a.items[i + 1];
      if (key.is(":parameters")) {
        params = &val;
      } else if (key.is(":precondition")) {
        out.precondition = formula(val);
      } else if (key.is(":effect")) {
        out.effect = formula(val);
      } else {
        auto& d = error("E153", fmt::format("unknown action part {}", describe(key)), key, &out.findings);
        if (key.is_atom()) note_did_you_mean(d, key.atom, {":parameters", ":precondition", ":effect"});
      }
    }
    if (params && !params->is_list) {
      error("E153", fmt::format("expected a parameter list such as '(?x - ball)', found {}", describe(*params)),
            *params, &out.findings);
    } else if (params) {
      out.params = typed_list(params->items, 0, true, true);
    }
    return out;
  }

  Derived derived(const SExpr& sec) {
    Derived out;
    out.range = range(sec);
    out.action.precondition_word = "body";
    if (sec.items.size() != 3 || !sec.items[1].is_list || sec.items[1].items.empty() || sec.items[1].items[0].is_list ||
        sec.items[1].items[0].is_variable()) {
      error("E153", "expected '(:derived (predicate ?x - type ...) condition)'", sec, &out.action.name_findings);
      return out;
    }
    const SExpr& head = sec.items[1];
    out.action.named = true;
    out.action.name = name(head.items[0]);
    out.action.params = typed_list(head.items, 1, true, true);
    out.action.precondition = formula(sec.items[2]);
    return out;
  }

  // Every `(either a b ...)` outside :types, in the order the resolver adds their groups.
  std::vector<Either> eithers(const SExpr& def) const {
    std::vector<Either> out;
    std::vector<const SExpr*> stack{&def};
    while (!stack.empty()) {
      const SExpr* e = stack.back();
      stack.pop_back();
      if (!e->is_list || e->head_is(":types")) continue;
      if (e->head_is("either") && e->items.size() > 2) {
        Either g{either_name(*e), range(*e), {}};
        for (std::size_t k = 1; k < e->items.size(); ++k) {
          if (is_type_word(e->items[k]))  // else reported with the typed list it is in
            g.members.emplace_back(name(e->items[k]));
          else
            g.members.emplace_back(std::nullopt);
        }
        out.push_back(std::move(g));
        continue;
      }
      for (const SExpr& c : e->items) stack.push_back(&c);
    }
    return out;
  }
};

class ProblemReader : public Reader {
 public:
  ProblemReader(SourceFilePtr file, Diagnostics& ds, std::string_view domain_name)
      : Reader(std::move(file), ds), m_domain_name(domain_name) {}

  std::optional<ProblemAst> run() {
    Parsed p = parse_sexpr(m_file, m_ds);
    ProblemAst ast;
    SExpr* def = define(p, "problem", "domain", ast.name);
    if (!def) return std::nullopt;
    for (const Pragma& pr : p.pragmas) {
      if (pr.key == "directive") ast.directive = pr.rest;
      if (pr.key == "type-predicate" && !pr.words.empty()) ast.type_predicates.push_back(to_lower(pr.words[0]));
    }
    const SExpr* objects = nullptr;
    SExpr* init = nullptr;
    const SExpr* goal = nullptr;
    for (std::size_t i = 2; i < def->items.size(); ++i) {
      SExpr& sec = def->items[i];
      if (!sec.is_list || sec.items.empty() || sec.items[0].is_list) {
        error("E153", fmt::format("expected a section such as '(:init ...)', found {}", describe(sec)), sec);
      } else if (sec.head_is(":domain")) {
        domain_section(sec);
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
        note_did_you_mean(d, sec.items[0].atom, {":domain", ":requirements", ":objects", ":init", ":goal", ":metric"});
      }
    }
    if (objects) ast.objects = typed_list(objects->items, 1, false, false);
    if (init)
      ast.init.assign(std::make_move_iterator(init->items.begin() + 1), std::make_move_iterator(init->items.end()));
    ast.define_range = range(*def);
    if (goal) {
      ast.goal_range = range(*goal);
      ast.goal_kind = goal->items.size() == 2 ? ProblemAst::Goal::Given : ProblemAst::Goal::Malformed;
      if (goal->items.size() == 2) ast.goal = formula(goal->items[1]);
    }
    return ast;
  }

 private:
  void domain_section(const SExpr& sec) {
    if (sec.items.size() != 2 || sec.items[1].is_list) {
      error("E153", "expected '(:domain NAME)'", sec);
    } else if (to_lower(sec.items[1].atom) != to_lower(m_domain_name)) {
      m_ds.warning(
          "W150",
          fmt::format("the problem is for domain '{}', but the domain is '{}'", sec.items[1].atom, m_domain_name),
          range(sec.items[1]));
    }
  }

  void metric(const SExpr& sec) {
    if (sec.items.size() == 3 && sec.items[1].is("minimize") && sec.items[2].head_is("total-cost") &&
        sec.items[2].items.size() == 1)
      return;
    error("E155", "only '(:metric minimize (total-cost))' is supported", sec);
  }

  std::string_view m_domain_name;
};

}  // namespace

std::optional<DomainAst> read_domain(const SourceFilePtr& file, Diagnostics& diags) {
  return DomainReader(file, diags).run();
}

Formula read_formula(const SourceFilePtr& file, const SExpr& e) {
  Diagnostics none;  // formula() keeps what it finds with the formula and reports nothing here
  return Reader(file, none).formula(e);
}

std::optional<ProblemAst> read_problem(const SourceFilePtr& file, std::string_view domain_name, Diagnostics& diags) {
  return ProblemReader(file, diags, domain_name).run();
}

}  // namespace t2r::translators::pddl
