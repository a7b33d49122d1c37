// The store of incremental LM-cut's landmarks (an internal header of the planner, tested directly): packing of
// landmark costs, states checked on lookup, and entries surviving the arena's compaction.
#include <cstdint>
#include <vector>

#include <catch2/catch.hpp>

#include "../../engine/src/search/landmark_store.hpp"

using t2r::engine::AtomId;
using t2r::engine::State;
using t2r::engine::search::detail::LandmarkStore;

namespace {

// A state of 130 atoms (three words) with atom i % 130 and atom (7 * i) % 130 true.
State state_of(std::uint32_t i) {
  State s(130);
  s.set(AtomId{i % 130});
  s.set(AtomId{(7 * i) % 130});
  return s;
}

// Costs of the packed words of landmark `id`, summed.
std::int64_t cost_of_id(const std::vector<std::uint32_t>& packed, std::uint32_t id) {
  std::int64_t c = 0;
  for (std::uint32_t p : packed)
    if (LandmarkStore::id_of(p) == id) c += LandmarkStore::cost_of(p);
  return c;
}

}  // namespace

TEST_CASE("landmark costs pack into words that add up to them, or are refused") {
  for (std::int64_t c : {1, 2, 255, 256, 700, 4080}) {
    std::vector<std::uint32_t> out;
    INFO("cost " << c);
    REQUIRE(LandmarkStore::pack(12345, c, out));
    CHECK(out.size() == static_cast<std::size_t>((c + 254) / 255));
    CHECK(cost_of_id(out, 12345) == c);
  }
  std::vector<std::uint32_t> out;
  CHECK_FALSE(LandmarkStore::pack(1, 4081, out));  // more than 16 words
  CHECK_FALSE(LandmarkStore::pack(1, 0, out));
  CHECK_FALSE(LandmarkStore::pack(1u << 24, 1, out));  // the index does not fit in 24 bits
  CHECK(out.empty());
}

TEST_CASE("interned landmarks are found again by their actions") {
  LandmarkStore store;
  const std::uint32_t a = store.intern({1, 5, 9});
  const std::uint32_t b = store.intern({2});
  CHECK(a != b);
  CHECK(store.intern({1, 5, 9}) == a);
  CHECK(std::vector<std::uint32_t>(store.begin(a), store.end(a)) == std::vector<std::uint32_t>{1, 5, 9});
  CHECK(std::vector<std::uint32_t>(store.begin(b), store.end(b)) == std::vector<std::uint32_t>{2});
}

TEST_CASE("kept landmarks come back only for their own state, and survive compaction") {
  LandmarkStore store;
  const std::uint32_t n = 20000;
  auto landmarks_of = [](std::uint32_t key) {
    std::vector<std::uint32_t> l;
    for (std::uint32_t k = 0; k < 3 + key % 5; ++k) LandmarkStore::pack(key + k, 1 + (key + k) % 300, l);
    return l;
  };
  for (std::uint32_t key = 0; key < n; ++key) store.keep(key, state_of(key), landmarks_of(key));
  const std::size_t before = store.memory_bytes();
  // Taking the keys other than multiples of 10 leaves 90 % of the arena dead: it is compacted on the way.
  std::vector<std::uint32_t> out;
  for (std::uint32_t key = 0; key < n; ++key) {
    if (key % 10 == 0) continue;
    REQUIRE(store.take(key, state_of(key), out));
    REQUIRE(out == landmarks_of(key));
    CHECK_FALSE(store.take(key, state_of(key), out));  // taken once
  }
  // The multiples of 10 moved with the compaction and are intact; another state under a kept key gets nothing and
  // the entry is forgotten.
  for (std::uint32_t key = 0; key < n; key += 10) {
    if (key % 20 == 0) {
      REQUIRE(store.take(key, state_of(key), out));
      CHECK(out == landmarks_of(key));
    } else {
      CHECK_FALSE(store.take(key, state_of(key + 1), out));
      CHECK_FALSE(store.take(key, state_of(key), out));
    }
  }
  CHECK(store.memory_bytes() <= before);
  // Keeping under a key again replaces what was there.
  store.keep(3, state_of(3), landmarks_of(4));
  store.keep(3, state_of(3), landmarks_of(3));
  REQUIRE(store.take(3, state_of(3), out));
  CHECK(out == landmarks_of(3));
}
