#include "t2r/engine/state.hpp"

namespace t2r::engine {

std::vector<AtomId> State::true_atoms() const {
  std::vector<AtomId> out;
  for (std::size_t w = 0; w < m_words.size(); ++w) {
    std::uint64_t bits = m_words[w];
    while (bits) {
      int b = std::countr_zero(bits);
      out.push_back(AtomId{static_cast<std::uint32_t>(w * 64 + static_cast<std::size_t>(b))});
      bits &= bits - 1;
    }
  }
  return out;
}

std::size_t State::hash() const {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (auto w : m_words) {
    h ^= w + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
  }
  return static_cast<std::size_t>(h);
}

}  // namespace t2r::engine
