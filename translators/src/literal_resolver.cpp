#include "literal_resolver.hpp"

#include <fmt/format.h>

namespace t2r::translators {

using domain::FunctionId;
using domain::PredicateId;
using domain::SourceRange;
using domain::TypeId;

void note_did_you_mean(domain::Diagnostic& d, std::string_view name, const std::vector<std::string>& candidates) {
  std::string h = domain::did_you_mean(domain::suggest(name, candidates));
  if (!h.empty()) d.note(h);
}

PredicateId LiteralResolver::predicate(std::string_view name, const SourceRange& where, domain::Diagnostic** finding) {
  PredicateId p = m_d.find_predicate(name);
  if (p.valid()) return p;
  auto& d = m_diags.error(m_w.unknown, fmt::format("unknown predicate '{}'", name), where);
  note_did_you_mean(d, name, m_d.predicate_names());
  if (finding) *finding = &d;
  return p;
}

FunctionId LiteralResolver::function(std::string_view name, const SourceRange& where,
                                     const std::vector<std::string>& also) {
  FunctionId f = m_d.find_function(name);
  if (f.valid()) return f;
  auto& d = m_diags.error(m_w.unknown, fmt::format("unknown function '{}'", name), where);
  std::vector<std::string> names = also;
  for (const auto& g : m_d.functions()) names.push_back(g.name);
  note_did_you_mean(d, name, names);
  return f;
}

Signature LiteralResolver::of(PredicateId p) const {
  const auto& pred = m_d.predicate(p);
  const auto& at = m_d.locations().predicates;
  return {"predicate", pred.name, &pred.params, p.index() < at.size() ? at[p.index()] : SourceRange{}};
}

Signature LiteralResolver::of(FunctionId f) const {
  const auto& fn = m_d.function(f);
  const auto& at = m_d.locations().functions;
  return {"function", fn.name, &fn.params, f.index() < at.size() ? at[f.index()] : SourceRange{}};
}

bool LiteralResolver::arity_fits(const Signature& s, std::size_t given, const SourceRange& where) {
  if (s.params->size() == given) return true;
  std::string who = m_w.arity_names_kind ? fmt::format("{} '{}'", s.kind, s.name) : fmt::format("'{}'", s.name);
  auto& d =
      m_diags.error(m_w.arity, fmt::format("{} takes {} argument(s), {} given", who, s.params->size(), given), where);
  if (m_w.declared_note && s.declared.valid()) d.note(fmt::format(fmt::runtime(m_w.declared_note), s.name), s.declared);
  return false;
}

bool LiteralResolver::argument_fits(const Signature& s, std::size_t index, const Argument& a, TypeMatch match) {
  if (!a.type.valid()) return true;
  TypeId want = (*s.params)[index].type;
  if (fits(a.type, want, match)) return true;
  m_diags.error(m_w.type,
                fmt::format("argument {} of '{}' must be {}{}, but '{}' is {}{}", index + 1, s.name, m_w.article,
                            m_d.type(want).name, a.text, m_w.article, m_d.type(a.type).name),
                a.range);
  return false;
}

bool LiteralResolver::arguments_fit(const Signature& s, const std::vector<Argument>& args, TypeMatch match) {
  bool ok = true;
  for (std::size_t i = 0; i < args.size(); ++i) ok = argument_fits(s, i, args[i], match) && ok;
  return ok;
}

// Along the parents, so that it also answers on a builder's partial domain (no closure yet).
bool LiteralResolver::subtype(TypeId a, TypeId b) const {
  if (b == domain::Domain::object_type() || a == b) return true;
  std::vector<TypeId> stack{a};
  std::vector<bool> seen(m_d.types().size(), false);
  while (!stack.empty()) {
    TypeId t = stack.back();
    stack.pop_back();
    if (t == b) return true;
    if (seen[t.index()]) continue;
    seen[t.index()] = true;
    for (TypeId p : m_d.type(t).parents) stack.push_back(p);
  }
  return false;
}

bool LiteralResolver::fits(TypeId have, TypeId want, TypeMatch match) const {
  if (match == TypeMatch::Exact) return m_d.is_subtype(have, want);
  if (subtype(have, want)) return true;
  // Every category an argument of type `have` can be must be acceptable as `want` (the builder's rule).
  for (std::size_t c = 1; c < m_d.types().size(); ++c) {
    TypeId ct{static_cast<std::uint32_t>(c)};
    if (m_d.type(ct).children.empty() && subtype(ct, have) && !subtype(ct, want)) return false;
  }
  return true;
}

}  // namespace t2r::translators
