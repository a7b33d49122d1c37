// HugePageAllocator: a std::allocator for the search's big arrays (packed states, the hash table, per-state data).
//
// Overview: blocks of 2 MB or more are mapped directly and marked MADV_HUGEPAGE, so the kernel backs them with
// transparent huge pages where it can (most distributions enable them in "madvise" mode only). A search with millions
// of states otherwise spends a large share of its time in page faults and TLB misses on 4 KB pages: the registry's
// hash probes and per-state lookups touch memory at random. Smaller blocks come from operator new. Where huge pages
// are unavailable the advice is ignored and the memory is ordinary anonymous memory.
//
//   std::vector<std::uint64_t, HugePageAllocator<std::uint64_t>> words;
//
// MappedWords is the registry's state array: an append-only array of 64-bit words in one mapping that grows with
// mremap, so growing never copies (a vector doubling from 8 GB to 16 GB would copy 8 GB and briefly need 24 GB, and a
// search could not stop at its time limit during the copy).
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <new>

namespace t2r::engine::search {

template <class T>
class HugePageAllocator {
 public:
  using value_type = T;
  static constexpr std::size_t huge_page = std::size_t{2} << 20;

  HugePageAllocator() noexcept = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < huge_page) return static_cast<T*>(::operator new(bytes));
    void* p = ::mmap(nullptr, rounded(bytes), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
    ::madvise(p, rounded(bytes), MADV_HUGEPAGE);
#endif
    return static_cast<T*>(p);
  }

  void deallocate(T* p, std::size_t n) noexcept {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < huge_page)
      ::operator delete(p);
    else
      ::munmap(p, rounded(bytes));
  }

  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }

 private:
  static std::size_t rounded(std::size_t bytes) { return (bytes + huge_page - 1) / huge_page * huge_page; }
};

// Copies n words. Most tasks' states are 1 to 4 words, and for them plain stores cost less than a library call.
inline void copy_words(std::uint64_t* dst, const std::uint64_t* src, std::size_t n) {
  switch (n) {
    case 4: dst[3] = src[3]; [[fallthrough]];
    case 3: dst[2] = src[2]; [[fallthrough]];
    case 2: dst[1] = src[1]; [[fallthrough]];
    case 1: dst[0] = src[0]; [[fallthrough]];
    case 0: return;
    default: std::memcpy(dst, src, n * sizeof(std::uint64_t));
  }
}

class MappedWords {
 public:
  MappedWords() = default;
  MappedWords(const MappedWords&) = delete;
  MappedWords& operator=(const MappedWords&) = delete;
  ~MappedWords() {
    if (m_data) ::munmap(m_data, m_bytes);
  }

  std::uint64_t* data() { return m_data; }
  const std::uint64_t* data() const { return m_data; }
  std::size_t size() const { return m_size; }
  std::size_t capacity_bytes() const { return m_bytes; }

  // Appends `n` words from `w`, then `zeros` zero words.
  void append(const std::uint64_t* w, std::size_t n, std::size_t zeros) {
    const std::size_t need = (m_size + n + zeros) * sizeof(std::uint64_t);
    if (need > m_bytes) grow(need);
    copy_words(m_data + m_size, w, n);
    m_size += n;
    // Fresh pages are zero already; set the words anyway (cheap, and independent of how the memory came).
    for (std::size_t i = 0; i < zeros; ++i) m_data[m_size++] = 0;
  }

 private:
  static constexpr std::size_t huge_page = std::size_t{2} << 20;
  void grow(std::size_t need) {
    std::size_t bytes = m_bytes ? m_bytes : huge_page;
    while (bytes < need) bytes *= 2;
    void* p = m_data ? ::mremap(m_data, m_bytes, bytes, MREMAP_MAYMOVE)
                     : ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
    ::madvise(p, bytes, MADV_HUGEPAGE);
#endif
    m_data = static_cast<std::uint64_t*>(p);
    m_bytes = bytes;
  }

  std::uint64_t* m_data = nullptr;
  std::size_t m_size = 0;   // words in use
  std::size_t m_bytes = 0;  // mapped
};

}  // namespace t2r::engine::search
