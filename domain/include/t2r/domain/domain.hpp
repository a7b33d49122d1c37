// The typed symbolic domain model: groups, categories, predicates, operation schemas, operation declarations.
//
// Overview: a Domain is immutable once built (use DomainBuilder). Its vocabulary follows the paper's Constraint
// Statement:
//   - a *type* is a category of objects (Apple) or a group (Fruit = {Apple, Pear}). Types form a DAG: a type may belong
//     to several groups and groups may contain groups. The root type `object` (TypeId 0) contains every type that has
//     no declared parent; it is the PDDL `object` type.
//   - an *operation declaration* `Fruit(Pick, Slice)` says which operations the robot may apply to a group's objects.
//   - an *operation schema* gives an operation its typed parameters, precondition and effects.
// Schema formulas use Terms: a variable index (schema parameters are 0..n-1, a forall effect's variables follow them)
// or an object constant of the domain.
//
//   DomainBuilder b("kitchen");
//   TypeId fruit = b.add_type("Fruit");
//   TypeId apple = b.add_type("Apple");
//   b.add_parent(apple, fruit);
//   ...
//   Expected<std::shared_ptr<const Domain>> d = std::move(b).build();
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/ids.hpp"
#include "t2r/domain/names.hpp"
#include "t2r/domain/source.hpp"

namespace t2r::domain {

struct TypeInfo {
  std::string name;
  std::vector<TypeId> parents;   // direct groups this type belongs to (empty only for `object`)
  std::vector<TypeId> children;  // direct members (categories or groups)
};

struct Parameter {
  std::string name;  // without '?' (PDDL variables are printed with it)
  TypeId type;
  friend bool operator==(const Parameter&, const Parameter&) = default;
};

struct Term {
  enum class Kind : std::uint8_t { Variable, Constant };
  Kind kind = Kind::Variable;
  std::uint32_t index = 0;  // variable index, or ObjectId value of a domain constant

  static Term variable(std::uint32_t i) { return {Kind::Variable, i}; }
  static Term constant(ObjectId o) { return {Kind::Constant, o.value}; }
  bool is_variable() const { return kind == Kind::Variable; }
  ObjectId object() const { return ObjectId{index}; }
  friend bool operator==(const Term&, const Term&) = default;
};

struct Literal {
  enum class Kind : std::uint8_t { Atom, Equality };
  Kind kind = Kind::Atom;
  bool negated = false;
  PredicateId predicate;   // Atom
  std::vector<Term> args;  // Atom: the arguments; Equality: exactly two terms
  friend bool operator==(const Literal&, const Literal&) = default;
};

// A condition beyond a conjunction of literals (PDDL's `or`, `imply`, `exists`, `forall`), in negation normal form:
// `not` stands only on literals and `(imply a b)` is `(or (not a) b)`. A quantifier's variables are numbered after
// every variable in scope where it stands (the schema's parameters, an effect's forall variables, the enclosing
// quantifiers' variables), and range over the task's objects of their types.
struct Formula {
  enum class Kind : std::uint8_t { Literal, And, Or, Forall, Exists };
  Kind kind = Kind::Literal;
  Literal literal;              // Literal
  std::vector<Formula> parts;   // And, Or: the operands; Forall, Exists: exactly one, the body
  std::vector<Parameter> vars;  // Forall, Exists
  friend bool operator==(const Formula&, const Formula&) = default;
};

// What kind of formula a connective makes, in the PDDL reader's and writer's words: "or", "exists", ...
const char* connective_name(Formula::Kind k);

// A conjunction of literals and, for ADL conditions, of formulas (each an And, Or, Forall or Exists; a plain literal
// is always in `literals`). Most domains have no formulas: the grounder turns them into conjunctions of ground
// literals, one ground action per alternative of a disjunction (engine/grounding.hpp).
struct Condition {
  std::vector<Literal> literals;
  std::vector<Formula> formulas = {};
  bool empty() const { return literals.empty() && formulas.empty(); }
  friend bool operator==(const Condition&, const Condition&) = default;
};

// Calls f(literal) for every literal of `c`, those inside its formulas included.
template <class F>
void for_each_literal(const Condition& c, F&& f);

// `forall vars when condition: literals` (vars and condition may be empty). Literals are atoms only: a positive one is
// added, a negated one deleted.
struct Effect {
  std::vector<Parameter> forall;  // variables numbered after the schema's parameters
  Condition when;
  std::vector<Literal> literals;
  bool conditional() const { return !forall.empty() || !when.empty(); }
  friend bool operator==(const Effect&, const Effect&) = default;
};

struct Predicate {
  std::string name;
  std::vector<Parameter> params;
  bool derived = false;  // defined by axioms (PDDL's `:derived`), never by an action's effect
};

// `(:derived (head ?x ...) body)`: head(x...) holds in a state exactly when some axiom of the head's predicate has its
// body true there (stratified semantics: a derived predicate may depend on the negation of another only if that one
// lies in a lower stratum). Variables: the head's parameters 0..arity-1, then the variables of the body's outermost
// `exists` (bound like parameters; the head does not show them), then the body's quantifiers as in any Condition.
struct Axiom {
  PredicateId head;
  std::vector<Parameter> params;  // the head's arity first, then the lifted existential variables
  std::size_t arity = 0;
  Condition body;
  std::uint32_t stratum = 0;  // set by DomainBuilder::build(): axioms of lower strata are evaluated first
};

// A numeric function such as PDDL's `(road-length ?a ?b - place)`. Only action costs read functions, and nothing
// changes them: a task's initial state gives their values.
struct Function {
  std::string name;
  std::vector<Parameter> params;
};

struct Schema {
  std::string name;
  std::vector<Parameter> params;
  Condition precondition;
  std::vector<Effect> effects;
  std::uint32_t cost = 1;  // the action's cost when cost_function is none
  FunctionId cost_function =
      FunctionId::none();  // valid: the action costs this function's value at cost_args (Task::action_cost)
  std::vector<Term> cost_args = {};
};

// `Group(Op1, Op2)`: the operations the robot may apply to the group's objects.
struct OperationDeclaration {
  TypeId group;
  std::vector<SchemaId> operations;
};

struct Constant {
  std::string name;
  TypeId type;
};

// Positions of the domain's elements in the file they came from (a side table, absent for built-in models).
struct DomainLocations {
  SourceFilePtr file;
  std::vector<SourceRange> types, predicates, schemas, declarations, constants, functions, axioms;
};

class Domain {
 public:
  static constexpr TypeId object_type() { return TypeId{0}; }

  const std::string& name() const { return m_name; }
  const std::vector<TypeInfo>& types() const { return m_types; }
  const std::vector<Predicate>& predicates() const { return m_predicates; }
  const std::vector<Schema>& schemas() const { return m_schemas; }
  const std::vector<OperationDeclaration>& declarations() const { return m_declarations; }
  const std::vector<Constant>& constants() const { return m_constants; }
  const std::vector<Function>& functions() const { return m_functions; }
  // In the order of their strata (stable within one), so they can be evaluated front to back.
  const std::vector<Axiom>& axioms() const { return m_axioms; }
  bool has_axioms() const { return !m_axioms.empty(); }
  const DomainLocations& locations() const { return m_locations; }

  const TypeInfo& type(TypeId t) const { return m_types[t.index()]; }
  const Predicate& predicate(PredicateId p) const { return m_predicates[p.index()]; }
  const Schema& schema(SchemaId s) const { return m_schemas[s.index()]; }
  const Function& function(FunctionId f) const { return m_functions[f.index()]; }

  // Case-insensitive lookups; none() when absent.
  TypeId find_type(std::string_view name) const { return m_type_names.find(name); }
  PredicateId find_predicate(std::string_view name) const { return m_predicate_names.find(name); }
  SchemaId find_schema(std::string_view name) const { return m_schema_names.find(name); }
  ObjectId find_constant(std::string_view name) const { return m_constant_names.find(name); }
  FunctionId find_function(std::string_view name) const { return m_function_names.find(name); }

  // Is `sub` equal to `super` or (transitively) one of its members?
  bool is_subtype(TypeId sub, TypeId super) const {
    return m_subtype[sub.index() * m_types.size() + super.index()] != 0;
  }
  // Types with no members (the categories objects are instances of), in id order.
  const std::vector<TypeId>& categories() const { return m_categories; }
  // Groups containing `t` (transitively), excluding `object`, in id order.
  std::vector<TypeId> groups_of(TypeId t) const;
  // Operations declared (by an OperationDeclaration) for objects of type t, through any of its groups or itself.
  std::vector<SchemaId> declared_operations(TypeId t) const;
  // Is `op` declared for type t (directly or via a group)? True for every op when the domain declares none.
  bool operation_declared_for(SchemaId op, TypeId t) const;

  // True if no schema effect mentions the predicate and it is not derived: its truth is fixed by the initial state.
  bool is_static(PredicateId p) const { return m_static[p.index()] != 0; }
  bool has_conditional_effects() const;
  bool has_negative_preconditions() const;
  bool has_equality() const;
  // Whether a precondition, effect condition or axiom body has a formula (or, imply, exists, forall); the two above
  // look at axiom bodies too.
  bool has_formulas() const;
  // Whether every action costs 1 (no constant cost other than 1, no cost function).
  bool unit_cost() const;

  std::vector<std::string> type_names() const;
  std::vector<std::string> predicate_names() const;
  std::vector<std::string> schema_names() const;

 private:
  friend class DomainBuilder;
  std::string m_name;
  std::vector<TypeInfo> m_types;
  std::vector<Predicate> m_predicates;
  std::vector<Schema> m_schemas;
  std::vector<OperationDeclaration> m_declarations;
  std::vector<Constant> m_constants;
  std::vector<Function> m_functions;
  std::vector<Axiom> m_axioms;
  DomainLocations m_locations;
  NameTable<TypeId> m_type_names;
  NameTable<PredicateId> m_predicate_names;
  NameTable<SchemaId> m_schema_names;
  NameTable<ObjectId> m_constant_names;
  NameTable<FunctionId> m_function_names;
  std::vector<std::uint8_t> m_subtype;  // |types|^2 reflexive-transitive closure
  std::vector<TypeId> m_categories;
  std::vector<std::uint8_t> m_static;
};

using DomainPtr = std::shared_ptr<const Domain>;

namespace detail {
template <class F>
void for_each_literal(const Formula& f, F& fn) {
  if (f.kind == Formula::Kind::Literal) {
    fn(f.literal);
    return;
  }
  for (const Formula& p : f.parts) for_each_literal(p, fn);
}
}  // namespace detail

template <class F>
void for_each_literal(const Condition& c, F&& f) {
  for (const Literal& l : c.literals) f(l);
  for (const Formula& g : c.formulas) detail::for_each_literal(g, f);
}

// Builds a Domain and checks it: unique names, no type containing itself, arities and parameter types of every
// literal, variables in range, operation declarations naming existing operations. Every finding becomes a
// diagnostic; build() fails if any is an error. Ranges passed to add_* are used for those diagnostics.
class DomainBuilder {
 public:
  explicit DomainBuilder(std::string name, SourceFilePtr file = nullptr);

  // add_* return none() and record a diagnostic on a duplicate name.
  TypeId add_type(std::string_view name, SourceRange where = {});
  // Adds `member` to `group` (idempotent). A cycle is reported by build().
  void add_parent(TypeId member, TypeId group, SourceRange where = {});
  PredicateId add_predicate(Predicate p, SourceRange where = {});
  SchemaId add_schema(Schema s, SourceRange where = {});
  ObjectId add_constant(std::string_view name, TypeId type, SourceRange where = {});
  FunctionId add_function(Function f, SourceRange where = {});
  void add_declaration(OperationDeclaration d, SourceRange where = {});
  // Marks the head's predicate derived. build() checks the body as a precondition, that no effect changes a derived
  // predicate (E213) and that the axioms can be stratified (E214), and orders them by stratum.
  void add_axiom(Axiom a, SourceRange where = {});

  // Lookups during building (case-insensitive).
  TypeId find_type(std::string_view name) const { return m_domain->find_type(name); }
  PredicateId find_predicate(std::string_view name) const { return m_domain->find_predicate(name); }
  SchemaId find_schema(std::string_view name) const { return m_domain->find_schema(name); }
  ObjectId find_constant(std::string_view name) const { return m_domain->find_constant(name); }
  FunctionId find_function(std::string_view name) const { return m_domain->find_function(name); }
  const Domain& partial() const { return *m_domain; }
  // Replaces a schema added earlier (parsers add schemas first so declarations can name them, then fill them in).
  void set_schema(SchemaId id, Schema s);
  // Completes the type hierarchy now instead of in build(): types without a group join `object`, and partial() answers
  // is_subtype() and categories(). Returns false after reporting a cycle (E202), which build() does not repeat. No type
  // or parent may be added afterwards. For readers that stop before reading formulas over a broken hierarchy.
  bool seal_types();

  Diagnostics& diagnostics() { return m_diags; }
  Expected<DomainPtr> build() &&;

 private:
  void check_axioms();
  std::shared_ptr<Domain> m_domain;
  Diagnostics m_diags;
  std::vector<std::pair<std::pair<TypeId, TypeId>, SourceRange>> m_parent_edges;
  bool m_sealed = false;
  bool m_cyclic = false;
};

}  // namespace t2r::domain
