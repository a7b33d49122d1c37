// A planning task over a Domain: objects, initial state, goal and the directive in words.
//
// Overview: a Task is immutable once built (TaskBuilder). Its objects are the domain's constants (first, same ids)
// followed by the task's own objects, each an instance of one type. The initial state is closed-world: listed atoms
// are true, all others false. The goal is a conjunction of ground literals (negative goals allowed).
//
//   TaskBuilder b(domain, "wash_lettuce");
//   ObjectId lettuce = b.add_object("Lettuce", domain->find_type("Lettuce"));
//   b.add_init(GroundAtom{domain->find_predicate("in"), {lettuce, fridge}});
//   b.add_goal(GroundLiteral{false, GroundAtom{clean, {lettuce}}});
//   Expected<TaskPtr> task = std::move(b).build();
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/domain/domain.hpp"
#include "t2r/domain/ids.hpp"

namespace t2r::domain {

struct Object {
  std::string name;
  TypeId type;
};

struct GroundAtom {
  PredicateId predicate;
  std::vector<ObjectId> args;
  friend bool operator==(const GroundAtom&, const GroundAtom&) = default;
  friend auto operator<=>(const GroundAtom&, const GroundAtom&) = default;
};

struct GroundAtomHash {
  std::size_t operator()(const GroundAtom& a) const noexcept;
};

struct GroundLiteral {
  bool negated = false;
  GroundAtom atom;
  friend bool operator==(const GroundLiteral&, const GroundLiteral&) = default;
};

// A scheduled environment change (a human interference): literal edits applied to the world state when the trigger
// fires, the sentence E_t that describes it, and the type the task author intends.
struct Interference {
  enum class Trigger { AtStep, WhenHolds };
  enum class Label { Unlabelled, NoneImpactful, Facilitative, Obstructive };
  std::string name;
  Trigger trigger = Trigger::AtStep;
  std::size_t step = 0;                  // AtStep: fires before executing the plan's step with this 0-based index
  std::vector<GroundLiteral> condition;  // WhenHolds: fires the first time all hold
  std::vector<GroundLiteral> edits;      // positive: made true, negated: made false
  std::string sentence;                  // "Someone made the Lettuce dirty again."
  Label label = Label::Unlabelled;
  bool unseen = false;  // involves objects or attributes the baselines' models do not declare
};

// `(= (road-length a b) 5)`: a function's value in the task (functions are static: only action costs read them).
struct FunctionValue {
  FunctionId function;
  std::vector<ObjectId> args;
  std::uint32_t value = 0;
};

struct TaskLocations {
  SourceFilePtr file;
  std::vector<SourceRange> objects;  // indexed by ObjectId (constants: invalid)
  std::vector<SourceRange> init;     // indexed like Task::init()
  std::vector<SourceRange> goal;     // indexed like Task::goal()
  std::vector<SourceRange> interferences;
  std::vector<SourceRange> function_values;  // indexed like Task::function_values()
};

class Task {
 public:
  const std::string& name() const { return m_name; }
  const DomainPtr& domain_ptr() const { return m_domain; }
  const Domain& domain() const { return *m_domain; }
  const std::string& directive() const { return m_directive; }
  const std::vector<Object>& objects() const { return m_objects; }
  const Object& object(ObjectId o) const { return m_objects[o.index()]; }
  const std::vector<GroundAtom>& init() const { return m_init; }
  const std::vector<GroundLiteral>& goal() const { return m_goal; }
  const std::vector<Interference>& interferences() const { return m_interferences; }
  const std::vector<FunctionValue>& function_values() const { return m_function_values; }
  // The value the task gives function f at args; none when it gives none (PDDL: undefined).
  std::optional<std::uint32_t> function_value(FunctionId f, const std::vector<ObjectId>& args) const;
  // What the action schema(args) costs: the schema's constant cost, or its cost function's value at the arguments;
  // none when that value is undefined (the action can then not be applied).
  std::optional<std::uint32_t> action_cost(SchemaId schema, const std::vector<ObjectId>& args) const;
  // Every atom an interference may set or clear (for GroundingOptions::may_change).
  std::vector<GroundAtom> interference_atoms() const;
  const TaskLocations& locations() const { return m_locations; }

  ObjectId find_object(std::string_view name) const { return m_object_names.find(name); }
  std::vector<std::string> object_names() const;
  // Objects whose type is `t` or one of its (transitive) members, in id order.
  std::vector<ObjectId> objects_of(TypeId t) const;
  bool is_of_type(ObjectId o, TypeId t) const { return m_domain->is_subtype(m_objects[o.index()].type, t); }

  // `in(Lettuce, Fridge)`: the paper's notation, with the author's spelling of names.
  std::string to_string(const GroundAtom& a) const;
  std::string to_string(const GroundLiteral& l) const;

 private:
  friend class TaskBuilder;
  std::string m_name;
  DomainPtr m_domain;
  std::string m_directive;
  std::vector<Object> m_objects;
  std::vector<GroundAtom> m_init;
  std::vector<GroundLiteral> m_goal;
  std::vector<Interference> m_interferences;
  std::vector<FunctionValue> m_function_values;
  std::map<std::pair<FunctionId, std::vector<ObjectId>>, std::uint32_t> m_function_index;  // -> value
  TaskLocations m_locations;
  NameTable<ObjectId> m_object_names;
};

using TaskPtr = std::shared_ptr<const Task>;

// Builds a Task and checks it: unique object names (also against constants), types that exist, init, goal and
// interference atoms with the predicate's arity and argument types, unique interference names. Duplicate init atoms
// are merged.
class TaskBuilder {
 public:
  TaskBuilder(DomainPtr domain, std::string name, SourceFilePtr file = nullptr);

  void set_directive(std::string text) { m_task->m_directive = std::move(text); }
  ObjectId add_object(std::string_view name, TypeId type, SourceRange where = {});
  void add_init(GroundAtom atom, SourceRange where = {});
  void add_goal(GroundLiteral literal, SourceRange where = {});
  void add_interference(Interference i, SourceRange where = {});
  // Checks arity and argument types; the same value twice is merged, two different values are an error (E201).
  void add_function_value(FunctionValue v, SourceRange where = {});

  ObjectId find_object(std::string_view name) const { return m_task->find_object(name); }
  const Domain& domain() const { return *m_task->m_domain; }
  const Task& partial() const { return *m_task; }
  Diagnostics& diagnostics() { return m_diags; }
  Expected<TaskPtr> build() &&;

 private:
  bool check_atom(const GroundAtom& a, const SourceRange& where);
  // `kind` is "predicate" or "function"; messages say "predicate 'at' takes ..." and "argument 1 of 'at' ...".
  bool check_args(std::string_view kind, const std::string& name, const std::vector<Parameter>& params,
                  const std::vector<ObjectId>& args, const SourceRange& where);
  std::shared_ptr<Task> m_task;
  Diagnostics m_diags;
};

}  // namespace t2r::domain
