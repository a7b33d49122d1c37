#include <algorithm>
#include <cassert>
#include <limits>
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

// A state's successors ordered from the worst fit with the heuristics' relaxed plans (PlanFit, summed over the
// heuristics) to the best: the lists are last-in first-out among equal keys, so the best is taken first. The sort is
// stable, so ties keep the generator's order.
class PlanFitOrder {
 public:
  explicit PlanFitOrder(const std::vector<Heuristic*>& heuristics) : m_heuristics(heuristics) {}
  const std::vector<ActionId>& operator()(const std::vector<ActionId>& actions) {
    m_fits.clear();
    for (ActionId a : actions) {
      PlanFit f;
      for (Heuristic* h : m_heuristics) f += h->plan_fit(a);
      m_fits.emplace_back(f, a);
    }
    std::stable_sort(m_fits.begin(), m_fits.end(),
                     [](const auto& x, const auto& y) { return x.first.worse_than(y.first); });
    m_ordered.clear();
    for (const auto& [f, a] : m_fits) m_ordered.push_back(a);
    return m_ordered;
  }

 private:
  const std::vector<Heuristic*>& m_heuristics;
  std::vector<std::pair<PlanFit, ActionId>> m_fits;
  std::vector<ActionId> m_ordered;
};

// The heuristics' values in the state being expanded, which actions each prefers, and whether one found a new best.
class Evaluations {
 public:
  Evaluations(const std::vector<Heuristic*>& heuristics, std::size_t num_actions, bool use_preferred)
      : m_heuristics(heuristics),
        m_use_preferred(use_preferred),
        m_h(heuristics.size()),
        m_best(heuristics.size(), Heuristic::infinity),
        m_is_preferred(num_actions, 0) {}

  // Evaluates every heuristic in `s` until one finds a dead end.
  void evaluate(const State& s) {
    for (ActionId a : m_preferred) m_is_preferred[a.index()] = 0;
    m_preferred.clear();
    m_dead = m_progress = false;
    for (std::size_t i = 0; i < m_heuristics.size() && !m_dead; ++i) {
      m_h[i] = m_heuristics[i]->evaluate(s, m_use_preferred ? &m_more : nullptr);
      m_dead = m_h[i] == Heuristic::infinity;
      if (m_h[i] < m_best[i]) {
        m_best[i] = m_h[i];
        m_progress = true;
      }
      for (ActionId a : m_more) {
        if (!m_is_preferred[a.index()]) m_preferred.push_back(a);
        m_is_preferred[a.index()] |= static_cast<std::uint8_t>(1u << i);
      }
    }
  }
  bool dead() const { return m_dead; }
  bool progress() const { return m_progress; }
  Cost h(std::size_t i) const { return m_h[i]; }
  // Whether heuristic i prefers action a.
  bool prefers(std::size_t i, ActionId a) const { return (m_is_preferred[a.index()] >> i & 1u) != 0; }

 private:
  const std::vector<Heuristic*>& m_heuristics;
  bool m_use_preferred;
  std::vector<Cost> m_h, m_best;
  std::vector<ActionId> m_preferred, m_more;
  std::vector<std::uint8_t> m_is_preferred;  // bit i: heuristic i prefers the action
  bool m_dead = false, m_progress = false;
};

}  // namespace

// Lazy greedy best-first search: a state is evaluated when it is expanded; its successors enter the open lists with
// its h, as (parent, action) entries (Fast Downward's lazy search), so a successor is made and stored only when it
// is taken from a list: with hundreds of successors per state most are never taken (logistics with 200 packages:
// 14 GB of stored successors after two minutes otherwise). With preferred operators, successors reached by one also
// enter a second list, and the search alternates between the lists, favouring the preferred ones for 1000
// expansions after each new best h (as Fast Downward's lazy_greedy with boosting). With several heuristics, each has
// its own pair of lists and the search takes them in turn (LAMA's alternation); a successor enters heuristic i's
// preferred list when heuristic i prefers its action (Fast Downward pools the preferred operators of all heuristics
// instead: measured twice as slow on logistics p10, docs/performance.md). With novelty, the successors of novel
// states come first in each list, novel by the value of that list's heuristic. Among one state's successors, the one
// whose action fits the heuristics' relaxed plans best (Heuristic::plan_fit) is taken first.
SearchResult gbfs(const GroundedTask& task, const State& start, const std::vector<Heuristic*>& heuristics,
                  const SearchOptions& options) {
  assert(start.size() == task.num_atoms());
  assert(!heuristics.empty() && heuristics.size() <= max_gbfs_heuristics);
  SearchSpace space(task, options);
  if (!relaxed_reachable(task, start)) return relaxed_unreachable(space);
  const bool use_pref = options.preferred_operators;
  // Lists 2i and 2i+1 are heuristic i's list of all successors and of preferred ones; they hold indices into
  // `entries`, one per generated successor, shared by the lists it is in.
  struct List {
    SplitQueue queue;
    std::int64_t priority = 0;
  };
  struct Entry {
    std::uint32_t parent, action;  // no_parent: the start state
  };
  const std::size_t nh = heuristics.size();
  std::vector<List> lists(2 * nh);
  std::vector<Entry> entries{{detail::no_parent, detail::no_parent}};
  std::vector<NoveltyTable> novelty(nh, NoveltyTable(space.registry().words_per_state()));
  auto info = space.info();
  auto& stats = space.stats();
  Evaluations eval(heuristics, task.num_actions(), use_pref);
  PlanFitOrder by_plan_fit(heuristics);

  for (std::size_t i = 0; i < nh; ++i) lists[2 * i].queue.push(true, 0, 0);
  bool first = true;
  auto open_bytes = [&] {
    std::size_t b = entries.capacity() * sizeof(Entry);
    for (const auto& n : novelty) b += n.memory_bytes();
    for (const auto& l : lists) b += l.queue.memory_bytes();
    return b;
  };
  // The lists of all successors hold every entry, so the search ends when they are empty; preferred lists hold copies.
  for (;;) {
    List* pick = nullptr;
    for (auto& l : lists)
      if (!l.queue.empty() && (!pick || l.priority < pick->priority)) pick = &l;
    if (!pick) break;
    ++pick->priority;
    const Entry e = entries[pick->queue.pop()];
    const bool is_root = e.parent == detail::no_parent;
    if (is_root) space.current() = start;
    auto [id, is_new] =
        is_root ? space.insert(space.current()) : space.insert_successor(StateId{e.parent}, ActionId{e.action});
    {
      // Every stored state has been expanded: a duplicate is not expanded again, but a cheaper path to it becomes its
      // path. The states below it keep their g, so g only ever overestimates along the path and parent links
      // cannot form a cycle (a state's g stays at least its parent's g plus the action's cost); the plan's cost is
      // summed from its actions.
      PerState& s = info[id.index()];
      const Cost g = is_root ? 0 : info[e.parent].g + task.action(ActionId{e.action}).cost;
      if (is_new || g < s.g) {
        s.g = g;
        s.parent = is_root ? detail::no_parent : e.parent;
        s.action = is_root ? detail::no_parent : e.action;
      }
      if (!is_new) continue;
      s.closed = 1;
    }
    eval.evaluate(space.current());
    ++stats.evaluated;
    if (first) {
      stats.initial_h = eval.h(0);
      first = false;
      if (eval.dead()) return relaxed_unreachable(space);
    }
    if (eval.dead()) continue;
    if (task.is_goal(space.current())) {
      SearchResult r = space.solved(id, open_bytes());
      r.plan = detail::shorten_plan(task, space.generator(), start, r.plan, options.action_filter);
      r.cost = plan_cost(task, r.plan);
      r.statistics.search_seconds = space.seconds();
      return r;
    }
    if (auto limit = space.limit_reached(open_bytes()))
      return space.finish(*limit, UnsolvableReason::None, open_bytes());
    // Entry indices are 32-bit: a search that would need more ends as out of memory (it would be at 32 GB).
    if (entries.size() > std::numeric_limits<std::uint32_t>::max() - task.num_actions())
      return space.finish(SearchStatus::MemoryLimit, UnsolvableReason::None, open_bytes());
    if (eval.progress())
      for (std::size_t i = 0; i < nh; ++i) lists[2 * i + 1].priority -= 1000;
    // Each heuristic's lists are split by novelty among the states of its own value: split by the first
    // heuristic's value, the landmark count's lists put first what is novel to h_FF, and on kitchen_clean with
    // 40 ingredients ff,lmcount ran out of its 10 s after 967,680 expansions (now 17,886).
    std::uint32_t novel_for = 0;  // bit i: novel among the states evaluated before with heuristic i's value
    for (std::size_t i = 0; i < nh; ++i)
      if (!options.novelty || novelty[i].check(space.current(), eval.h(i))) novel_for |= 1u << i;
    const std::vector<ActionId>& successors =
        options.plan_fit_order ? by_plan_fit(space.allowed_actions()) : space.allowed_actions();
    for (ActionId a : successors) {
      const auto index = static_cast<std::uint32_t>(entries.size());
      entries.push_back({id.value, a.value});
      for (std::size_t i = 0; i < nh; ++i) {
        const bool novel_here = (novel_for >> i & 1u) != 0;
        lists[2 * i].queue.push(novel_here, eval.h(i), index);
        if (eval.prefers(i, a)) lists[2 * i + 1].queue.push(novel_here, eval.h(i), index);
      }
    }
  }
  return space.finish(SearchStatus::Unsolvable, UnsolvableReason::SearchSpaceExhausted, open_bytes());
}

SearchResult gbfs(const GroundedTask& task, const State& start, Heuristic& h, const SearchOptions& options) {
  return gbfs(task, start, std::vector<Heuristic*>{&h}, options);
}

}  // namespace t2r::engine::search
