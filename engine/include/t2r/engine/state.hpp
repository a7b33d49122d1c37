// States: bitsets over the ground fluent atoms of a grounded task.
//
// Overview: bit i of a State is the truth of AtomId{i}. Static facts are not in the state (GroundedTask keeps them).
// Applying an action is `s & ~del | add` word by word. States compare and hash by content, so they can key hash maps;
// planners that store millions of states pack them further (see the planner's StateRegistry).
#pragma once

#include <bit>
#include <cstdint>
#include <vector>

#include "t2r/domain/ids.hpp"

namespace t2r::engine {

using domain::AtomId;

class State {
 public:
  State() = default;
  explicit State(std::size_t num_atoms) : m_words((num_atoms + 63) / 64, 0), m_size(num_atoms) {}

  std::size_t size() const { return m_size; }
  bool test(AtomId a) const { return (m_words[a.index() >> 6] >> (a.index() & 63)) & 1u; }
  void set(AtomId a) { m_words[a.index() >> 6] |= std::uint64_t{1} << (a.index() & 63); }
  void reset(AtomId a) { m_words[a.index() >> 6] &= ~(std::uint64_t{1} << (a.index() & 63)); }
  void assign(AtomId a, bool v) { v ? set(a) : reset(a); }
  std::size_t count() const {
    std::size_t n = 0;
    for (auto w : m_words) n += static_cast<std::size_t>(std::popcount(w));
    return n;
  }
  // The true atoms in increasing id order.
  std::vector<AtomId> true_atoms() const;

  const std::vector<std::uint64_t>& words() const { return m_words; }
  std::vector<std::uint64_t>& words() { return m_words; }

  friend bool operator==(const State& a, const State& b) { return a.m_words == b.m_words; }
  std::size_t hash() const;

 private:
  std::vector<std::uint64_t> m_words;
  std::size_t m_size = 0;
};

struct StateHash {
  std::size_t operator()(const State& s) const noexcept { return s.hash(); }
};

}  // namespace t2r::engine
