#include <cassert>
#include <unordered_map>
#include <vector>

#include "open_list.hpp"
#include "search_space.hpp"
#include "t2r/engine/search/search.hpp"

namespace t2r::engine::search {

using detail::PerState;
using detail::relaxed_unreachable;
using detail::SearchSpace;

namespace {

// Novelty (Lipovetzky and Geffner's width, partitioned by h as in best-first width search): a state is novel if one
// of its atoms was true in no state evaluated before with the same h. On a plateau the first states that move one
// truck somewhere are novel; the combinations of such moves are not, so they wait behind the novel states wherever
// those are, including states of a higher h that lead off the plateau.
class NoveltyTable {
 public:
  explicit NoveltyTable(std::size_t words) : m_words(words) {}
  // Whether `s` is novel among the states of value `h` seen so far; records its atoms.
  bool check(const State& s, Cost h) {
    auto& seen = m_seen[h];
    if (seen.empty()) seen.assign(m_words, 0);
    const auto& w = s.words();
    bool novel = false;
    for (std::size_t i = 0; i < m_words; ++i) {
      novel = novel || (w[i] & ~seen[i]) != 0;
      seen[i] |= w[i];
    }
    return novel;
  }
  std::size_t memory_bytes() const { return m_seen.size() * (m_words * 8 + 48); }

 private:
  std::size_t m_words;
  std::unordered_map<Cost, std::vector<std::uint64_t>> m_seen;
};

// An h-ordered open list in two parts: entries whose parent was novel pop first.
struct SplitQueue {
  detail::BucketQueue novel, rest;
  bool empty() const { return novel.empty() && rest.empty(); }
  void push(bool is_novel, Cost h, std::uint32_t id) { (is_novel ? novel : rest).push(h, 0, id); }
  std::uint32_t pop() {
    Cost k1 = 0, k2 = 0;
    return novel.empty() ? rest.pop(k1, k2) : novel.pop(k1, k2);
  }
  std::size_t memory_bytes() const { return novel.memory_bytes() + rest.memory_bytes(); }
};

}  // namespace

// Lazy greedy best-first search: a state is evaluated when it is expanded; its successors enter the open lists with
// its h. With preferred operators, successors reached by one also enter a second list, and the search alternates
// between the lists, favouring the preferred one for 1000 expansions after each new best h (as Fast Downward's
// lazy_greedy with boosting). With novelty, the successors of novel states come first in each list.
SearchResult gbfs(const GroundedTask& task, const State& start, Heuristic& h, const SearchOptions& options) {
  assert(start.size() == task.num_atoms());
  SearchSpace space(task, options);
  if (!relaxed_reachable(task, start)) return relaxed_unreachable(space);
  SplitQueue all, pref;
  NoveltyTable novelty(space.registry().words_per_state());
  std::int64_t prio_all = 0, prio_pref = 0;
  auto info = space.info();
  auto& stats = space.stats();
  std::vector<ActionId> preferred;
  std::vector<std::uint8_t> is_preferred(task.num_actions(), 0);
  const bool use_pref = options.preferred_operators;
  Cost best_h = Heuristic::infinity;

  const StateId root = space.insert(start).first;
  all.push(true, 0, root.value);
  bool first = true;
  auto open_bytes = [&] { return all.memory_bytes() + pref.memory_bytes() + novelty.memory_bytes(); };
  // `all` holds every entry, so the search ends when it is empty; `pref` holds copies.
  while (!all.empty()) {
    std::uint32_t raw = 0;
    if (!pref.empty() && prio_pref <= prio_all) {
      raw = pref.pop();
      ++prio_pref;
    } else {
      raw = all.pop();
      ++prio_all;
    }
    const StateId id{raw};
    if (info[id.index()].closed) continue;
    info[id.index()].closed = 1;
    space.registry().unpack(id, space.current());
    const Cost hv = h.evaluate(space.current(), use_pref ? &preferred : nullptr);
    ++stats.evaluated;
    if (first) {
      stats.initial_h = hv;
      first = false;
      if (hv == Heuristic::infinity) return relaxed_unreachable(space);
    }
    if (hv == Heuristic::infinity) continue;
    if (task.is_goal(space.current())) return space.solved(id, open_bytes());
    if (auto limit = space.limit_reached(open_bytes()))
      return space.finish(*limit, UnsolvableReason::None, open_bytes());
    if (hv < best_h) {
      best_h = hv;
      prio_pref -= 1000;
    }
    const bool is_novel = !options.novelty || novelty.check(space.current(), hv);
    for (ActionId a : preferred) is_preferred[a.index()] = 1;
    const Cost g = info[id.index()].g;
    space.expand(id, [&](ActionId a, StateId sid, bool is_new, StateId parent) {
      if (info[sid.index()].closed) return;
      if (is_new) {
        PerState& s = info[sid.index()];
        s.g = g + task.action(a).cost;
        s.parent = parent.value;
        s.action = a.value;
      }
      all.push(is_novel, hv, sid.value);
      if (is_preferred[a.index()]) pref.push(is_novel, hv, sid.value);
    });
    for (ActionId a : preferred) is_preferred[a.index()] = 0;
  }
  return space.finish(SearchStatus::Unsolvable, UnsolvableReason::SearchSpaceExhausted, open_bytes());
}

}  // namespace t2r::engine::search
