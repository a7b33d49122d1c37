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
// is stored once and named by its index. A state's landmarks are 32-bit words, index << 8 | cost (a landmark of cost
// c > 255 is written as several words of the same index whose costs add up to c), kept in one arena after the state
// itself (checked on lookup, so a key reused by another search finds nothing) and the state's key.
class LandmarkStore {
 public:
  static constexpr std::size_t default_cap = std::size_t{256} << 20;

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

  // Appends landmark `id` of cost c to `out`; false (nothing appended) when it does not fit the packing.
  static bool pack(std::uint32_t id, std::int64_t c, std::vector<std::uint32_t>& out) {
    if (id >= max_ids || c <= 0 || c > max_cost * max_words_per_landmark) return false;
    for (; c > max_cost; c -= max_cost) out.push_back(id << 8 | static_cast<std::uint32_t>(max_cost));
    out.push_back(id << 8 | static_cast<std::uint32_t>(c));
    return true;
  }
  static std::uint32_t id_of(std::uint32_t packed) { return packed >> 8; }
  static std::int64_t cost_of(std::uint32_t packed) { return packed & 0xffu; }

  // Forgets every landmark and state and frees their memory (the cap stays).
  void clear() {
    const std::size_t cap = m_cap;
    *this = LandmarkStore{};
    m_cap = cap;
  }

  // Beyond `cap` bytes no more states are kept (they get a fresh LM-cut when expanded).
  void set_cap(std::size_t cap) { m_cap = cap; }
  bool full() const { return memory_bytes() >= m_cap; }

  // Keeps `landmarks` for state `s` under `key`, replacing what was kept under it.
  // Keeps nothing when that would take the store beyond its cap (the arena grows by doubling, up to the cap).
  void keep(std::uint32_t key, const State& s, const std::vector<std::uint32_t>& landmarks) {
    if (key >= m_where.size()) m_where.resize(std::max<std::size_t>(key + 1, m_where.size() * 3 / 2), none);
    forget(key);
    m_state_words = s.words().size();  // the same for every state of the task
    const std::size_t size = 2 + 2 * m_state_words + landmarks.size();
    if (m_arena.size() + size > m_arena.capacity()) {
      const std::size_t others = memory_bytes() - m_arena.capacity() * 4;
      const std::size_t room = m_cap > others ? (m_cap - others) / 4 : 0;  // arena words within the cap
      if (m_arena.size() + size > room) return;
      m_arena.reserve(std::min(std::max(m_arena.capacity() * 2, m_arena.size() + size), room));
    }
    m_where[key] = static_cast<std::uint32_t>(m_arena.size());
    m_arena.push_back(key);
    m_arena.push_back(static_cast<std::uint32_t>(landmarks.size()));
    for (std::uint64_t w : s.words()) {
      m_arena.push_back(static_cast<std::uint32_t>(w));
      m_arena.push_back(static_cast<std::uint32_t>(w >> 32));
    }
    m_arena.insert(m_arena.end(), landmarks.begin(), landmarks.end());
  }

  // Moves the landmarks kept for `key` into `out` (and forgets them) if they are those of `s`.
  bool take(std::uint32_t key, const State& s, std::vector<std::uint32_t>& out) {
    if (key >= m_where.size() || m_where[key] == none) return false;
    const std::uint32_t* e = m_arena.data() + m_where[key];
    const std::uint32_t n = e[1];
    const std::uint32_t* w = e + 2;
    bool same = true;
    for (std::uint64_t word : s.words()) {
      same = same && w[0] == static_cast<std::uint32_t>(word) && w[1] == static_cast<std::uint32_t>(word >> 32);
      w += 2;
    }
    if (same) out.assign(w, w + n);
    forget(key);
    return same;
  }

  std::size_t memory_bytes() const {
    return (m_where.capacity() + m_arena.capacity() + m_slots.capacity() + m_begin.capacity()) * 4 +
           m_index.size() * 48;
  }

 private:
  static constexpr std::uint32_t none = UINT32_MAX;
  static constexpr std::uint32_t max_ids = 1u << 24;
  static constexpr std::int64_t max_cost = 255;
  static constexpr std::int64_t max_words_per_landmark = 16;

  // Marks the entry of `key` dead; once dead entries are most of the arena, the live ones move down over them.
  void forget(std::uint32_t key) {
    if (m_where[key] == none) return;
    const std::uint32_t* e = m_arena.data() + m_where[key];
    m_dead += entry_size(e);
    m_where[key] = none;
    if (m_dead > m_arena.size() / 2 && m_dead > (std::size_t{1} << 16)) compact();
  }
  std::size_t entry_size(const std::uint32_t* e) const { return 2 + e[1] + 2 * m_state_words; }
  void compact() {
    std::size_t out = 0;
    for (std::size_t in = 0; in < m_arena.size();) {
      const std::size_t size = entry_size(m_arena.data() + in);
      const std::uint32_t key = m_arena[in];
      if (m_where[key] == in) {
        std::copy(m_arena.begin() + static_cast<std::ptrdiff_t>(in),
                  m_arena.begin() + static_cast<std::ptrdiff_t>(in + size),
                  m_arena.begin() + static_cast<std::ptrdiff_t>(out));
        m_where[key] = static_cast<std::uint32_t>(out);
        out += size;
      }
      in += size;
    }
    m_arena.resize(out);
    m_dead = 0;
  }

  std::vector<std::uint32_t> m_slots, m_begin{0};
  std::unordered_multimap<std::uint64_t, std::uint32_t> m_index;
  std::vector<std::uint32_t> m_where;  // per key: where its entry starts in m_arena, or none
  std::vector<std::uint32_t> m_arena;  // entries: key, number of landmarks, the state's words as halves, landmarks
  std::size_t m_dead = 0;              // arena words of forgotten entries
  std::size_t m_state_words = 0;       // 64-bit words per state
  std::size_t m_cap = default_cap;
};

}  // namespace t2r::engine::search::detail
