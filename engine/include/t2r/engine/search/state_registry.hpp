// StateRegistry: every state a search meets, stored once, packed, and numbered.
//
// Overview: a state is a bitset of W 64-bit words (W = ceil(atoms / 64)). The registry keeps all of them in one
// contiguous word array (state i occupies words [i*W, (i+1)*W)) and an open-addressing hash set of state indices
// with the top 32 bits of each state's hash beside them (so a probe touches the word array only on a likely match;
// a state's first slot comes from those bits too, so growing the table rehashes from the table alone); a stored
// state costs W*8 bytes plus 13 to 26 bytes of table (8-byte slots, load factor 5/16 to 5/8). A search may reserve R
// record words after each state's words for its per-state data (g, parent, status): a lookup that finds a state
// then finds its record in the same cache line. Searches hash a batch of successors first and prefetch their slots,
// so the cache misses of one expansion overlap.
//
//   StateRegistry reg(task.num_atoms());
//   auto [id, inserted] = reg.insert(state.words().data());
//   reg.unpack(id, scratch);  // scratch is a State of the task's size
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "t2r/domain/ids.hpp"
#include "t2r/engine/search/huge_page_allocator.hpp"
#include "t2r/engine/state.hpp"

namespace t2r::engine::search {

struct StateTag;
using StateId = domain::Id<StateTag>;

class StateRegistry {
 public:
  // `record_words` words per state are kept after its words for the caller (zero when a state is inserted).
  explicit StateRegistry(std::size_t num_atoms, std::size_t record_words = 0);

  std::size_t words_per_state() const { return m_words; }
  std::size_t size() const { return m_count; }

  // Returns the id of the state with these words and whether it was new. `words` points at words_per_state() words.
  std::pair<StateId, bool> insert(const std::uint64_t* words) { return insert(words, hash(words)); }
  // The same with the hash computed beforehand by hash(words).
  std::pair<StateId, bool> insert(const std::uint64_t* words, std::uint64_t hash);
  std::uint64_t hash(const std::uint64_t* words) const;
  // A hint that the state with this hash will be looked up soon.
  void prefetch(std::uint64_t hash) const { __builtin_prefetch(m_table.data() + home(hash)); }
  // After prefetch(hash): if the first slot probed holds a state with this hash's tag, a hint that its words (and
  // record) will be read soon. Reading the slot waits for it, so a search calls this for a batch after prefetching it.
  void prefetch_match(std::uint64_t hash) const {
    const std::uint64_t slot = m_table[home(hash)];
    if (slot != 0 && ((slot ^ hash) & 0xFFFFFFFF00000000ull) == 0)
      __builtin_prefetch(m_data.data() + (static_cast<std::uint32_t>(slot) - 1) * m_stride);
  }
  // none() if the state was never inserted.
  StateId find(const std::uint64_t* words) const;
  const std::uint64_t* words(StateId id) const { return m_data.data() + id.index() * m_stride; }
  // The record words of a state; the pointer is valid until the next insert.
  std::uint64_t* record(StateId id) { return m_data.data() + id.index() * m_stride + m_words; }
  const std::uint64_t* record(StateId id) const { return m_data.data() + id.index() * m_stride + m_words; }
  // Copies a stored state into `out`, which must have been made for the same task (same size).
  void unpack(StateId id, State& out) const;
  State get(StateId id) const;

  // Bytes held by the word array and the hash table (what grows with the number of states).
  std::size_t memory_bytes() const;

 private:
  bool equal(std::uint32_t stored, const std::uint64_t* w) const;
  void grow();
  // A state's first slot to probe: the top bits of its hash (so the tag, the top 32 bits, tells where it belongs).
  std::size_t home(std::uint64_t hash) const { return static_cast<std::size_t>(hash >> m_shift); }

  std::size_t m_atoms;
  std::size_t m_words;
  std::size_t m_stride;  // words per state: its words, then its record
  std::size_t m_count = 0;
  // Both arrays are large and touched at random by the search: huge pages where the system has them. A table slot
  // holds the state index + 1 in its low 32 bits (0 = empty slot) and the hash tag in its high 32 bits.
  MappedWords m_data;
  std::vector<std::uint64_t, HugePageAllocator<std::uint64_t>> m_table;
  std::size_t m_mask = 0;
  unsigned m_shift = 64;  // 64 - log2(table size)
};

}  // namespace t2r::engine::search
