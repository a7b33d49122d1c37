// Private to the readers: the one home of "does this predicate or function exist, does the number of arguments fit,
// is each argument of the right type" for the native and PDDL parsers (schemas and tasks) and the state reader.
//
// Each check is a separate call so that every reader keeps the order it reports findings in (some resolve all terms
// first, some interleave); Wording keeps each reader's codes and texts, which tests and docs/error-codes.md pin:
//
//   LiteralResolver r(domain, diags, {.declared_note = "'{}' is declared here"});
//   PredicateId p = r.predicate(name, range);               // E204 "unknown predicate 'x'" and did you mean
//   if (!p.valid() || !r.arity_fits(r.of(p), n, range)) ...  // E205 "predicate 'at' takes 2 argument(s), 1 given"
//   r.argument_fits(r.of(p), i, {type, text, range}, TypeMatch::Possible);  // E206
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/domain.hpp"
#include "t2r/domain/source.hpp"

namespace t2r::translators {

// Adds "did you mean 'x'?" to `d` when a candidate is near `name` (every reader's unknown-name findings).
void note_did_you_mean(domain::Diagnostic& d, std::string_view name, const std::vector<std::string>& candidates);

// How a reader words the shared findings.
struct Wording {
  const char* unknown = "E204";
  const char* arity = "E205";
  const char* type = "E206";
  bool arity_names_kind = true;         // "predicate 'at' takes ..." rather than "'at' takes ..."
  const char* article = "";             // "must be {article}Room, but 'b' is {article}Ball"
  const char* declared_note = nullptr;  // the E205 note at the declaration, '{}' is the name; null: no note
};

// What a literal or a function term is checked against.
struct Signature {
  const char* kind = "predicate";  // or "function"
  std::string_view name;
  const std::vector<domain::Parameter>* params = nullptr;
  domain::SourceRange declared;  // may be invalid (built-in models)
};

// An argument the caller has resolved: its type (none: it did not resolve, nothing to check), how it is shown in the
// message (the written term, or the object's name) and where it is.
struct Argument {
  domain::TypeId type;
  std::string_view text;
  domain::SourceRange range;
};

// Exact: a ground object's type must be the parameter's or one of its members. Possible: a schema term passes when
// every category it can stand for is acceptable (so a term typed by a group fits a parameter of an equal group).
enum class TypeMatch { Exact, Possible };

class LiteralResolver {
 public:
  // `d` may be a builder's partial domain for Possible matches (they walk the parents, not the closure); Exact needs
  // a built one. Both must outlive the resolver.
  LiteralResolver(const domain::Domain& d, domain::Diagnostics& diags, Wording wording = {})
      : m_d(d), m_diags(diags), m_w(wording) {}

  // The predicate called `name`, or none after "unknown predicate 'x'" with did you mean; `finding` (if given) is set
  // to that diagnostic so the caller can add its own notes.
  domain::PredicateId predicate(std::string_view name, const domain::SourceRange& where,
                                domain::Diagnostic** finding = nullptr);
  // The function called `name`, or none after "unknown function 'f'"; `also` are further names to suggest.
  domain::FunctionId function(std::string_view name, const domain::SourceRange& where,
                              const std::vector<std::string>& also = {});

  Signature of(domain::PredicateId p) const;
  Signature of(domain::FunctionId f) const;

  // E205 when `given` is not the number of parameters (at `where`, with the declared-here note if worded so).
  bool arity_fits(const Signature& s, std::size_t given, const domain::SourceRange& where);
  // E206 when argument `index` (0-based) does not fit its parameter; true for an unresolved argument.
  bool argument_fits(const Signature& s, std::size_t index, const Argument& a, TypeMatch match);
  // argument_fits for each argument, reporting every one that does not fit.
  bool arguments_fit(const Signature& s, const std::vector<Argument>& args, TypeMatch match);

  bool fits(domain::TypeId have, domain::TypeId want, TypeMatch match) const;

 private:
  bool subtype(domain::TypeId a, domain::TypeId b) const;

  const domain::Domain& m_d;
  domain::Diagnostics& m_diags;
  Wording m_w;
};

}  // namespace t2r::translators
