// Object symmetries of a grounded task, for orbit search (A* that stores one state per orbit).
//
// Overview: two objects are interchangeable when swapping them everywhere maps the start state, the
// goal, the static facts and the ground actions (contents and costs) onto themselves. Interchangeability is an
// equivalence relation (if (a b) and (b c) are symmetries, so is (a c) = (a b)(b c)(a b)), so the objects fall into
// classes, and the symmetry group is the product of the full permutation groups of the classes: in gripper the balls
// form one class and the two grippers another. States of one orbit have the same cost to the goal, so A* may keep one
// representative per orbit and stay optimal. `canonicalize` maps a state to a representative and says which object
// permutation it used; `unfold_plan` turns a path over representatives back into a plan from the real start state by
// composing those permutations (a successor of a representative is a permuted successor of the real state).
//
// The representative sorts each class's objects by a signature of the atoms they are in (refined once by the
// signatures of the objects they share atoms with). Exact canonical forms would be graph canonization; this one is
// the same for the states of an orbit in practice, and where it is not, the search keeps two states of one orbit,
// which costs time, never optimality.
//
//   ObjectSymmetries sym = ObjectSymmetries::find(task, start);
//   if (!sym.empty()) { sym.canonicalize(s, rep, &perm); ... plan = unfold_plan(task, sym, start, path); }
#pragma once

#include <cstdint>
#include <vector>

#include "t2r/engine/grounded_task.hpp"
#include "t2r/engine/state.hpp"

namespace t2r::engine::search {

class ObjectSymmetries {
 public:
  // The symmetries of `task` that fix `start` (re-planning from another state needs its own).
  static ObjectSymmetries find(const GroundedTask& task, const State& start);

  bool empty() const { return m_classes.empty(); }
  // Classes of two or more interchangeable objects, each sorted by id.
  const std::vector<std::vector<ObjectId>>& classes() const { return m_classes; }
  std::size_t num_symmetric_objects() const;

  // Writes a representative of the orbit of `s` into `out` (made for the same task, not `s` itself) and, if `perm`
  // is given, the object permutation used (out = perm(s); perm[o.index()] is the image of o).
  void canonicalize(const State& s, State& out, std::vector<ObjectId>* perm = nullptr) const;
  // perm(a): the action with the permuted arguments; it exists because perm is a symmetry.
  ActionId map_action(ActionId a, const std::vector<ObjectId>& perm) const;

 private:
  AtomId map_atom(AtomId a, const std::vector<ObjectId>& perm) const;

  const GroundedTask* m_task = nullptr;
  std::vector<std::vector<ObjectId>> m_classes;
  std::vector<std::int32_t> m_class_of;  // per object: class index, or -1
  std::vector<std::uint8_t> m_involved;  // per atom: has an argument in some class
  mutable domain::GroundAtom m_scratch_atom;
  mutable std::vector<std::uint64_t> m_sig1, m_sig2;
  mutable std::vector<std::uint32_t> m_order;
  mutable std::vector<ObjectId> m_perm;
  mutable std::vector<std::uint32_t> m_true;
};

// Maps a plan found over representatives (plan[i] applied to the representative reached by plan[0..i)) to the plan
// it stands for from `start`.
std::vector<ActionId> unfold_plan(const GroundedTask& task, const ObjectSymmetries& symmetries, const State& start,
                                  const std::vector<ActionId>& plan_on_representatives);

}  // namespace t2r::engine::search
