// Private to the PDDL reader: the syntax tree of a PDDL domain or problem, one part per section.
//
// Overview: read_domain / read_problem (pddl_read.cpp) turn the S-expressions into this tree and report what is wrong
// with the file as a whole (its `define`, sections, requirements); pddl_domain_resolver.cpp and
// pddl_problem_resolver.cpp resolve it over DomainBuilder / TaskBuilder (pddl_resolve.hpp). Names keep their spelling
// and position. What the reader finds malformed inside a part is kept with the part (`findings`) and reported when the
// resolver reaches it, so the diagnostics come in the order of one reading of the file.
//
// Conditions, effects, facts and goals are Formula trees that keep every connective (and, or, not, imply, exists,
// forall, when) whatever the resolver accepts of them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pddl_sexpr.hpp"
#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/source.hpp"

namespace t2r::translators::pddl {

struct Name {
  std::string text;  // the author's spelling; variables keep their '?'
  domain::SourceRange range;
};

// What follows '-' in a typed list.
struct TypeRef {
  enum class Kind {
    Object,     // nothing written: `object`
    Named,      // `- ball` (also `- object`)
    Either,     // `- (either a b)`: the group `either_name` stands for it
    Malformed,  // any other list, a variable or '-' (reported with the typed list)
  };
  Kind kind = Kind::Object;
  Name name;                // Named: the type; Either: the whole expression's range
  std::string either_name;  // Either
};

struct TypedName {
  Name name;
  TypeRef type;
};

struct TypedList {
  std::vector<TypedName> names;
  domain::Diagnostics findings;  // malformed entries, skipped in `names`
};

// An argument: a name, or a list where a name must stand.
struct Term {
  bool list = false;
  Name name;  // atom: its spelling; list: how messages show the list, '(at ...)', and its range
};

struct Formula {
  enum class Kind {
    Word,    // an atom where a list should be (`head` holds it)
    Empty,   // `()`
    Nested,  // a list whose first item is a list
    And,
    Or,
    Not,
    Imply,
    Exists,
    Forall,
    When,
    Increase,  // (increase (total-cost) N)
    Equal,     // (= a b), also a function value `(= (f a) 5)`
    Atom,      // (p t...), any other word first
  };
  Kind kind = Kind::Empty;
  Name head;  // Word: the atom; a list with a word first: that word
  domain::SourceRange range;
  std::size_t items = 0;          // the list's length, head included
  std::vector<Term> args;         // the items after the head, as terms
  std::vector<Formula> parts;     // the same items as formulas (the operands of and/or/not/imply/when, ...)
  std::optional<TypedList> vars;  // Exists/Forall whose second item is a list

  bool is_list() const { return kind != Kind::Word; }
  // A list with a word first, the shape a literal has.
  bool has_head() const { return kind != Kind::Word && kind != Kind::Empty && kind != Kind::Nested; }
  // A list whose first item is `lower` (case-insensitive).
  bool head_is(std::string_view lower) const;
  // For "found ..." messages: 'word', '()', '(at ...)' or "a nested list".
  std::string shown() const;
};

// `(either a b c)` outside :types: a group made of its members, in the order the reader found them.
struct Either {
  std::string name;
  domain::SourceRange range;
  std::vector<std::optional<Name>> members;  // nullopt: a list, not a name (reported with its typed list)
};

struct PredicateDecl {
  domain::Diagnostics findings;
  bool ok = false;  // false: malformed, only findings
  Name name;
  domain::SourceRange range;
  TypedList params;
};

struct FunctionDecl {
  domain::Diagnostics findings;
  bool ok = false;
  Name name;
  TypedList params;
};

struct Action {
  domain::Diagnostics name_findings;  // reported while the names are declared
  bool named = false;
  Name name;
  domain::Diagnostics findings;  // its parts, then its parameter list
  TypedList params;
  std::optional<Formula> precondition, effect;
  const char* precondition_word = "precondition";  // how messages name the precondition (an axiom's: "body")
};

// `(:derived (head ?x - t ...) body)`: read as an action whose parameters are the head's and whose precondition is
// the body (`action.name` is the head's predicate).
struct Derived {
  domain::SourceRange range;
  Action action;
};

struct DomainAst {
  std::string name;
  std::vector<Pragma> pragmas;
  bool action_costs = false;  // `:action-costs` in :requirements
  bool total_cost = false;    // `(total-cost)` in :functions
  std::vector<TypedList> types;
  std::vector<TypedList> constants;
  std::vector<PredicateDecl> predicates;
  std::vector<FunctionDecl> functions;
  std::vector<Either> eithers;
  std::vector<Action> actions;
  std::vector<Derived> derived;
};

struct ProblemAst {
  std::string name;
  std::optional<std::string> directive;
  std::vector<std::string> type_predicates;  // lower case
  std::optional<TypedList> objects;
  // The :init facts as read, each made a Formula (read_formula) only when the resolver comes to it: a large :init is
  // most of a problem file, and its facts' trees would take several times the memory of the file.
  std::vector<SExpr> init;
  enum class Goal { Missing, Malformed, Given } goal_kind = Goal::Missing;
  Formula goal;
  domain::SourceRange define_range, goal_range;
};

// Null when the file is not a domain (or problem) at all; the diagnostics say why. Otherwise `diags` holds what is
// wrong with the file as a whole and the tree holds everything else.
std::optional<DomainAst> read_domain(const domain::SourceFilePtr& file, domain::Diagnostics& diags);
std::optional<ProblemAst> read_problem(const domain::SourceFilePtr& file, std::string_view domain_name,
                                       domain::Diagnostics& diags);

// `e` of `file` as a formula; what is malformed inside it is kept with it (the `findings` of its typed lists).
Formula read_formula(const domain::SourceFilePtr& file, const SExpr& e);

// Appends `findings` to `diags`.
void report(const domain::Diagnostics& findings, domain::Diagnostics& diags);
// How messages show a term: 'ball1' or '(at ...)'.
std::string shown(const Term& t);
// Case-insensitive comparison of a name with a lower-case word.
bool is_word(const Name& n, std::string_view lower);
// A whole number such as an action cost, or none.
std::optional<std::uint32_t> whole_number(std::string_view text);

}  // namespace t2r::translators::pddl
