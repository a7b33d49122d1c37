// Models built in code for the planner tests: blocksworld, a fridge domain with conditional effects, and tiny
// unsolvable tasks.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "t2r/domain/domain.hpp"
#include "t2r/domain/task.hpp"
#include "t2r_test/models.hpp"

namespace t2r_test {

// The 4-operator blocksworld (pick-up, put-down, stack, unstack) with a hand.
inline DomainPtr blocksworld_domain() {
  DomainBuilder b("blocksworld");
  TypeId block = b.add_type("Block");
  PredicateId on = b.add_predicate({"on", {{"x", block}, {"y", block}}});
  PredicateId ontable = b.add_predicate({"ontable", {{"x", block}}});
  PredicateId clear = b.add_predicate({"clear", {{"x", block}}});
  PredicateId handempty = b.add_predicate({"handempty", {}});
  PredicateId holding = b.add_predicate({"holding", {{"x", block}}});
  b.add_schema({"pick-up",
                {{"x", block}},
                {{atom(clear, {v(0)}), atom(ontable, {v(0)}), atom(handempty, {})}},
                {Effect{{},
                        {},
                        {atom(holding, {v(0)}), atom(ontable, {v(0)}, true), atom(clear, {v(0)}, true),
                         atom(handempty, {}, true)}}}});
  b.add_schema(
      {"put-down",
       {{"x", block}},
       {{atom(holding, {v(0)})}},
       {Effect{
           {}, {}, {atom(ontable, {v(0)}), atom(clear, {v(0)}), atom(handempty, {}), atom(holding, {v(0)}, true)}}}});
  b.add_schema({"stack",
                {{"x", block}, {"y", block}},
                {{atom(holding, {v(0)}), atom(clear, {v(1)}), equality(v(0), v(1), true)}},
                {Effect{{},
                        {},
                        {atom(on, {v(0), v(1)}), atom(clear, {v(0)}), atom(handempty, {}), atom(holding, {v(0)}, true),
                         atom(clear, {v(1)}, true)}}}});
  b.add_schema({"unstack",
                {{"x", block}, {"y", block}},
                {{atom(on, {v(0), v(1)}), atom(clear, {v(0)}), atom(handempty, {}), equality(v(0), v(1), true)}},
                {Effect{{},
                        {},
                        {atom(holding, {v(0)}), atom(clear, {v(1)}), atom(on, {v(0), v(1)}, true),
                         atom(clear, {v(0)}, true), atom(handempty, {}, true)}}}});
  return std::move(b).build().value();
}

// Towers listed bottom to top, e.g. {{"A", "C"}, {"B"}}: C on A, A and B on the table.
using Towers = std::vector<std::vector<std::string>>;

inline TaskPtr blocksworld_task(const std::string& name, const std::vector<std::string>& blocks, const Towers& init,
                                const Towers& goal) {
  DomainPtr d = blocksworld_domain();
  TaskBuilder b(d, name);
  for (const auto& x : blocks) b.add_object(x, d->find_type("Block"));
  PredicateId on = d->find_predicate("on"), ontable = d->find_predicate("ontable"), clear = d->find_predicate("clear");
  b.add_init({d->find_predicate("handempty"), {}});
  for (const auto& t : init) {
    for (std::size_t i = 0; i < t.size(); ++i) {
      ObjectId x = b.find_object(t[i]);
      if (i == 0)
        b.add_init({ontable, {x}});
      else
        b.add_init({on, {x, b.find_object(t[i - 1])}});
      if (i + 1 == t.size()) b.add_init({clear, {x}});
    }
  }
  for (const auto& t : goal) {
    for (std::size_t i = 1; i < t.size(); ++i)
      b.add_goal({false, {on, {b.find_object(t[i]), b.find_object(t[i - 1])}}});
  }
  return std::move(b).build().value();
}

// A kitchen-like domain with conditional effects: closing the fridge cools everything inside it.
//   open(f): requires not opened(f); closing: forall x: Food when in(x, f): cold(x).
inline DomainPtr fridge_domain() {
  DomainBuilder b("fridge");
  TypeId food = b.add_type("Food");
  TypeId fridge = b.add_type("Fridge");
  PredicateId opened = b.add_predicate({"opened", {{"f", fridge}}});
  PredicateId in = b.add_predicate({"in", {{"x", food}, {"f", fridge}}});
  PredicateId ontable = b.add_predicate({"ontable", {{"x", food}}});
  PredicateId holding = b.add_predicate({"holding", {{"x", food}}});
  PredicateId handempty = b.add_predicate({"handempty", {}});
  PredicateId cold = b.add_predicate({"cold", {{"x", food}}});
  b.add_schema({"open", {{"f", fridge}}, {{atom(opened, {v(0)}, true)}}, {Effect{{}, {}, {atom(opened, {v(0)})}}}});
  b.add_schema({"close",
                {{"f", fridge}},
                {{atom(opened, {v(0)})}},
                {Effect{{}, {}, {atom(opened, {v(0)}, true)}},
                 Effect{{{"x", food}}, {{atom(in, {v(1), v(0)})}}, {atom(cold, {v(1)})}}}});
  b.add_schema({"pick",
                {{"x", food}},
                {{atom(ontable, {v(0)}), atom(handempty, {})}},
                {Effect{{}, {}, {atom(holding, {v(0)}), atom(ontable, {v(0)}, true), atom(handempty, {}, true)}}}});
  b.add_schema({"put",
                {{"x", food}, {"f", fridge}},
                {{atom(holding, {v(0)}), atom(opened, {v(1)})}},
                {Effect{{}, {}, {atom(in, {v(0), v(1)}), atom(handempty, {}), atom(holding, {v(0)}, true)}}}});
  return std::move(b).build().value();
}

// `on_table` foods start on the table, `inside` ones in the open-or-closed fridge; the goal: all cold, fridge closed.
inline TaskPtr fridge_task(std::vector<std::string> on_table, std::vector<std::string> inside, bool fridge_open) {
  DomainPtr d = fridge_domain();
  TaskBuilder b(d, "cool");
  ObjectId f = b.add_object("Fridge", d->find_type("Fridge"));
  b.add_init({d->find_predicate("handempty"), {}});
  if (fridge_open) b.add_init({d->find_predicate("opened"), {f}});
  for (const auto& x : on_table) {
    ObjectId o = b.add_object(x, d->find_type("Food"));
    b.add_init({d->find_predicate("ontable"), {o}});
    b.add_goal({false, {d->find_predicate("cold"), {o}}});
  }
  for (const auto& x : inside) {
    ObjectId o = b.add_object(x, d->find_type("Food"));
    b.add_init({d->find_predicate("in"), {o, f}});
    b.add_goal({false, {d->find_predicate("cold"), {o}}});
  }
  b.add_goal({true, {d->find_predicate("opened"), {f}}});
  return std::move(b).build().value();
}

// p --a--> q and p --b--> r, both consuming p: the goal q and r is relaxed-reachable but unsolvable.
inline TaskPtr fork_task() {
  DomainBuilder db("fork");
  PredicateId p = db.add_predicate({"p", {}});
  PredicateId q = db.add_predicate({"q", {}});
  PredicateId r = db.add_predicate({"r", {}});
  db.add_schema({"a", {}, {{atom(p, {})}}, {Effect{{}, {}, {atom(q, {}), atom(p, {}, true)}}}});
  db.add_schema({"b", {}, {{atom(p, {})}}, {Effect{{}, {}, {atom(r, {}), atom(p, {}, true)}}}});
  DomainPtr d = std::move(db).build().value();
  TaskBuilder b(d, "fork");
  b.add_init({p, {}});
  b.add_goal({false, {q, {}}});
  b.add_goal({false, {r, {}}});
  return std::move(b).build().value();
}

}  // namespace t2r_test
