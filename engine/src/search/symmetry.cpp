#include "t2r/engine/search/symmetry.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <numeric>
#include <unordered_map>
#include <unordered_set>

namespace t2r::engine::search {

namespace {

using domain::GroundAtom;
using domain::GroundAtomHash;

std::uint64_t mix(std::uint64_t x) {  // splitmix64's finaliser
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// The images of an atom and of an action under an object mapping `image` (a swap while symmetries are tested, a
// class permutation afterwards); none() when the image is not in the grounding.
template <class Image>
AtomId image_of_atom(const GroundedTask& task, AtomId a, Image image, GroundAtom& scratch) {
  const GroundAtom& atom = task.atom(a);
  bool moved = false;
  scratch.predicate = atom.predicate;
  scratch.args.resize(atom.args.size());
  for (std::size_t k = 0; k < atom.args.size(); ++k) {
    scratch.args[k] = image(atom.args[k]);
    moved = moved || scratch.args[k] != atom.args[k];
  }
  return moved ? task.find_atom(scratch) : a;
}
template <class Image>
ActionId image_of_action(const GroundedTask& task, ActionId a, Image image) {
  const GroundAction& act = task.action(a);
  std::vector<ObjectId> args = act.args;
  for (ObjectId& o : args) o = image(o);
  const ActionId first = task.find_action(act.schema, args);
  auto variant = [&](std::size_t i) {
    return i < task.num_actions() && task.action(ActionId{static_cast<std::uint32_t>(i)}).schema == act.schema &&
           task.action(ActionId{static_cast<std::uint32_t>(i)}).args == args;
  };
  if (!first.valid() || !variant(first.index() + 1)) return first;
  // The call has variants (alternatives of an ADL precondition): the one whose precondition is the image of a's.
  GroundAtom scratch;
  auto mapped = [&](const std::vector<AtomId>& atoms) {
    std::vector<AtomId> out;
    for (AtomId x : atoms) out.push_back(image_of_atom(task, x, image, scratch));
    std::sort(out.begin(), out.end());
    return out;
  };
  const std::vector<AtomId> pos = mapped(act.pre_pos), neg = mapped(act.pre_neg);
  for (std::size_t i = first.index(); variant(i); ++i) {
    const GroundAction& v = task.action(ActionId{static_cast<std::uint32_t>(i)});
    if (v.pre_pos == pos && v.pre_neg == neg) return ActionId{static_cast<std::uint32_t>(i)};
  }
  return first;
}

// Pairs of candidate objects tested at most; beyond it the remaining objects stay alone (fewer symmetries is sound).
constexpr std::size_t max_tests = 200000;

// Decides whether swapping two objects is a symmetry of the task with a fixed start state.
class SwapTester {
 public:
  SwapTester(const GroundedTask& task, const State& start) : m_task(task), m_start(start) {
    const std::size_t n = task.task().objects().size();
    m_atoms_of.resize(n);
    m_marked_of.resize(n);
    m_statics_of.resize(n);
    m_actions_of.resize(n);
    m_goal.assign(task.num_atoms(), 0);
    for (AtomId g : task.goal_pos()) m_goal[g.index()] = 1;
    for (AtomId g : task.goal_neg()) m_goal[g.index()] = 2;
    for (std::uint32_t i = 0; i < task.num_atoms(); ++i) {
      const AtomId id{i};
      const bool marked = start.test(id) || m_goal[i] != 0;
      for (ObjectId o : distinct(task.atom(id).args)) {
        m_atoms_of[o.index()].push_back(id);
        if (marked) m_marked_of[o.index()].push_back(id);
      }
    }
    for (const GroundAtom& a : task.task().init()) {
      if (!task.is_static_predicate(a.predicate)) continue;
      m_statics.push_back(a);
      m_static_set.insert(a);
      for (ObjectId o : distinct(a.args)) m_statics_of[o.index()].push_back(m_statics.size() - 1);
    }
    for (std::uint32_t i = 0; i < task.num_actions(); ++i)
      for (ObjectId o : distinct(task.actions()[i].args)) m_actions_of[o.index()].push_back(ActionId{i});
  }

  // What the symmetry search groups by: objects that differ here cannot be swapped. Types are not part of it:
  // what a type allows shows in the ground actions, which swappable() compares (an apple and a tomato that every
  // action treats alike are interchangeable).
  std::uint64_t signature(ObjectId o) const {
    std::uint64_t sig = 0;
    auto add = [&](std::uint64_t kind, const GroundAtom& a) {
      for (std::size_t p = 0; p < a.args.size(); ++p)
        if (a.args[p] == o) sig += mix((kind << 40) ^ (std::uint64_t{a.predicate.value} << 8) ^ p);
    };
    for (AtomId id : m_marked_of[o.index()])
      add((m_start.test(id) ? 1 : 0) | (std::uint64_t{m_goal[id.index()]} << 1), m_task.atom(id));
    for (std::size_t k : m_statics_of[o.index()]) add(16, m_statics[k]);
    sig += mix(m_actions_of[o.index()].size()) + mix(m_atoms_of[o.index()].size() << 20);
    return sig;
  }

  bool swappable(ObjectId a, ObjectId b) {
    m_a = a;
    m_b = b;
    // The atoms true at the start or named by the goal first: they reject most pairs at once.
    for (ObjectId o : {a, b})
      for (AtomId id : m_marked_of[o.index()])
        if (!same_role(id)) return false;
    for (ObjectId o : {a, b})
      for (AtomId id : m_atoms_of[o.index()])
        if (!same_role(id)) return false;
    for (ObjectId o : {a, b})
      for (std::size_t k : m_statics_of[o.index()])
        if (m_static_set.count(swapped(m_statics[k])) == 0) return false;
    for (ObjectId o : {a, b})
      for (ActionId act : m_actions_of[o.index()])
        if (!maps_onto_action(act)) return false;
    return true;
  }

 private:
  static std::vector<ObjectId> distinct(std::vector<ObjectId> v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return v;
  }
  ObjectId swap(ObjectId o) const { return o == m_a ? m_b : o == m_b ? m_a : o; }
  GroundAtom swapped(const GroundAtom& a) const {
    GroundAtom out = a;
    for (ObjectId& o : out.args) o = swap(o);
    return out;
  }
  AtomId map(AtomId id) const {
    return image_of_atom(
        m_task, id, [this](ObjectId o) { return swap(o); }, m_scratch);
  }
  bool same_role(AtomId id) const {
    const AtomId m = map(id);
    return m.valid() && m_start.test(m) == m_start.test(id) && m_goal[m.index()] == m_goal[id.index()];
  }
  bool map_list(const std::vector<AtomId>& in, std::vector<std::uint32_t>& out) const {
    out.clear();
    for (AtomId id : in) {
      const AtomId m = map(id);
      if (!m.valid()) return false;
      out.push_back(m.value);
    }
    std::sort(out.begin(), out.end());
    return true;
  }
  static void append_sorted(const std::vector<AtomId>& in, std::vector<std::uint32_t>& out) {
    std::vector<std::uint32_t> v;
    for (AtomId a : in) v.push_back(a.value);
    std::sort(v.begin(), v.end());
    out.insert(out.end(), v.begin(), v.end());
    out.push_back(UINT32_MAX);
  }
  bool maps_onto_action(ActionId act) {
    const GroundAction& x = m_task.action(act);
    const ActionId mid = image_of_action(m_task, act, [this](ObjectId o) { return swap(o); });
    if (!mid.valid()) return false;
    const GroundAction& y = m_task.action(mid);
    if (y.cost != x.cost || y.conditional.size() != x.conditional.size()) return false;
    auto same = [&](const std::vector<AtomId>& xs, const std::vector<AtomId>& ys) {
      if (!map_list(xs, m_tmp)) return false;
      m_tmp2.clear();
      for (AtomId a : ys) m_tmp2.push_back(a.value);
      return m_tmp == m_tmp2;  // both sorted: ground action lists are sorted by id
    };
    if (!same(x.pre_pos, y.pre_pos) || !same(x.pre_neg, y.pre_neg) || !same(x.add, y.add) || !same(x.del, y.del))
      return false;
    if (x.conditional.empty()) return true;
    // Conditional effects may come in another order: compare them as sorted lists of encoded effects.
    std::vector<std::vector<std::uint32_t>> ex, ey;
    for (const ConditionalEffect& ce : x.conditional) {
      std::vector<std::uint32_t> enc;
      for (const auto* list : {&ce.pre_pos, &ce.pre_neg, &ce.add, &ce.del}) {
        if (!map_list(*list, m_tmp)) return false;
        enc.insert(enc.end(), m_tmp.begin(), m_tmp.end());
        enc.push_back(UINT32_MAX);
      }
      ex.push_back(std::move(enc));
    }
    for (const ConditionalEffect& ce : y.conditional) {
      std::vector<std::uint32_t> enc;
      for (const auto* list : {&ce.pre_pos, &ce.pre_neg, &ce.add, &ce.del}) append_sorted(*list, enc);
      ey.push_back(std::move(enc));
    }
    std::sort(ex.begin(), ex.end());
    std::sort(ey.begin(), ey.end());
    return ex == ey;
  }

  const GroundedTask& m_task;
  const State& m_start;
  std::vector<std::vector<AtomId>> m_atoms_of, m_marked_of;
  std::vector<std::vector<std::size_t>> m_statics_of;
  std::vector<std::vector<ActionId>> m_actions_of;
  std::vector<std::uint8_t> m_goal;  // per atom: 0, 1 positive goal, 2 negative goal
  std::vector<GroundAtom> m_statics;
  std::unordered_set<GroundAtom, GroundAtomHash> m_static_set;
  std::vector<std::uint32_t> m_tmp, m_tmp2;
  mutable GroundAtom m_scratch;
  ObjectId m_a, m_b;
};

}  // namespace

ObjectSymmetries ObjectSymmetries::find(const GroundedTask& task, const State& start) {
  ObjectSymmetries sym;
  sym.m_task = &task;
  const std::size_t n = task.task().objects().size();
  sym.m_class_of.assign(n, -1);
  sym.m_involved.assign(task.num_atoms(), 0);
  if (!task.impossible_goals().empty()) return sym;  // unsolvable anyway: nothing to gain
  if (task.has_axioms()) return sym;                 // the swap test reads actions, not axioms: no symmetry is proven

  SwapTester tester(task, start);
  // Domain constants (the first ids) can be named by the schemas: they are never permuted.
  const std::size_t first = task.domain().constants().size();
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> groups;  // signature -> indices into `classes`
  std::vector<std::vector<ObjectId>> classes;
  std::size_t tests = 0;
  for (std::size_t i = first; i < n; ++i) {
    const ObjectId o{static_cast<std::uint32_t>(i)};
    auto& group = groups[tester.signature(o)];
    bool placed = false;
    for (std::size_t c : group) {
      if (tests >= max_tests) break;
      ++tests;
      if (tester.swappable(classes[c].front(), o)) {
        classes[c].push_back(o);
        placed = true;
        break;
      }
    }
    if (!placed) {
      group.push_back(classes.size());
      classes.push_back({o});
    }
  }
  for (auto& c : classes) {
    if (c.size() < 2) continue;
    for (ObjectId o : c) sym.m_class_of[o.index()] = static_cast<std::int32_t>(sym.m_classes.size());
    sym.m_classes.push_back(std::move(c));
  }
  if (sym.m_classes.empty()) return sym;
  for (std::uint32_t i = 0; i < task.num_atoms(); ++i)
    for (ObjectId o : task.atom(AtomId{i}).args)
      if (sym.m_class_of[o.index()] >= 0) sym.m_involved[i] = 1;
  sym.m_sig1.assign(n, 0);
  sym.m_sig2.assign(n, 0);
  sym.m_perm.resize(n);
  for (std::size_t i = 0; i < n; ++i) sym.m_perm[i] = ObjectId{static_cast<std::uint32_t>(i)};
  return sym;
}

std::size_t ObjectSymmetries::num_symmetric_objects() const {
  std::size_t k = 0;
  for (const auto& c : m_classes) k += c.size();
  return k;
}

void ObjectSymmetries::canonicalize(const State& s, State& out, std::vector<ObjectId>* perm) const {
  assert(&s != &out && s.size() == out.size());
  const GroundedTask& task = *m_task;
  auto& words = out.words();
  std::fill(words.begin(), words.end(), 0);
  m_true.clear();
  const auto& in = s.words();
  for (std::size_t w = 0; w < in.size(); ++w) {
    std::uint64_t bits = in[w];
    while (bits) {
      const auto i = static_cast<std::uint32_t>(w * 64 + static_cast<std::size_t>(std::countr_zero(bits)));
      bits &= bits - 1;
      if (m_involved[i])
        m_true.push_back(i);
      else
        words[i >> 6] |= std::uint64_t{1} << (i & 63);  // no permuted object: a fixed point
    }
  }
  // Signatures: per object of a class, a multiset hash of (predicate, position, the other arguments' colours) over
  // its true atoms; round one colours class members by their class, round two by their round-one signature.
  // Only class members get signatures, so only theirs need clearing (canonicalize runs once per generated state).
  for (const auto& cls : m_classes)
    for (ObjectId o : cls) m_sig1[o.index()] = m_sig2[o.index()] = 0;
  auto colour = [&](ObjectId x, ObjectId self, const std::vector<std::uint64_t>* refined) -> std::uint64_t {
    if (x == self) return 1ULL << 62;
    const std::int32_t c = m_class_of[x.index()];
    if (c < 0) return x.value;
    return refined ? (*refined)[x.index()] : (1ULL << 61) | static_cast<std::uint64_t>(c);
  };
  for (int round = 0; round < 2; ++round) {
    auto& sig = round == 0 ? m_sig1 : m_sig2;
    const std::vector<std::uint64_t>* refined = round == 0 ? nullptr : &m_sig1;
    for (std::uint32_t i : m_true) {
      const GroundAtom& a = task.atom(AtomId{i});
      for (std::size_t p = 0; p < a.args.size(); ++p) {
        const ObjectId o = a.args[p];
        if (m_class_of[o.index()] < 0) continue;
        std::uint64_t h = mix((std::uint64_t{a.predicate.value} << 8) | p);
        for (std::size_t q = 0; q < a.args.size(); ++q)
          if (q != p) h = mix(h ^ colour(a.args[q], o, refined));
        sig[o.index()] += mix(h);
      }
    }
  }
  // Each class's objects, ordered by signature (then id), take the class's ids in increasing order.
  bool identity = true;
  for (const auto& cls : m_classes) {
    m_order.resize(cls.size());
    std::iota(m_order.begin(), m_order.end(), 0U);
    std::sort(m_order.begin(), m_order.end(), [&](std::uint32_t x, std::uint32_t y) {
      const ObjectId a = cls[x], b = cls[y];
      if (m_sig2[a.index()] != m_sig2[b.index()]) return m_sig2[a.index()] < m_sig2[b.index()];
      if (m_sig1[a.index()] != m_sig1[b.index()]) return m_sig1[a.index()] < m_sig1[b.index()];
      return a < b;
    });
    for (std::size_t k = 0; k < cls.size(); ++k) {
      m_perm[cls[m_order[k]].index()] = cls[k];
      identity = identity && m_order[k] == k;
    }
  }
  for (std::uint32_t i : m_true) {
    const AtomId m = identity ? AtomId{i} : map_atom(AtomId{i}, m_perm);
    assert(m.valid());
    words[m.index() >> 6] |= std::uint64_t{1} << (m.index() & 63);
  }
  if (perm) *perm = m_perm;
}

AtomId ObjectSymmetries::map_atom(AtomId a, const std::vector<ObjectId>& perm) const {
  return image_of_atom(
      *m_task, a, [&perm](ObjectId o) { return perm[o.index()]; }, m_scratch_atom);
}

ActionId ObjectSymmetries::map_action(ActionId a, const std::vector<ObjectId>& perm) const {
  return image_of_action(*m_task, a, [&perm](ObjectId o) { return perm[o.index()]; });
}

std::vector<ActionId> unfold_plan(const GroundedTask& task, const ObjectSymmetries& symmetries, const State& start,
                                  const std::vector<ActionId>& plan_on_representatives) {
  if (symmetries.empty()) return plan_on_representatives;
  // rep_i = pi_i(successor of rep_{i-1}); the real state s_i = rho_i(rep_i) with rho_0 = pi_0^-1 and
  // rho_i = rho_{i-1} o pi_i^-1, and the real action of step i is rho_{i-1}(a_i).
  State rep = task.make_state(), next = task.make_state(), succ = task.make_state();
  std::vector<ObjectId> pi, rho, inverse;
  symmetries.canonicalize(start, rep, &pi);
  const std::size_t n = pi.size();
  rho.resize(n);
  for (std::size_t o = 0; o < n; ++o) rho[pi[o].index()] = ObjectId{static_cast<std::uint32_t>(o)};
  std::vector<ActionId> plan;
  plan.reserve(plan_on_representatives.size());
  for (ActionId a : plan_on_representatives) {
    plan.push_back(symmetries.map_action(a, rho));
    assert(plan.back().valid());
    succ = rep;
    task.apply(task.action(a), rep, succ);
    symmetries.canonicalize(succ, next, &pi);
    inverse.resize(n);
    for (std::size_t o = 0; o < n; ++o) inverse[pi[o].index()] = ObjectId{static_cast<std::uint32_t>(o)};
    std::vector<ObjectId> composed(n);
    for (std::size_t x = 0; x < n; ++x) composed[x] = rho[inverse[x].index()];
    rho = std::move(composed);
    std::swap(rep, next);
  }
  return plan;
}

}  // namespace t2r::engine::search
