// Strong integer ids for the model's tables.
//
// Overview: every table of the model (types, objects, predicates, operation schemas, ground atoms, ground actions) is a
// vector indexed by a strong id. Ids of different tables do not mix: passing an ObjectId where an AtomId is expected
// does not compile. Each id type has a `none()` sentinel.
//
//   t2r::domain::ObjectId apple = task.find_object("Apple");
//   if (apple == t2r::domain::ObjectId::none()) { ... }
#pragma once

#include <cstdint>
#include <functional>
#include <limits>

namespace t2r::domain {

template <class Tag>
struct Id {
  using value_type = std::uint32_t;
  value_type value = std::numeric_limits<value_type>::max();

  constexpr Id() = default;
  constexpr explicit Id(value_type v) : value(v) {}
  static constexpr Id none() { return Id{}; }
  constexpr bool valid() const { return value != std::numeric_limits<value_type>::max(); }
  constexpr std::size_t index() const { return value; }
  friend constexpr bool operator==(Id a, Id b) = default;
  friend constexpr auto operator<=>(Id a, Id b) = default;
};

struct TypeTag;
struct ObjectTag;
struct PredicateTag;
struct SchemaTag;
struct AtomTag;
struct ActionTag;
struct FunctionTag;

using TypeId = Id<TypeTag>;            // a category or a group (a PDDL type)
using ObjectId = Id<ObjectTag>;        // an object of a task (domain constants come first)
using PredicateId = Id<PredicateTag>;  // a predicate of a domain
using SchemaId = Id<SchemaTag>;        // an operation schema of a domain
using AtomId = Id<AtomTag>;            // a ground fluent atom of a grounded task (a bit of the state)
using ActionId = Id<ActionTag>;        // a ground action of a grounded task
using FunctionId = Id<FunctionTag>;    // a numeric function of a domain (read by action costs)

}  // namespace t2r::domain

template <class Tag>
struct std::hash<t2r::domain::Id<Tag>> {
  std::size_t operator()(t2r::domain::Id<Tag> id) const noexcept { return std::hash<std::uint32_t>{}(id.value); }
};
