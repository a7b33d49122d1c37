// A hash index of ground atoms that live elsewhere: it holds their positions in their owner's vector, never copies.
//
//   std::vector<GroundAtom> atoms = ...;
//   AtomIndex index;
//   auto at = [&](std::uint32_t i) -> const GroundAtom& { return atoms[i]; };
//   for (std::uint32_t i = 0; i < atoms.size(); ++i) index.insert(i, at);  // the first of equal atoms is kept
//   std::uint32_t i = index.find(GroundAtom{at_pred, {ball1, rooma}}, at);   // AtomIndex::none when absent
//
// Open addressing with the hash kept beside each position: an :init, a goal or a grounding of a million atoms is
// indexed without a node allocation per atom, and growing never calls `atom_at`. The owner may move its vector (the
// index holds no pointer into it) but must not reorder it without clearing and inserting again.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "t2r/domain/task.hpp"

namespace t2r::domain {

class AtomIndex {
 public:
  static constexpr std::uint32_t none = UINT32_MAX;

  std::size_t size() const { return m_count; }
  void clear() {
    m_slots.clear();
    m_count = 0;
  }
  // Room for n atoms without growing.
  void reserve(std::size_t n) {
    if (2 * n > m_slots.size()) rehash(capacity_for(n));
  }

  // The position of an atom equal to `a`, or none.
  template <class AtomAt>
  std::uint32_t find(const GroundAtom& a, AtomAt atom_at) const {
    if (m_slots.empty()) return none;
    const std::uint32_t h = hash(a);
    for (std::size_t s = h & mask();; s = (s + 1) & mask()) {
      const Slot& slot = m_slots[s];
      if (slot.position == none) return none;
      if (slot.hash == h && atom_at(slot.position) == a) return slot.position;
    }
  }

  // Indexes the atom at `position` unless an equal atom is indexed already; returns the position that holds it
  // (`position` itself when it is new).
  template <class AtomAt>
  std::uint32_t insert(std::uint32_t position, AtomAt atom_at) {
    if (2 * (m_count + 1) > m_slots.size()) rehash(capacity_for(m_count + 1));
    const GroundAtom& a = atom_at(position);
    const std::uint32_t h = hash(a);
    for (std::size_t s = h & mask();; s = (s + 1) & mask()) {
      Slot& slot = m_slots[s];
      if (slot.position == none) {
        slot = Slot{position, h};
        ++m_count;
        return position;
      }
      if (slot.hash == h && atom_at(slot.position) == a) return slot.position;
    }
  }

 private:
  struct Slot {
    std::uint32_t position = none;
    std::uint32_t hash = 0;
  };

  static std::uint32_t hash(const GroundAtom& a) { return static_cast<std::uint32_t>(GroundAtomHash{}(a)); }
  static std::size_t capacity_for(std::size_t n) {
    std::size_t c = 16;
    while (c < 2 * n) c *= 2;
    return c * 2;  // grows by a factor of four: few rehashes while an index fills
  }
  std::size_t mask() const { return m_slots.size() - 1; }

  void rehash(std::size_t capacity) {
    std::vector<Slot> old = std::move(m_slots);
    m_slots.assign(capacity, Slot{});
    for (const Slot& slot : old) {
      if (slot.position == none) continue;
      std::size_t s = slot.hash & mask();
      while (m_slots[s].position != none) s = (s + 1) & mask();
      m_slots[s] = slot;
    }
  }

  std::vector<Slot> m_slots;  // empty, or a power of two at least twice m_count
  std::size_t m_count = 0;
};

// Distinct atoms in the order they were first inserted, with their index: a set of atoms that copies each once.
class AtomSet {
 public:
  std::size_t size() const { return m_atoms.size(); }
  const std::vector<GroundAtom>& atoms() const { return m_atoms; }
  bool contains(const GroundAtom& a) const { return m_index.find(a, at()) != AtomIndex::none; }
  void reserve(std::size_t n) {
    m_atoms.reserve(n);
    m_index.reserve(n);
  }
  // False when an equal atom is in the set already (then `a` is not copied).
  template <class A>
  bool insert(A&& a) {
    if (contains(a)) return false;
    m_atoms.push_back(std::forward<A>(a));
    m_index.insert(static_cast<std::uint32_t>(m_atoms.size() - 1), at());
    return true;
  }

 private:
  struct At {
    const std::vector<GroundAtom>* atoms;
    const GroundAtom& operator()(std::uint32_t i) const { return (*atoms)[i]; }
  };
  At at() const { return At{&m_atoms}; }
  std::vector<GroundAtom> m_atoms;
  AtomIndex m_index;
};

}  // namespace t2r::domain
