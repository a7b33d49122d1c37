#include "t2r/engine/search/state_registry.hpp"

#include <cassert>
#include <cstring>
#include <new>

namespace t2r::engine::search {

StateRegistry::StateRegistry(std::size_t num_atoms, std::size_t record_words)
    : m_atoms(num_atoms), m_words((num_atoms + 63) / 64), m_stride(m_words + record_words) {
  constexpr unsigned initial_bits = 10;  // 1,024 slots
  m_table.assign(std::size_t{1} << initial_bits, 0);
  m_mask = m_table.size() - 1;
  m_shift = 64 - initial_bits;
}

std::uint64_t StateRegistry::hash(const std::uint64_t* w) const {
  std::uint64_t h = 0x9E3779B97F4A7C15ull;
  for (std::size_t i = 0; i < m_words; ++i) {
    h ^= w[i];
    h *= 0xbf58476d1ce4e5b9ull;
    h ^= h >> 31;
  }
  h *= 0x94d049bb133111ebull;
  return h ^ (h >> 29);
}

bool StateRegistry::equal(std::uint32_t stored, const std::uint64_t* w) const {
  const std::uint64_t* s = m_data.data() + static_cast<std::size_t>(stored) * m_stride;
  for (std::size_t i = 0; i < m_words; ++i) {
    if (s[i] != w[i]) return false;
  }
  return true;
}

void StateRegistry::grow() {
  // A state's home is the top bits of its hash, which its slot's tag holds (the top 32 bits): the new home is read off
  // the tag, and walking the old table in order writes the new one nearly in order too (homes 2i and 2i+1 for home
  // i), without touching the states. That needs the table to stay within 2^32 slots (32 GB).
  if (m_shift <= 32) throw std::bad_alloc();
  decltype(m_table) table(m_table.size() * 2, 0);
  const std::size_t mask = table.size() - 1;
  const unsigned shift = m_shift - 1;
  for (const std::uint64_t slot : m_table) {
    if (slot == 0) continue;
    std::size_t i = (slot & 0xFFFFFFFF00000000ull) >> shift;
    while (table[i] != 0) i = (i + 1) & mask;
    table[i] = slot;
  }
  m_table = std::move(table);
  m_mask = mask;
  m_shift = shift;
}

std::pair<StateId, bool> StateRegistry::insert(const std::uint64_t* words, std::uint64_t h) {
  // Grow at load factor 5/8: a probe compares 32-bit tags in adjacent 8-byte slots, so runs a little longer than at
  // 1/2 cost little, and the largest tables need half the memory more often.
  if ((m_count + 1) * 8 > m_table.size() * 5) grow();
  const std::uint64_t tag = h & 0xFFFFFFFF00000000ull;
  std::size_t i = home(h);
  while (m_table[i] != 0) {
    const std::uint64_t slot = m_table[i];
    if ((slot & 0xFFFFFFFF00000000ull) == tag && equal(static_cast<std::uint32_t>(slot) - 1, words))
      return {StateId{static_cast<std::uint32_t>(slot) - 1}, false};
    i = (i + 1) & m_mask;
  }
  assert(m_count < 0xFFFFFFFEu);
  m_data.append(words, m_words, m_stride - m_words);
  m_table[i] = tag | static_cast<std::uint64_t>(m_count + 1);
  return {StateId{static_cast<std::uint32_t>(m_count++)}, true};
}

StateId StateRegistry::find(const std::uint64_t* words) const {
  const std::uint64_t h = hash(words);
  const std::uint64_t tag = h & 0xFFFFFFFF00000000ull;
  std::size_t i = home(h);
  while (m_table[i] != 0) {
    const std::uint64_t slot = m_table[i];
    if ((slot & 0xFFFFFFFF00000000ull) == tag && equal(static_cast<std::uint32_t>(slot) - 1, words))
      return StateId{static_cast<std::uint32_t>(slot) - 1};
    i = (i + 1) & m_mask;
  }
  return StateId::none();
}

void StateRegistry::unpack(StateId id, State& out) const {
  assert(out.words().size() == m_words);
  copy_words(out.words().data(), words(id), m_words);
}

State StateRegistry::get(StateId id) const {
  State s(m_atoms);
  unpack(id, s);
  return s;
}

std::size_t StateRegistry::memory_bytes() const {
  return m_data.capacity_bytes() + m_table.capacity() * sizeof(std::uint64_t);
}

}  // namespace t2r::engine::search
