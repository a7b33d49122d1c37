// A two-key bucket priority queue of state ids (internal to the planner).
//
// Keys are small non-negative integers in practice (f and h of unit-cost tasks), so buckets make push and pop O(1)
// amortized. A key beyond the bucket range switches the queue to a binary heap for good,
// so large action costs stay correct, only slower. Ties pop last-in first-out by default (deepest first); first-in
// first-out is available too (Fast Downward's order), but measured worse for our greedy search on gripper and
// logistics (docs/performance.md), so the searches use LIFO.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "t2r/engine/search/heuristic.hpp"

namespace t2r::engine::search::detail {

class BucketQueue {
 public:
  static constexpr Cost max_primary = Cost{1} << 20;
  static constexpr Cost max_secondary = Cost{1} << 12;

  explicit BucketQueue(bool fifo = false) : m_fifo(fifo) {}

  bool empty() const { return m_size == 0; }
  std::size_t size() const { return m_size; }

  void push(Cost k1, Cost k2, std::uint32_t id) {
    if (!m_heap_mode && (k1 >= max_primary || k2 >= max_secondary || k1 < 0 || k2 < 0)) to_heap();
    ++m_size;
    if (m_heap_mode) {
      m_heap.push_back({k1, k2, m_fifo ? ~m_seq++ : m_seq++, id});
      std::push_heap(m_heap.begin(), m_heap.end(), HeapLess{});
      return;
    }
    const auto i1 = static_cast<std::size_t>(k1);
    const auto i2 = static_cast<std::size_t>(k2);
    if (m_levels.size() <= i1) m_levels.resize(i1 + 1);
    Level& l = m_levels[i1];
    if (l.by_secondary.size() <= i2) l.by_secondary.resize(i2 + 1);
    l.by_secondary[i2].items.push_back(id);
    ++l.count;
    l.min_secondary = std::min(l.min_secondary, i2);
    m_min_primary = std::min(m_min_primary, i1);
  }

  // Removes the entry with the smallest (k1, k2). Must not be empty.
  std::uint32_t pop(Cost& k1, Cost& k2) {
    --m_size;
    if (m_heap_mode) {
      std::pop_heap(m_heap.begin(), m_heap.end(), HeapLess{});
      HeapEntry e = m_heap.back();
      m_heap.pop_back();
      k1 = e.k1;
      k2 = e.k2;
      return e.id;
    }
    Level& l = m_levels[m_min_primary];
    while (l.by_secondary[l.min_secondary].empty()) ++l.min_secondary;
    Bucket& bucket = l.by_secondary[l.min_secondary];
    std::uint32_t id = 0;
    if (m_fifo) {
      id = bucket.items[bucket.head++];
      if (bucket.head == bucket.items.size()) {
        bucket.items.clear();
        bucket.head = 0;
      }
    } else {
      id = bucket.items.back();
      bucket.items.pop_back();
    }
    k1 = static_cast<Cost>(m_min_primary);
    k2 = static_cast<Cost>(l.min_secondary);
    if (--l.count == 0) {
      l.min_secondary = npos;
      if (m_size == 0) {
        m_min_primary = npos;
      } else {
        while (m_levels[m_min_primary].count == 0) ++m_min_primary;
      }
    }
    return id;
  }

  // Whether the next pop() returns an entry with keys (k1, k2). Must not be empty.
  bool min_keys_are(Cost k1, Cost k2) {
    if (m_heap_mode) return m_heap.front().k1 == k1 && m_heap.front().k2 == k2;
    if (static_cast<Cost>(m_min_primary) != k1) return false;
    Level& l = m_levels[m_min_primary];
    while (l.by_secondary[l.min_secondary].empty()) ++l.min_secondary;
    return static_cast<Cost>(l.min_secondary) == k2;
  }

  std::size_t memory_bytes() const {
    std::size_t b = m_heap.capacity() * sizeof(HeapEntry) + m_levels.capacity() * sizeof(Level);
    for (const auto& l : m_levels) {
      b += l.by_secondary.capacity() * sizeof(Bucket);
      for (const auto& v : l.by_secondary) b += v.items.capacity() * sizeof(std::uint32_t);
    }
    return b;
  }

 private:
  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();
  struct Bucket {
    std::vector<std::uint32_t> items;
    std::size_t head = 0;  // FIFO: items before head are already popped
    bool empty() const { return head == items.size(); }
  };
  struct Level {
    std::vector<Bucket> by_secondary;
    std::size_t min_secondary = npos;
    std::size_t count = 0;
  };
  struct HeapEntry {
    Cost k1, k2;
    std::uint64_t seq;
    std::uint32_t id;
  };
  struct HeapLess {  // std heaps are max-heaps: "less" means popped later
    bool operator()(const HeapEntry& a, const HeapEntry& b) const {
      if (a.k1 != b.k1) return a.k1 > b.k1;
      if (a.k2 != b.k2) return a.k2 > b.k2;
      return a.seq < b.seq;  // LIFO; FIFO queues store negated sequence numbers
    }
  };

  void to_heap() {
    for (std::size_t i1 = 0; i1 < m_levels.size(); ++i1) {
      for (std::size_t i2 = 0; i2 < m_levels[i1].by_secondary.size(); ++i2) {
        const Bucket& b = m_levels[i1].by_secondary[i2];
        for (std::size_t k = b.head; k < b.items.size(); ++k)
          m_heap.push_back({static_cast<Cost>(i1), static_cast<Cost>(i2), m_fifo ? ~m_seq++ : m_seq++, b.items[k]});
      }
    }
    std::make_heap(m_heap.begin(), m_heap.end(), HeapLess{});
    m_levels.clear();
    m_levels.shrink_to_fit();
    m_heap_mode = true;
  }

  std::vector<Level> m_levels;
  std::size_t m_min_primary = npos;
  std::size_t m_size = 0;
  bool m_fifo = false;
  bool m_heap_mode = false;
  std::vector<HeapEntry> m_heap;
  std::uint64_t m_seq = 0;
};

}  // namespace t2r::engine::search::detail
