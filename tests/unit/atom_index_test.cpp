#include <catch2/catch.hpp>

#include <map>
#include <random>

#include "t2r/domain/atom_index.hpp"
#include "t2r/domain/task.hpp"
#include "t2r_test/models.hpp"

using namespace t2r::domain;

namespace {

GroundAtom make_atom(std::uint32_t predicate, std::vector<std::uint32_t> args) {
  GroundAtom a{PredicateId{predicate}, {}};
  for (std::uint32_t x : args) a.args.push_back(ObjectId{x});
  return a;
}

// Atoms drawn from few predicates and objects, so that many repeat.
std::vector<GroundAtom> random_atoms(std::size_t n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<GroundAtom> out;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t arity = rng() % 4;
    std::vector<std::uint32_t> args;
    for (std::uint32_t k = 0; k < arity; ++k) args.push_back(rng() % 40);
    out.push_back(make_atom(rng() % 3, args));
  }
  return out;
}

}  // namespace

TEST_CASE("an atom index gives the first position of each atom and none for the others") {
  // 20,000 atoms into an index that starts empty (it grows many times) and one that is reserved up front.
  const auto atoms = random_atoms(20000, 7);
  auto at = [&](std::uint32_t i) -> const GroundAtom& { return atoms[i]; };
  for (bool reserved : {false, true}) {
    AtomIndex index;
    if (reserved) index.reserve(atoms.size());
    std::map<GroundAtom, std::uint32_t> first;
    for (std::uint32_t i = 0; i < atoms.size(); ++i) {
      const std::uint32_t expected = first.emplace(atoms[i], i).first->second;
      REQUIRE(index.insert(i, at) == expected);
    }
    CHECK(index.size() == first.size());
    CHECK(first.size() < atoms.size());  // the draw repeats atoms, so duplicates were met
    for (const auto& [atom, position] : first) REQUIRE(index.find(atom, at) == position);
    CHECK(index.find(make_atom(5, {1}), at) == AtomIndex::none);           // a predicate never drawn
    CHECK(index.find(make_atom(0, {1, 2, 3, 4}), at) == AtomIndex::none);  // an arity never drawn
    index.clear();
    CHECK(index.size() == 0);
    CHECK(index.find(atoms[0], at) == AtomIndex::none);
  }
}

TEST_CASE("an atom set keeps each atom once in the order first inserted") {
  AtomSet set;
  CHECK_FALSE(set.contains(make_atom(0, {})));
  CHECK(set.insert(make_atom(1, {2, 3})));
  CHECK(set.insert(make_atom(0, {})));
  CHECK_FALSE(set.insert(make_atom(1, {2, 3})));
  CHECK(set.insert(make_atom(1, {3, 2})));  // the order of the arguments matters
  CHECK(set.size() == 3);
  CHECK(set.atoms() == std::vector<GroundAtom>{make_atom(1, {2, 3}), make_atom(0, {}), make_atom(1, {3, 2})});
  CHECK(set.contains(make_atom(1, {3, 2})));
  CHECK_FALSE(set.contains(make_atom(1, {2})));
  AtomSet copy = set;  // the index holds positions, not pointers: a copy answers for its own atoms
  set = AtomSet{};
  CHECK(copy.contains(make_atom(0, {})));
  CHECK_FALSE(set.contains(make_atom(0, {})));
}

TEST_CASE("a task merges repeated init atoms at their first position and warns once per contradicting goal literal") {
  DomainPtr d = t2r_test::gripper_domain();
  TaskBuilder b(d, "t");
  const PredicateId at_robby = d->find_predicate("at-robby"), at = d->find_predicate("at");
  ObjectId a = b.add_object("A", d->find_type("Room"));
  ObjectId room_b = b.add_object("B", d->find_type("Room"));
  ObjectId ball = b.add_object("Ball1", d->find_type("Ball"));
  auto file = make_source("p.pddl", std::string(100, ' '));
  auto where = [&](std::uint32_t offset) { return SourceRange{file, offset, offset + 1}; };
  b.add_init({at, {ball, a}}, where(1));
  b.add_init({at_robby, {a}}, where(2));
  b.add_init({at, {ball, a}}, where(3));
  b.add_init({at_robby, {room_b}}, where(4));
  b.add_init({at_robby, {a}}, where(5));
  b.add_goal({false, {at, {ball, room_b}}}, where(10));
  b.add_goal({false, {at, {ball, room_b}}}, where(11));  // repeated: no warning
  b.add_goal({true, {at, {ball, room_b}}}, where(12));   // contradicts: warned here
  b.add_goal({true, {at_robby, {a}}}, where(13));
  b.add_goal({false, {at, {ball, room_b}}}, where(14));  // contradicts the negation at 12: warned again
  auto t = std::move(b).build();
  REQUIRE(t.ok());
  const Task& task = *t.value();
  REQUIRE(task.init().size() == 3);
  CHECK(task.to_string(task.init()[0]) == "at(Ball1, A)");
  CHECK(task.to_string(task.init()[1]) == "at-robby(A)");
  CHECK(task.to_string(task.init()[2]) == "at-robby(B)");
  REQUIRE(task.locations().init.size() == 3);
  CHECK(task.locations().init[0].begin == 1);
  CHECK(task.locations().init[1].begin == 2);
  CHECK(task.locations().init[2].begin == 4);
  std::vector<std::uint32_t> warned_at;
  for (const auto& diag : t.diagnostics().items()) {
    CHECK(diag.code == "W211");
    warned_at.push_back(diag.range.begin);
  }
  CHECK(warned_at == std::vector<std::uint32_t>{12, 14});
}
