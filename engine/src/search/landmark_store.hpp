// The landmarks incremental LM-cut keeps for the states it evaluated, until they are expanded (internal to the
// planner; lmcut.cpp).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "t2r/engine/state.hpp"

namespace t2r::engine::search::detail {

// The landmarks found for the states LM-cut evaluated incrementally. Each distinct landmark (a sorted set of actions)
// is stored once and named by its index; a state's landmarks are packed as index << 32 | cost, next to the state
// itself (checked on lookup, so a key reused by another search finds nothing).
class LandmarkStore {
 public:
  static constexpr std::size_t byte_cap = std::size_t{256} << 20;  // beyond it, states are not kept (recomputed)

  // The index of the landmark `slots` (sorted), adding it when new.
  std::uint32_t intern(const std::vector<std::uint32_t>& slots) {
    std::uint64_t hash = 0x9e3779b97f4a7c15ULL;
    for (std::uint32_t s : slots) hash = (hash ^ s) * 0x100000001b3ULL;
    auto [lo, hi] = m_index.equal_range(hash);
    for (auto it = lo; it != hi; ++it) {
      const std::uint32_t id = it->second;
      if (std::equal(slots.begin(), slots.end(), begin(id), end(id))) return id;
    }
    const auto id = static_cast<std::uint32_t>(m_begin.size() - 1);
    m_slots.insert(m_slots.end(), slots.begin(), slots.end());
    m_begin.push_back(static_cast<std::uint32_t>(m_slots.size()));
    m_index.emplace(hash, id);
    return id;
  }
  const std::uint32_t* begin(std::uint32_t id) const { return m_slots.data() + m_begin[id]; }
  const std::uint32_t* end(std::uint32_t id) const { return m_slots.data() + m_begin[id + 1]; }

  bool full() const { return memory_bytes() >= byte_cap; }
  void keep(std::uint32_t key, const State& s, const std::vector<std::uint64_t>& landmarks) {
    Kept& k = m_states[key];
    m_kept_bytes -= bytes(k);
    k.state = s.words();
    k.landmarks = landmarks;
    m_kept_bytes += bytes(k);
  }
  // Moves the landmarks kept for `key` into `out` (and forgets them) if they are those of `s`.
  bool take(std::uint32_t key, const State& s, std::vector<std::uint64_t>& out) {
    auto it = m_states.find(key);
    if (it == m_states.end()) return false;
    const bool same = it->second.state == s.words();
    if (same) out.swap(it->second.landmarks);
    m_kept_bytes -= bytes(it->second);
    m_states.erase(it);
    return same;
  }
  std::size_t memory_bytes() const {
    return m_kept_bytes + m_states.size() * 64 + m_slots.capacity() * 4 + m_begin.capacity() * 4 + m_index.size() * 48;
  }

 private:
  struct Kept {
    std::vector<std::uint64_t> state, landmarks;
  };
  static std::size_t bytes(const Kept& k) { return (k.state.capacity() + k.landmarks.capacity()) * 8; }

  std::vector<std::uint32_t> m_slots, m_begin{0};
  std::unordered_multimap<std::uint64_t, std::uint32_t> m_index;
  std::unordered_map<std::uint32_t, Kept> m_states;
  std::size_t m_kept_bytes = 0;
};

}  // namespace t2r::engine::search::detail
