// Compressed rows (CSR) of (key, item) pairs: the items of key k are items[start[k] .. start[k+1]) (internal to the
// planner: the relaxed task's per-atom operator lists, the stubborn sets' per-atom action lists).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace t2r::engine::search::detail {

// Counting sort of (key, item) pairs into rows, keeping the pairs' order within each row.
inline void build_rows(std::size_t num_keys, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs,
                       std::vector<std::uint32_t>& start, std::vector<std::uint32_t>& items) {
  start.assign(num_keys + 1, 0);
  for (const auto& p : pairs) ++start[p.first + 1];
  for (std::size_t i = 0; i < num_keys; ++i) start[i + 1] += start[i];
  items.assign(pairs.size(), 0);
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (const auto& p : pairs) items[fill[p.first]++] = p.second;
}

}  // namespace t2r::engine::search::detail
