// Landmarks of a task from a start state (internal to the planner): facts, or disjunctions of facts, that hold at some
// point of every plan, with the orderings between them.
//
// Found by backchaining from the goal (Richter, Helmert and Westphal 2008, without their domain-transition-graph
// step): for a landmark L not true at the start, its *first achievers* are the relaxed operators that add L and can be
// reached in the delete relaxation without L ever holding. A precondition shared by all of them is a fact landmark
// that must hold just before L first does (a greedy-necessary ordering); preconditions of the same predicate that
// differ in one argument, one per first achiever, form a disjunctive landmark (e.g. "package p is in one of the
// airplanes"). Conditional effects are relaxed operators of their own whose precondition includes the effect's
// condition, so they take part like any other achiever. Landmark atoms are relaxed atoms (RelaxedTask); a complement
// "not p" is one only as a negative goal (landmarks.cpp says why).
#pragma once

#include <cstdint>
#include <vector>

#include "relaxed_task.hpp"
#include "t2r/engine/grounded_task.hpp"

namespace t2r::engine::search::detail {

struct Landmark {
  std::vector<std::uint32_t> atoms;  // sorted; one atom for a fact landmark, more for a disjunctive one
  bool goal = false;                 // an atom of the goal
  bool true_at_start = false;
  // Greedy-necessary orderings: each parent holds just before this landmark first holds.
  std::vector<std::uint32_t> parents, children;

  bool holds(const RelaxedTask& rt, const State& s) const {
    for (std::uint32_t a : atoms)
      if (rt.holds(a, s)) return true;
    return false;
  }
};

class LandmarkGraph {
 public:
  // Disjunctive landmarks of more atoms than this are not kept (they inform little and cost time).
  static constexpr std::size_t max_disjunction = 8;

  LandmarkGraph(const GroundedTask& task, const RelaxedTask& rt, const State& start);

  const std::vector<Landmark>& landmarks() const { return m_landmarks; }

 private:
  std::uint32_t add(std::vector<std::uint32_t> atoms, bool goal);
  void add_ordering(std::uint32_t parent, std::uint32_t child);
  // The relaxed operators that add an atom of `lm` and are reachable from the start without any atom of `lm`.
  void first_achievers(const Landmark& lm, std::vector<std::uint32_t>& out);

  const RelaxedTask& m_rt;
  State m_start;
  std::vector<std::uint32_t> m_start_atoms;  // the relaxed atoms true at the start, where first achievers are sought
  std::vector<Landmark> m_landmarks;
  std::vector<std::uint32_t> m_fact_landmark;  // atom -> fact landmark index, or UINT32_MAX
  // Scratch for first_achievers().
  std::vector<std::uint32_t> m_unsat, m_queue;
  std::vector<std::uint8_t> m_reached, m_forbidden;
};

}  // namespace t2r::engine::search::detail
