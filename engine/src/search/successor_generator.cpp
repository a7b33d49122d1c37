#include "t2r/engine/search/successor_generator.hpp"

#include <algorithm>
#include <cassert>
#include <limits>
#include <utility>

#include "compressed_rows.hpp"

namespace t2r::engine::search {

namespace {

struct Item {
  ActionId action;
  std::vector<std::pair<std::uint32_t, bool>> conds;  // sorted by atom; true = must hold
  std::size_t pos = 0;                                // conditions already tested above the current node
};

struct BuildTask {
  std::int32_t node;
  std::vector<Item*> items;
};

}  // namespace

SuccessorGenerator::SuccessorGenerator(const GroundedTask& task) {
  m_words = (task.num_atoms() + 63) / 64;
  if (task.num_actions() * std::max<std::size_t>(m_words, 1) <= linear_limit) {
    m_linear = true;
    m_masks.assign(task.num_actions() * 2 * m_words, 0);
    // Each action is filed under its key: the positive precondition atom that the fewest actions need (a rarely
    // shared atom is rarely true, so few actions are tested per true atom).
    std::vector<std::uint32_t> needed_by(task.num_atoms(), 0);
    for (const GroundAction& a : task.actions())
      for (AtomId p : a.pre_pos) ++needed_by[p.value];
    std::vector<std::pair<std::uint32_t, std::uint32_t>> keyed;  // (key atom, action), in descending action order
    for (std::size_t i = task.num_actions(); i-- > 0;) {
      const GroundAction& a = task.actions()[i];
      std::uint64_t* pos = m_masks.data() + i * 2 * m_words;
      std::uint64_t* neg = pos + m_words;
      for (AtomId p : a.pre_pos) pos[p.value >> 6] |= std::uint64_t{1} << (p.value & 63);
      for (AtomId p : a.pre_neg) neg[p.value >> 6] |= std::uint64_t{1} << (p.value & 63);
      std::uint32_t key = no_key;
      for (AtomId p : a.pre_pos)
        if (key == no_key || needed_by[p.value] < needed_by[key]) key = p.value;
      if (key == no_key)
        m_unkeyed.push_back(ActionId{static_cast<std::uint32_t>(i)});
      else
        keyed.emplace_back(key, static_cast<std::uint32_t>(i));
    }
    detail::build_rows(task.num_atoms(), keyed, m_key_start, m_keyed);
    return;
  }
  std::vector<Item> items(task.num_actions());
  for (std::size_t i = 0; i < task.num_actions(); ++i) {
    const GroundAction& a = task.actions()[i];
    items[i].action = ActionId{static_cast<std::uint32_t>(i)};
    for (AtomId p : a.pre_pos) items[i].conds.emplace_back(p.value, true);
    for (AtomId p : a.pre_neg) items[i].conds.emplace_back(p.value, false);
    std::sort(items[i].conds.begin(), items[i].conds.end());
  }
  BuildTask root{0, {}};
  for (auto& it : items) root.items.push_back(&it);
  m_nodes.emplace_back();
  std::vector<BuildTask> work;
  work.push_back(std::move(root));
  while (!work.empty()) {
    BuildTask t = std::move(work.back());
    work.pop_back();
    std::vector<Item*> rest;
    m_nodes[t.node].leaf_begin = static_cast<std::uint32_t>(m_leaf_actions.size());
    for (Item* it : t.items) {
      if (it->pos == it->conds.size())
        m_leaf_actions.push_back(it->action);
      else
        rest.push_back(it);
    }
    m_nodes[t.node].leaf_end = static_cast<std::uint32_t>(m_leaf_actions.size());
    // The items by the atom they test next: each atom's group gets a node that tests it, and the nodes of one task
    // form a don't-care chain in atom order. Sorting once keeps the build O(n log n) per level where peeling off
    // one atom at a time copied the remaining items for every atom (blocksworld with 100 blocks: 0.7 s).
    std::stable_sort(rest.begin(), rest.end(),
                     [](const Item* a, const Item* b) { return a->conds[a->pos].first < b->conds[b->pos].first; });
    std::int32_t node = t.node;
    for (std::size_t g = 0; g < rest.size();) {
      const std::uint32_t atom = rest[g]->conds[rest[g]->pos].first;
      std::vector<Item*> on_true, on_false;
      std::size_t e = g;
      for (; e < rest.size() && rest[e]->conds[rest[e]->pos].first == atom; ++e) {
        Item* it = rest[e];
        const bool must_hold = it->conds[it->pos].second;
        ++it->pos;
        // An action needing the atom both true and false is never applicable: drop it.
        if (it->pos < it->conds.size() && it->conds[it->pos].first == atom) continue;
        (must_hold ? on_true : on_false).push_back(it);
      }
      auto child = [&](std::vector<Item*>& group) -> std::int32_t {
        if (group.empty()) return -1;
        auto id = static_cast<std::int32_t>(m_nodes.size());
        m_nodes.emplace_back();
        work.push_back(BuildTask{id, std::move(group)});
        return id;
      };
      // child() grows m_nodes, so nodes are addressed by index after the calls, never through a reference.
      const std::int32_t a = child(on_true);
      const std::int32_t b = child(on_false);
      m_nodes[node].atom = atom;
      m_nodes[node].if_true = a;
      m_nodes[node].if_false = b;
      g = e;
      if (g < rest.size()) {
        const auto next = static_cast<std::int32_t>(m_nodes.size());
        m_nodes.emplace_back();
        const auto leaves = static_cast<std::uint32_t>(m_leaf_actions.size());
        m_nodes[next].leaf_begin = m_nodes[next].leaf_end = leaves;
        m_nodes[node].dont_care = next;
        node = next;
      }
    }
  }
}

void SuccessorGenerator::applicable(const State& s, std::vector<ActionId>& out) const {
  out.clear();
  if (m_linear) {
    const std::uint64_t* words = s.words().data();
    for (ActionId a : m_unkeyed)
      if (preconditions_hold(a, words)) out.push_back(a);
    for (std::size_t k = 0; k < m_words; ++k) {
      for (std::uint64_t bits = words[k]; bits != 0; bits &= bits - 1) {
        const std::size_t atom = k * 64 + static_cast<std::size_t>(__builtin_ctzll(bits));
        for (std::uint32_t j = m_key_start[atom]; j < m_key_start[atom + 1]; ++j) {
          const ActionId a{m_keyed[j]};
          if (preconditions_hold(a, words)) out.push_back(a);
        }
      }
    }
    // Descending ids; the list is short, and insertion by hand avoids std::sort's library moves.
    for (std::size_t i = 1; i < out.size(); ++i) {
      const ActionId x = out[i];
      std::size_t j = i;
      for (; j > 0 && out[j - 1].value < x.value; --j) out[j] = out[j - 1];
      out[j] = x;
    }
    return;
  }
  if (m_nodes.empty()) return;
  const std::uint64_t* words = s.words().data();
  m_stack.clear();
  m_stack.push_back(0);
  while (!m_stack.empty()) {
    const Node& n = m_nodes[static_cast<std::size_t>(m_stack.back())];
    m_stack.pop_back();
    out.insert(out.end(), m_leaf_actions.begin() + n.leaf_begin, m_leaf_actions.begin() + n.leaf_end);
    if (n.dont_care >= 0) m_stack.push_back(n.dont_care);
    if (n.if_true < 0 && n.if_false < 0) continue;
    const bool value = (words[n.atom >> 6] >> (n.atom & 63)) & 1u;
    const std::int32_t next = value ? n.if_true : n.if_false;
    if (next >= 0) m_stack.push_back(next);
  }
}

}  // namespace t2r::engine::search
