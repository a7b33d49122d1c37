#include <algorithm>
#include <deque>
#include <unordered_set>

#include <catch2/catch.hpp>

#include "t2r/engine/grounding.hpp"
#include "t2r/engine/search/state_registry.hpp"
#include "t2r/engine/search/successor_generator.hpp"
#include "t2r_test/models.hpp"
#include "t2r_test/search_models.hpp"

using namespace t2r::engine;
using namespace t2r::engine::search;

namespace {

// Breadth-first over the first `limit` reachable states, comparing the generator with the plain scan at each.
std::size_t compare_generator(const GroundedTask& g, std::size_t limit) {
  SuccessorGenerator gen(g);
  std::unordered_set<State, StateHash> seen;
  std::deque<State> queue{g.initial_state()};
  seen.insert(g.initial_state());
  std::vector<ActionId> ops;
  std::size_t checked = 0;
  while (!queue.empty() && checked < limit) {
    State s = queue.front();
    queue.pop_front();
    gen.applicable(s, ops);
    if (gen.linear()) {  // the flat scan reports descending ids (the searches' tie order depends on it)
      REQUIRE(std::is_sorted(ops.begin(), ops.end(), [](ActionId x, ActionId y) { return x.value > y.value; }));
    }
    std::vector<ActionId> sorted = ops;
    std::sort(sorted.begin(), sorted.end());
    REQUIRE(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());
    REQUIRE(sorted == g.applicable_actions(s));
    ++checked;
    for (ActionId a : ops) {
      State t = g.successor(s, a);
      if (seen.insert(t).second) queue.push_back(t);
    }
  }
  return checked;
}

}  // namespace

TEST_CASE("the successor generator finds exactly the applicable actions") {
  SECTION("gripper") {
    auto g = ground(t2r_test::gripper_task(4)).value();
    CHECK(SuccessorGenerator(g).linear());  // few actions: the flat mask scan
    CHECK(compare_generator(g, 2000) > 100);
  }
  SECTION("gripper with states of several words, still scanned flat") {
    auto g = ground(t2r_test::gripper_task(30)).value();
    REQUIRE(g.num_atoms() > 64);
    CHECK(SuccessorGenerator(g).linear());
    CHECK(compare_generator(g, 2000) == 2000);
  }
  SECTION("gripper with enough actions for the decision tree") {
    auto g = ground(t2r_test::gripper_task(60)).value();
    REQUIRE(g.num_actions() * ((g.num_atoms() + 63) / 64) > SuccessorGenerator::linear_limit);
    CHECK(!SuccessorGenerator(g).linear());
    CHECK(SuccessorGenerator(g).num_nodes() > 1);
    CHECK(compare_generator(g, 300) == 300);
  }
  SECTION("blocksworld") {
    auto g =
        ground(t2r_test::blocksworld_task("bw", {"A", "B", "C", "D"}, {{"A", "B"}, {"C", "D"}}, {{"D", "C", "B", "A"}}))
            .value();
    CHECK(compare_generator(g, 2000) > 100);
  }
  SECTION("negative preconditions and conditional effects") {
    auto g = ground(t2r_test::fridge_task({"Apple", "Milk"}, {"Egg"}, false)).value();
    CHECK(compare_generator(g, 2000) > 10);
  }
  SECTION("a task without atoms") {
    t2r::domain::DomainBuilder db("empty");
    db.add_schema({"noop", {}, {}, {}});
    auto d = std::move(db).build().value();
    auto t = std::move(t2r::domain::TaskBuilder(d, "t")).build().value();
    auto g = ground(t).value();
    SuccessorGenerator gen(g);
    std::vector<ActionId> ops;
    gen.applicable(g.initial_state(), ops);
    CHECK(ops.size() == g.num_actions());
  }
}

TEST_CASE("the state registry stores each state once") {
  auto g = ground(t2r_test::gripper_task(40)).value();  // 164 atoms: three words per state
  StateRegistry reg(g.num_atoms());
  CHECK(reg.words_per_state() == 3);
  State s = g.initial_state();
  auto [id0, new0] = reg.insert(s.words().data());
  CHECK(new0);
  CHECK(id0.value == 0);
  auto [id1, new1] = reg.insert(s.words().data());
  CHECK_FALSE(new1);
  CHECK(id1 == id0);
  // Thousands of distinct states force the table to grow; all stay findable and unpack to themselves.
  std::vector<State> states;
  for (std::uint32_t i = 0; i < g.num_atoms(); ++i) {
    for (std::uint32_t j = i + 1; j < g.num_atoms(); j += 3) {
      State t = g.make_state();
      t.set(AtomId{i});
      t.set(AtomId{j});
      states.push_back(t);
    }
  }
  for (const State& t : states) reg.insert(t.words().data());
  const std::size_t n = reg.size();
  CHECK(n == states.size() + 1);
  for (const State& t : states) {
    StateId id = reg.find(t.words().data());
    REQUIRE(id.valid());
    CHECK(reg.get(id) == t);
  }
  State missing = g.make_state();
  missing.set(AtomId{0});
  missing.set(AtomId{1});
  missing.set(AtomId{2});
  CHECK_FALSE(reg.find(missing.words().data()).valid());
  CHECK(reg.memory_bytes() >= n * 3 * sizeof(std::uint64_t));
}
