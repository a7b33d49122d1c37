// Private to the native reader: the syntax trees of a domain and a task file (native_parser.cpp reads them) and their
// resolution over DomainBuilder / TaskBuilder (native_resolver.cpp). Names keep their spelling and position.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/domain.hpp"
#include "t2r/domain/source.hpp"
#include "t2r/domain/task.hpp"

namespace t2r::translators::native {

using domain::SourceRange;

struct Name {
  std::string text;
  SourceRange range;
};

struct TypedName {
  Name name;
  std::optional<Name> type;  // absent: `object`
};

struct LiteralAst {
  enum class Kind { Atom, Equality } kind = Kind::Atom;
  bool negated = false;
  Name predicate;          // Atom
  std::vector<Name> args;  // Atom: arguments; Equality: the two terms
  SourceRange range;
};

struct EffectAst {
  std::vector<TypedName> forall;
  std::vector<LiteralAst> when;
  std::vector<LiteralAst> literals;
};

struct OperationAst {
  Name name;
  std::vector<TypedName> params;
  std::vector<LiteralAst> requires_;
  std::vector<EffectAst> effects;
  std::uint32_t cost = 1;
};

struct GroupAst {
  Name name;
  std::vector<Name> members;
};

struct DeclarationAst {
  Name group;
  std::vector<Name> operations;
  SourceRange range;
};

struct PredicateAst {
  Name name;
  std::vector<TypedName> params;
};

struct ConstantAst {
  Name name;
  Name type;
};

struct DomainAst {
  Name name;
  // Group lines and `category` lines in file order: types are created in this order, then the members of groups
  // that are declared nowhere else, in order of appearance (the printer relies on this to be a fixed point).
  struct TypeStatement {
    bool group = false;
    std::size_t index = 0;  // into groups or categories
  };
  std::vector<TypeStatement> type_statements;
  std::vector<GroupAst> groups;
  std::vector<Name> categories;
  std::vector<ConstantAst> constants;
  std::vector<PredicateAst> predicates;
  std::vector<DeclarationAst> declarations;
  std::vector<OperationAst> operations;
};

struct ObjectAst {
  Name name;
  std::optional<Name> type;
};

struct InterferenceAst {
  Name name;
  std::optional<std::size_t> step;
  SourceRange step_range;
  std::optional<std::vector<LiteralAst>> when;
  SourceRange when_range;
  std::optional<std::string> says;
  std::optional<domain::Interference::Label> label;
  bool unseen = false;
  std::vector<LiteralAst> effects;
};

struct TaskAst {
  Name name;
  std::optional<Name> domain;
  std::optional<std::string> directive;
  std::vector<ObjectAst> objects;
  std::vector<LiteralAst> init;
  std::vector<LiteralAst> goal;
  std::vector<InterferenceAst> interferences;
};

domain::Expected<domain::DomainPtr> resolve_domain(DomainAst& ast, const domain::SourceFilePtr& file);
domain::Expected<domain::TaskPtr> resolve_task(TaskAst& ast, const domain::SourceFilePtr& file,
                                               const domain::DomainPtr& dom);

}  // namespace t2r::translators::native
