#include "t2r/tools/domain_lint.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "t2r/engine/grounding.hpp"

namespace t2r::tools {

using domain::Domain;
using domain::SourceRange;
using domain::TypeId;

namespace {

SourceRange at(const std::vector<SourceRange>& v, std::size_t i) { return i < v.size() ? v[i] : SourceRange{}; }

// Can every object of type `have` be passed where `want` is expected?
bool accepts(const Domain& d, TypeId want, TypeId have) {
  if (d.is_subtype(have, want)) return true;
  bool any = false;
  for (TypeId c : d.categories()) {
    if (!d.is_subtype(c, have)) continue;
    any = true;
    if (!d.is_subtype(c, want)) return false;
  }
  return any;
}

void literal_predicates(const domain::Condition& c, std::vector<std::uint8_t>& used) {
  domain::for_each_literal(c, [&](const domain::Literal& l) {
    if (l.kind == domain::Literal::Kind::Atom) used[l.predicate.index()] = 1;
  });
}

// W230: a group that nothing refers to.
void unused_groups(const Domain& d, domain::Diagnostics& out) {
  const auto& loc = d.locations();
  std::vector<std::uint8_t> type_used(d.types().size(), 0);
  auto use = [&](TypeId t) { type_used[t.index()] = 1; };
  for (const auto& p : d.predicates())
    for (const auto& x : p.params) use(x.type);
  for (const auto& s : d.schemas()) {
    for (const auto& x : s.params) use(x.type);
    for (const auto& e : s.effects)
      for (const auto& x : e.forall) use(x.type);
  }
  for (const auto& c : d.constants()) use(c.type);
  for (const auto& decl : d.declarations()) use(decl.group);
  for (std::size_t i = 1; i < d.types().size(); ++i) {
    const auto& t = d.types()[i];
    bool nested = std::any_of(t.parents.begin(), t.parents.end(), [](TypeId p) { return p != Domain::object_type(); });
    if (!t.children.empty() && !nested && !type_used[i])
      out.warning("W230",
                  fmt::format("group '{}' is used nowhere: no parameter, operation declaration or other group names it",
                              t.name),
                  at(loc.types, i));
  }
}

// E231: `Group(Op)` where Op's schema has no parameter that takes the group's objects.
void declarations_without_parameter(const Domain& d, domain::Diagnostics& out) {
  const auto& loc = d.locations();
  for (std::size_t i = 0; i < d.declarations().size(); ++i) {
    const auto& decl = d.declarations()[i];
    for (auto sid : decl.operations) {
      const auto& s = d.schema(sid);
      bool ok = std::any_of(s.params.begin(), s.params.end(),
                            [&](const domain::Parameter& p) { return accepts(d, p.type, decl.group); });
      if (!ok) {
        std::vector<std::string> ps;
        for (const auto& p : s.params) ps.push_back(p.name + ": " + d.type(p.type).name);
        out.error("E231",
                  fmt::format("operation '{}' is declared for '{}', but none of its parameters ({}) accepts a {}",
                              s.name, d.type(decl.group).name,
                              ps.empty() ? "none" : fmt::format("{}", fmt::join(ps, ", ")), d.type(decl.group).name),
                  at(loc.declarations, i))
            .note(fmt::format("'{}' is defined here", s.name), at(loc.schemas, sid.index()));
      }
    }
  }
}

// W232: with declarations, an operation that no group declares is invisible to the Constraint Statement.
void undeclared_operations(const Domain& d, domain::Diagnostics& out) {
  if (d.declarations().empty()) return;
  for (std::size_t i = 0; i < d.schemas().size(); ++i) {
    bool declared = std::any_of(d.declarations().begin(), d.declarations().end(), [&](const auto& decl) {
      return std::find(decl.operations.begin(), decl.operations.end(),
                       domain::SchemaId{static_cast<std::uint32_t>(i)}) != decl.operations.end();
    });
    if (!declared)
      out.warning("W232",
                  fmt::format("operation '{}' is declared for no group, so the Constraint Statement never offers it",
                              d.schemas()[i].name),
                  at(d.locations().schemas, i));
  }
}

// W233 / W234: predicates never made true, never used.
void idle_predicates(const Domain& d, const std::vector<domain::TaskPtr>& tasks, domain::Diagnostics& out) {
  std::vector<std::uint8_t> added(d.predicates().size(), 0), used(d.predicates().size(), 0);
  for (const auto& s : d.schemas()) {
    literal_predicates(s.precondition, used);
    for (const auto& e : s.effects) {
      literal_predicates(e.when, used);
      for (const auto& l : e.literals) {
        used[l.predicate.index()] = 1;
        if (!l.negated) added[l.predicate.index()] = 1;
      }
    }
  }
  // A derived predicate is made true by its axioms (used: what their bodies read).
  for (const auto& a : d.axioms()) {
    literal_predicates(a.body, used);
    added[a.head.index()] = 1;
  }
  for (const auto& t : tasks) {
    for (const auto& a : t->init()) added[a.predicate.index()] = used[a.predicate.index()] = 1;
    for (const auto& g : t->goal()) used[g.atom.predicate.index()] = 1;
    for (const auto& i : t->interferences()) {
      for (const auto& l : i.edits) {
        used[l.atom.predicate.index()] = 1;
        if (!l.negated) added[l.atom.predicate.index()] = 1;
      }
    }
  }
  for (std::size_t i = 0; i < d.predicates().size(); ++i) {
    const std::string& name = d.predicates()[i].name;
    if (!used[i]) {
      out.warning("W234", fmt::format("predicate '{}' is used nowhere", name), at(d.locations().predicates, i));
    } else if (!tasks.empty() && !added[i]) {
      out.warning(
          "W233",
          fmt::format("predicate '{}' is never made true: no effect adds it and no task's initial state lists it",
                      name),
          at(d.locations().predicates, i));
    }
  }
}

// E235: goals that can never hold, found by grounding each task.
void impossible_goals(const std::vector<domain::TaskPtr>& tasks, domain::Diagnostics& out) {
  for (const auto& t : tasks) {
    engine::GroundingOptions opts;
    opts.may_change = t->interference_atoms();
    auto g = engine::ground(t, opts);
    if (!g) {
      out.append(g.diagnostics());
      continue;
    }
    for (const auto& lit : g->impossible_goals()) {
      SourceRange where;
      for (std::size_t k = 0; k < t->goal().size(); ++k) {
        if (t->goal()[k] == lit) where = at(t->locations().goal, k);
      }
      out.error("E235",
                fmt::format("task '{}': goal '{}' can never hold (no reachable state makes it true)", t->name(),
                            t->to_string(lit)),
                where);
    }
  }
}

}  // namespace

domain::Diagnostics lint_domain(const Domain& d, const std::vector<domain::TaskPtr>& tasks) {
  domain::Diagnostics out;
  unused_groups(d, out);
  declarations_without_parameter(d, out);
  undeclared_operations(d, out);
  idle_predicates(d, tasks, out);
  impossible_goals(tasks, out);
  return out;
}

}  // namespace t2r::tools
