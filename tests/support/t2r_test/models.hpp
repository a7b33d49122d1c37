// Small models built in code, for tests that must not depend on a parser.
#pragma once

#include <string>

#include <fmt/format.h>

#include "t2r/domain/domain.hpp"
#include "t2r/domain/task.hpp"

namespace t2r_test {

using namespace t2r::domain;

inline Literal atom(PredicateId p, std::vector<Term> args, bool negated = false) {
  return Literal{Literal::Kind::Atom, negated, p, std::move(args)};
}
inline Literal equality(Term a, Term b, bool negated = false) {
  return Literal{Literal::Kind::Equality, negated, PredicateId::none(), {a, b}};
}
inline Term v(std::uint32_t i) { return Term::variable(i); }

// The standard two-gripper domain (rooms, balls, grippers), typed.
inline DomainPtr gripper_domain() {
  DomainBuilder b("gripper");
  TypeId room = b.add_type("Room");
  TypeId ball = b.add_type("Ball");
  TypeId gripper = b.add_type("Gripper");
  PredicateId at_robby = b.add_predicate({"at-robby", {{"r", room}}});
  PredicateId at = b.add_predicate({"at", {{"b", ball}, {"r", room}}});
  PredicateId free = b.add_predicate({"free", {{"g", gripper}}});
  PredicateId carry = b.add_predicate({"carry", {{"b", ball}, {"g", gripper}}});
  Schema move{"move",
              {{"from", room}, {"to", room}},
              {{atom(at_robby, {v(0)}), equality(v(0), v(1), true)}},
              {Effect{{}, {}, {atom(at_robby, {v(1)}), atom(at_robby, {v(0)}, true)}}}};
  Schema pick{"pick",
              {{"b", ball}, {"r", room}, {"g", gripper}},
              {{atom(at, {v(0), v(1)}), atom(at_robby, {v(1)}), atom(free, {v(2)})}},
              {Effect{{}, {}, {atom(carry, {v(0), v(2)}), atom(at, {v(0), v(1)}, true), atom(free, {v(2)}, true)}}}};
  Schema drop{"drop",
              {{"b", ball}, {"r", room}, {"g", gripper}},
              {{atom(carry, {v(0), v(2)}), atom(at_robby, {v(1)})}},
              {Effect{{}, {}, {atom(at, {v(0), v(1)}), atom(free, {v(2)}), atom(carry, {v(0), v(2)}, true)}}}};
  b.add_schema(move);
  b.add_schema(pick);
  b.add_schema(drop);
  auto d = std::move(b).build();
  return d.value();
}

// n balls in room A, goal: all in room B. Optimal length for even n is 3n - 1 (n >= 2).
inline TaskPtr gripper_task(std::size_t n) {
  DomainPtr d = gripper_domain();
  TaskBuilder b(d, fmt::format("gripper-{}", n));
  ObjectId a = b.add_object("A", d->find_type("Room"));
  ObjectId bb = b.add_object("B", d->find_type("Room"));
  ObjectId l = b.add_object("Left", d->find_type("Gripper"));
  ObjectId r = b.add_object("Right", d->find_type("Gripper"));
  b.add_init({d->find_predicate("at-robby"), {a}});
  b.add_init({d->find_predicate("free"), {l}});
  b.add_init({d->find_predicate("free"), {r}});
  for (std::size_t i = 0; i < n; ++i) {
    ObjectId ball = b.add_object(fmt::format("Ball{}", i + 1), d->find_type("Ball"));
    b.add_init({d->find_predicate("at"), {ball, a}});
    b.add_goal({false, {d->find_predicate("at"), {ball, bb}}});
  }
  return std::move(b).build().value();
}

}  // namespace t2r_test
