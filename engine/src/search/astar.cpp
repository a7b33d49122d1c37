#include <algorithm>
#include <cassert>
#include <optional>

#include "open_list.hpp"
#include "search_space.hpp"
#include "t2r/engine/search/search.hpp"

namespace t2r::engine::search {

namespace {

using detail::h_dead;
using detail::pack_h;
using detail::PerState;
using detail::relaxed_unreachable;
using detail::SearchSpace;

// Symmetry and stubborn sets, as the options allow. Stubborn sets are computed in the state being expanded, which
// with symmetry is its orbit's representative: orbit search with strong stubborn sets stays optimal (Wehrle, Helmert
// and Shleyfman, IJCAI 2015). Motion checks tell objects apart and refuse actions the stubborn set argument counts
// on, so neither is used with an action filter.
void use_pruning(const GroundedTask& task, const State& start, const SearchOptions& options, SearchSpace& space,
                 ObjectSymmetries& symmetries, std::optional<detail::StubbornSets>& stubborn) {
  if (options.action_filter) return;
  if (options.symmetry) {
    symmetries = ObjectSymmetries::find(task, start);
    if (!symmetries.empty()) space.use_symmetries(&symmetries, start);
  }
  if (options.stubborn_sets) {
    stubborn.emplace(task);
    if (stubborn->enabled()) space.use_stubborn_sets(&*stubborn);
  }
}

// Whether the search goes on after reaching `limit`. The heuristic's memory is a cache: at the memory limit it is
// dropped first, and from then on may have half of what the states leave. The search ends when that frees nothing.
template <class Bytes>
bool survives_limit(SearchStatus limit, Heuristic& h, const SearchOptions& options, const Bytes& search_bytes) {
  const std::size_t cached = h.memory_bytes();
  if (limit == SearchStatus::MemoryLimit) h.release_memory();
  if (limit != SearchStatus::MemoryLimit || h.memory_bytes() >= cached) return false;
  const std::size_t limit_bytes = options.memory_limit_mb * 1024 * 1024, used = search_bytes();
  h.cap_memory(used < limit_bytes ? (limit_bytes - used) / 2 : 0);
  return true;
}

// A* and weighted A* (f = g + w*h, ties broken by smaller h), reopening states reached more cheaply.
//
// With a trivial heuristic, states are expanded in batches of up to 16 with the same (f, h) keys, so the cache misses
// of their successors' lookups overlap (SearchSpace::begin_batch). Every state of a batch has the smallest f in the
// open list when it is taken, so a goal among them is optimal as with one state at a time; a state whose g an earlier
// state of its batch lowers (an inconsistent heuristic) has been queued again and is expanded from that entry. An
// informed heuristic expands one state at a time: a batch would delay the last-in first-out ties that head for the
// goal, and its evaluations, not the lookups, take the time.
SearchResult best_first(const GroundedTask& task, const State& start, Heuristic& h, const SearchOptions& options,
                        Cost weight) {
  assert(start.size() == task.num_atoms());
  SearchSpace space(task, options);
  if (!relaxed_reachable(task, start)) return relaxed_unreachable(space);
  detail::BucketQueue open;
  auto search_bytes = [&] { return open.memory_bytes() + h.memory_bytes(); };  // beside the registry
  auto info = space.info();
  auto& stats = space.stats();

  ObjectSymmetries symmetries;
  std::optional<detail::StubbornSets> stubborn;
  use_pruning(task, start, options, space, symmetries, stubborn);

  const StateId root = space.insert(start).first;
  space.registry().unpack(root, space.current());
  const Cost h0 = h.evaluate(space.current());
  ++stats.evaluated;
  stats.initial_h = h0;
  if (h0 == Heuristic::infinity) return relaxed_unreachable(space);
  info[root.index()].h = pack_h(h0);
  open.push(weight * h0, h0, root.value);

  // Batches: see above.
  const std::size_t batch_limit = h.trivial() ? 16 : 1;
  // An incremental heuristic evaluates the successor as reached (parent[a]), not its orbit's representative: their
  // optimal costs are the same.
  const bool incremental = options.incremental_heuristic && h.incremental() && batch_limit == 1;
  if (incremental) space.keep_successors_as_reached();
  // What an incremental heuristic keeps is a cache: under a memory limit it starts with half (and is dropped when
  // the limit is reached, below).
  if (incremental && options.memory_limit_mb != 0) h.cap_memory(options.memory_limit_mb * 1024 * 1024 / 2);
  std::vector<Cost> batch_g;
  while (!open.empty()) {
    space.begin_batch();
    batch_g.clear();
    Cost f = 0, hk = 0;
    while (space.batch_size() < batch_limit && !open.empty()) {
      if (space.batch_size() != 0 && !open.min_keys_are(f, hk)) break;
      Cost f1 = 0, h1 = 0;
      const StateId id{open.pop(f1, h1)};
      PerState& node = info[id.index()];
      if (node.closed || node.g + weight * node.h != f1) continue;  // stale entry
      f = f1;
      hk = h1;
      node.closed = 1;
      space.registry().unpack(id, space.current());
      if (task.is_goal(space.current())) return space.solved(id, search_bytes());
      if (auto limit = space.limit_reached(search_bytes())) {
        if (!survives_limit(*limit, h, options, search_bytes))
          return space.finish(*limit, UnsolvableReason::None, search_bytes());
      }
      batch_g.push_back(node.g);
      space.add_to_batch(id);
    }
    space.prefetch_batch();
    for (std::size_t j = 0; j < space.batch_size(); ++j) {
      const PerState& node = info[space.batch_state(j).index()];
      if (!node.closed || node.g != batch_g[j]) continue;  // reached more cheaply since: queued again
      const Cost g = node.g;
      if (incremental) h.begin_successors(space.current(), space.batch_state(j).value);  // batches of one
      space.register_batch(j, [&](ActionId a, StateId sid, bool is_new, StateId parent) {
        const Cost g2 = g + task.action(a).cost;
        PerState* succ = &info[sid.index()];
        if (is_new) {
          Cost hv = 0;
          if (incremental) {
            // With symmetry the state expanded later is the representative: what is kept for another member of
            // its orbit would never be used.
            const State& reached = space.successor_as_reached();
            const bool expandable = &reached == &space.successor_state() || reached == space.successor_state();
            hv = h.evaluate_successor(reached, a, expandable ? sid.value : Heuristic::no_key);
          } else {
            hv = h.evaluate(space.successor_state());
          }
          ++stats.evaluated;
          succ = &info[sid.index()];
          succ->h = pack_h(hv);
          if (succ->h == h_dead) {
            succ->closed = 1;  // a dead end: never expanded
            return;
          }
        } else {
          if (succ->h == h_dead || g2 >= succ->g) return;
          if (succ->closed) {
            succ->closed = 0;
            ++stats.reopened;
          }
        }
        succ->g = g2;
        succ->parent = parent.value;
        succ->action = a.value;
        open.push(g2 + weight * succ->h, succ->h, sid.value);
      });
    }
  }
  return space.finish(SearchStatus::Unsolvable, UnsolvableReason::SearchSpaceExhausted, search_bytes());
}

// best_first() with the heuristic's own re-evaluations (incremental LM-cut) in the statistics.
SearchResult counted_best_first(const GroundedTask& task, const State& start, Heuristic& h,
                                const SearchOptions& options, Cost weight) {
  const std::uint64_t before = h.reevaluations();
  SearchResult r = best_first(task, start, h, options, weight);
  r.statistics.reevaluated = h.reevaluations() - before;
  return r;
}

// A plan found over orbit representatives is mapped back to the real objects; it is checked by executing it, and
// should the mapping ever be wrong, the search runs again without symmetry rather than print a plan that fails.
SearchResult checked_best_first(const GroundedTask& task, const State& start, Heuristic& h,
                                const SearchOptions& options, Cost weight) {
  SearchResult r = counted_best_first(task, start, h, options, weight);
  if (r.solved() && r.statistics.symmetry_classes != 0 && !task.reaches_goal(start, r.plan)) {
    assert(!"a plan unfolded from orbit representatives does not execute");
    SearchOptions plain = options;
    plain.symmetry = false;
    return counted_best_first(task, start, h, plain, weight);
  }
  return r;
}

}  // namespace

SearchResult astar(const GroundedTask& task, const State& start, Heuristic& h, const SearchOptions& options) {
  SearchResult r = checked_best_first(task, start, h, options, 1);
  r.optimal = r.solved() && h.admissible();
  return r;
}

SearchResult weighted_astar(const GroundedTask& task, const State& start, Heuristic& h, const SearchOptions& options) {
  SearchResult r = checked_best_first(task, start, h, options, std::max(1, options.weight));
  r.optimal = r.solved() && h.admissible() && options.weight <= 1;
  return r;
}

}  // namespace t2r::engine::search
