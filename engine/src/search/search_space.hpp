// What every search shares: the state registry, per-state records, limits and statistics (internal to the planner).
#pragma once

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cstdint>
#include <limits>
#include <new>
#include <optional>
#include <utility>
#include <vector>

#include "stubborn_sets.hpp"
#include "t2r/engine/search/search.hpp"
#include "t2r/engine/search/state_registry.hpp"
#include "t2r/engine/search/successor_generator.hpp"
#include "t2r/engine/search/symmetry.hpp"

namespace t2r::engine::search::detail {

using Clock = std::chrono::steady_clock;
constexpr std::uint32_t no_parent = std::numeric_limits<std::uint32_t>::max();
constexpr std::int32_t h_dead = std::numeric_limits<std::int32_t>::max();

inline std::int32_t pack_h(Cost h) {
  if (h == Heuristic::infinity) return h_dead;
  return h >= h_dead ? h_dead - 1 : static_cast<std::int32_t>(h);
}

// 24 bytes: g, h, parent, action and the closed flag, kept in the registry right after the state's words (three
// record words), so finding a state brings its record into the cache with it.
struct PerState {
  Cost g = 0;
  std::int32_t h = 0;
  std::uint32_t parent = no_parent;
  std::uint32_t action = no_parent;
  std::uint8_t closed = 0;
};
static_assert(sizeof(PerState) == 24 && alignof(PerState) <= 8, "PerState fills three registry record words");
constexpr std::size_t per_state_words = sizeof(PerState) / sizeof(std::uint64_t);

// What every search shares: registry, per-state data, limits and statistics.
class SearchSpace {
 public:
  SearchSpace(const GroundedTask& task, const SearchOptions& options)
      : m_task(task),
        m_options(options),
        m_registry(task.num_atoms(), per_state_words),
        m_generator(task),
        m_cur(task.make_state()),
        m_succ(task.make_state()),
        m_start_time(Clock::now()) {}

  const GroundedTask& task() const { return m_task; }
  StateRegistry& registry() { return m_registry; }
  // info[i] is the record of state i; a reference is valid until the next state is registered.
  struct InfoView {
    StateRegistry* registry;
    PerState& operator[](std::size_t i) const {
      return *std::launder(reinterpret_cast<PerState*>(registry->record(StateId{static_cast<std::uint32_t>(i)})));
    }
  };
  InfoView info() { return {&m_registry}; }
  SearchStatistics& stats() { return m_stats; }
  const SuccessorGenerator& generator() const { return m_generator; }
  State& current() { return m_cur; }

  // From now on states are stored as representatives of their orbits under `symmetries` (which must outlive the
  // search), and plans are mapped back to plans from `start`.
  void use_symmetries(const ObjectSymmetries* symmetries, const State& start) {
    m_symmetries = symmetries;
    m_start = start;
    m_canon = m_task.make_state();
    m_stats.symmetry_classes = symmetries->classes().size();
    m_stats.symmetric_objects = symmetries->num_symmetric_objects();
  }

  // From now on successor_as_reached() is kept beside the representative (an incremental heuristic reads it).
  void keep_successors_as_reached() {
    m_keep_reached = true;
    m_reached = m_task.make_state();
  }

  // From now on add_to_batch() expands only the actions of a strong stubborn set (`stubborn` must outlive the search).
  void use_stubborn_sets(StubbornSets* stubborn) { m_stubborn = stubborn; }

  // Registers a state (its orbit's representative, with symmetries); a new one gets default per-state data.
  std::pair<StateId, bool> insert(const State& s) {
    const State& stored = stored_form(s);
    return register_words(stored.words().data(), m_registry.hash(stored.words().data()));
  }

  // Batch expansion (A*): the successors of several states are made and hashed first and their hash slots
  // prefetched, then the rows of likely matches, and only then are they registered, so the registry's cache misses
  // of the whole batch overlap (one expansion has too few successors to hide the memory latency).
  //   begin_batch(); then for each state: unpack it into current() and call add_to_batch(id);
  //   prefetch_batch(); then register_batch(j, f) for the states j = 0, 1, ... that are still to be expanded.
  void begin_batch() {
    m_batch_ids.clear();
    m_batch_begin.assign(1, 0);
  }
  // Makes the allowed successors of current() (registered as `id`), counted as expanded and generated.
  void add_to_batch(StateId id) {
    ++m_stats.expanded;
    m_generator.applicable(m_cur, m_ops);
    if (m_stubborn && m_stubborn->enabled()) m_stats.pruned += m_stubborn->prune(m_cur, m_ops);
    const std::size_t w = m_registry.words_per_state();
    std::size_t k = m_batch_begin.back();
    for (ActionId a : m_ops) {
      if (m_options.action_filter && !m_options.action_filter(m_cur, a)) {
        ++m_stats.filtered;
        continue;
      }
      assert(m_task.is_applicable(a, m_cur));
      copy_words(m_succ.words().data(), m_cur.words().data(), w);
      m_task.apply(m_task.action(a), m_cur, m_succ);
      if (m_buffer.size() < (k + 1) * w) m_buffer.resize((k + 1) * w * 2);
      copy_words(m_buffer.data() + k * w, stored_form(m_succ).words().data(), w);
      if (m_symmetries && m_keep_reached) {
        if (m_reached_buffer.size() < (k + 1) * w) m_reached_buffer.resize((k + 1) * w * 2);
        copy_words(m_reached_buffer.data() + k * w, m_succ.words().data(), w);
      }
      if (m_hashes.size() <= k) {
        m_hashes.resize(k + 1);
        m_batch_actions.resize(k + 1);
      }
      m_hashes[k] = m_registry.hash(m_buffer.data() + k * w);
      m_batch_actions[k] = a;
      m_registry.prefetch(m_hashes[k]);
      ++k;
    }
    m_stats.generated += k - m_batch_begin.back();
    m_batch_ids.push_back(id);
    m_batch_begin.push_back(k);
  }
  void prefetch_batch() const {
    for (std::size_t i = 0; i < m_batch_begin.back(); ++i) m_registry.prefetch_match(m_hashes[i]);
  }
  // Calls f(action, successor_id, is_new, parent) for every successor of the j-th state of the batch; during the call
  // successor_state() is that successor.
  template <class F>
  void register_batch(std::size_t j, F&& f) {
    const std::size_t w = m_registry.words_per_state();
    for (std::size_t i = m_batch_begin[j]; i < m_batch_begin[j + 1]; ++i) {
      const std::uint64_t* words = m_buffer.data() + i * w;
      auto [sid, is_new] = register_words(words, m_hashes[i]);
      copy_words(m_succ.words().data(), words, w);
      if (m_symmetries && m_keep_reached) copy_words(m_reached.words().data(), m_reached_buffer.data() + i * w, w);
      f(m_batch_actions[i], sid, is_new, m_batch_ids[j]);
    }
  }
  StateId batch_state(std::size_t j) const { return m_batch_ids[j]; }
  std::size_t batch_size() const { return m_batch_ids.size(); }

  // Lazy expansion (greedy search): the allowed applicable actions of the current state, counted as expanded and
  // generated, without making the successors; insert_successor() makes one when the search takes it.
  const std::vector<ActionId>& allowed_actions() {
    ++m_stats.expanded;
    m_generator.applicable(m_cur, m_ops);
    if (m_options.action_filter) {
      const std::size_t before = m_ops.size();
      std::erase_if(m_ops, [&](ActionId a) { return !m_options.action_filter(m_cur, a); });
      m_stats.filtered += before - m_ops.size();
    }
    m_stats.generated += m_ops.size();
    return m_ops;
  }
  // Makes the successor of registered state `parent` by `a` in current() and registers it.
  std::pair<StateId, bool> insert_successor(StateId parent, ActionId a) {
    m_registry.unpack(parent, m_cur);
    assert(m_task.is_applicable(a, m_cur));
    m_task.apply(m_task.action(a), m_cur, m_cur);
    return insert(m_cur);
  }

  // The successor being reported (with symmetries: its representative, which is what was registered).
  const State& successor_state() const { return m_succ; }
  // The successor as the action made it (with symmetries, successor_state() is its representative), after
  // keep_successors_as_reached().
  const State& successor_as_reached() const { return m_symmetries && m_keep_reached ? m_reached : m_succ; }

  // A limit that has been reached, checked every few dozen units of work (expansions plus evaluations).
  std::optional<SearchStatus> limit_reached(std::size_t open_bytes) {
    if (m_options.node_limit != 0 && m_stats.expanded >= m_options.node_limit) return SearchStatus::NodeLimit;
    const std::uint64_t work = m_stats.expanded + m_stats.evaluated;
    if (work < m_next_check) return std::nullopt;
    m_next_check = work + 64;
    if (m_options.time_limit_seconds > 0 && seconds() >= m_options.time_limit_seconds) return SearchStatus::TimeLimit;
    if (m_options.memory_limit_mb != 0 && memory_bytes(open_bytes) >= m_options.memory_limit_mb * 1024 * 1024)
      return SearchStatus::MemoryLimit;
    return std::nullopt;
  }

  double seconds() const { return std::chrono::duration<double>(Clock::now() - m_start_time).count(); }
  std::size_t memory_bytes(std::size_t open_bytes) const { return m_registry.memory_bytes() + open_bytes; }

  std::vector<ActionId> extract_plan(StateId goal) const {
    std::vector<ActionId> plan;
    for (std::uint32_t s = goal.value; record(s).parent != no_parent; s = record(s).parent)
      plan.push_back(ActionId{record(s).action});
    std::reverse(plan.begin(), plan.end());
    return m_symmetries ? unfold_plan(m_task, *m_symmetries, m_start, plan) : plan;
  }

  SearchResult finish(SearchStatus status, UnsolvableReason reason, std::size_t open_bytes) {
    SearchResult r;
    r.status = status;
    r.reason = reason;
    m_stats.search_seconds = seconds();
    m_stats.registered_states = m_registry.size();
    m_stats.state_memory_bytes = memory_bytes(open_bytes);
    m_stats.peak_memory_kb = peak_memory_kb();
    r.statistics = m_stats;
    return r;
  }
  SearchResult solved(StateId goal, std::size_t open_bytes) {
    SearchResult r = finish(SearchStatus::Solved, UnsolvableReason::None, open_bytes);
    r.plan = extract_plan(goal);
    r.cost = plan_cost(m_task, r.plan);  // greedy search's g may overestimate (greedy.cpp)
    return r;
  }

 private:
  // What the registry stores for `s`: its orbit's representative with symmetries, else `s` itself.
  const State& stored_form(const State& s) {
    if (!m_symmetries) return s;
    m_symmetries->canonicalize(s, m_canon);
    return m_canon;
  }
  std::pair<StateId, bool> register_words(const std::uint64_t* words, std::uint64_t hash) {
    auto r = m_registry.insert(words, hash);
    if (r.second) new (m_registry.record(r.first)) PerState{};
    return r;
  }
  const PerState& record(std::uint32_t s) const {
    return *std::launder(reinterpret_cast<const PerState*>(m_registry.record(StateId{s})));
  }

  const GroundedTask& m_task;
  const SearchOptions& m_options;
  StateRegistry m_registry;
  SuccessorGenerator m_generator;
  std::vector<ActionId> m_ops;
  std::vector<std::uint64_t> m_buffer, m_reached_buffer, m_hashes;
  std::vector<ActionId> m_batch_actions;
  std::vector<StateId> m_batch_ids;
  std::vector<std::size_t> m_batch_begin;
  State m_cur, m_succ;
  const ObjectSymmetries* m_symmetries = nullptr;
  StubbornSets* m_stubborn = nullptr;
  bool m_keep_reached = false;
  State m_start, m_canon, m_reached;
  SearchStatistics m_stats;
  Clock::time_point m_start_time;
  std::uint64_t m_next_check = 0;
};

// shorten_plan() (search.hpp) with the search's own successor generator.
std::vector<ActionId> shorten_plan(const GroundedTask& task, const SuccessorGenerator& generator, const State& start,
                                   std::vector<ActionId> plan, const ActionFilter& filter);

inline SearchResult relaxed_unreachable(SearchSpace& space) {
  return space.finish(SearchStatus::Unsolvable, UnsolvableReason::GoalRelaxedUnreachable, 0);
}

}  // namespace t2r::engine::search::detail
