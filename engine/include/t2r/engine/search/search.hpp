// Searches over a grounded task: A*, greedy best-first search (with preferred operators) and weighted A*.
//
// Overview: a search is a free function from a grounded task, a start state and SearchOptions to a SearchResult.
// "No plan" is a status, never an exception: Solved, Unsolvable (with the proof: the goal is relaxed-unreachable, or
// the whole reachable space was searched), or a limit reached (time, nodes, memory). States are stored once in a
// StateRegistry; successors come from the SuccessorGenerator and GroundedTask::apply, the successor function the
// simulator and the validator use too. A* with an admissible heuristic returns optimal plans; it reopens states
// reached again more cheaply, so inconsistent admissible heuristics (LM-cut) keep it optimal.
//
//   GroundedTask g = ground(task).value();
//   SearchOptions opt;
//   opt.algorithm = SearchAlgorithm::AStar;
//   opt.heuristic = HeuristicKind::LmCut;
//   opt.time_limit_seconds = 10;
//   SearchResult r = plan_from(g, state_after_interference, opt);  // find_plan(g, opt): from the initial state
//   if (r.status == SearchStatus::Solved) for (ActionId a : r.plan) { ... }
//   else std::cerr << r.message() << "\n";
//
// The action filter is the hook for motion feasibility: it is asked about every (state, action) pair before the
// successor is generated, and a `false` makes the action inapplicable there.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "t2r/engine/grounded_task.hpp"
#include "t2r/engine/search/heuristic.hpp"
#include "t2r/engine/state.hpp"

namespace t2r::engine::search {

enum class SearchAlgorithm { AStar, GBFS, WeightedAStar };

enum class SearchStatus { Solved, Unsolvable, TimeLimit, NodeLimit, MemoryLimit };

enum class UnsolvableReason {
  None,
  GoalRelaxedUnreachable,  // even ignoring deletes the goal cannot be reached from the start state
  SearchSpaceExhausted,    // every state reachable from the start (through allowed actions) was expanded
};

// Whether an applicable action is allowed in a state (motion feasibility); empty allows every action.
using ActionFilter = std::function<bool(const State&, ActionId)>;

struct SearchOptions {
  SearchAlgorithm algorithm = SearchAlgorithm::AStar;
  HeuristicKind heuristic = HeuristicKind::LmCut;
  // GBFS only: further heuristics (at most max_gbfs_heuristics in all), each with its own open lists, taken in turn
  // with the first (Fast Downward's alternation; LAMA's first search is ff with lmcount).
  std::vector<HeuristicKind> more_heuristics;
  int weight = 2;                   // weighted A*: f = g + weight * h (weight >= 1)
  bool preferred_operators = true;  // GBFS: a second open list for successors reached by preferred operators
  bool novelty = true;              // GBFS: successors of novel states (an atom new among states of their h) come first
  // GBFS: a state's successors are taken in the order of how well their actions fit the heuristics' relaxed plans
  // (Heuristic::plan_fit): what they break of it, then what they enable, then the uses of what they delete.
  bool plan_fit_order = true;
  // A* and weighted A*: store one state per orbit of the task's object symmetries (interchangeable objects, see
  // symmetry.hpp); plans stay optimal. Off with an action filter (motion checks tell objects apart).
  bool symmetry = false;
  // A* and weighted A*: expand only the actions of a strong stubborn set (partial-order reduction; plans stay
  // optimal, with symmetry too). Off with an action filter and on tasks with conditional effects.
  bool stubborn_sets = true;
  // A* and weighted A*: a heuristic that can (LM-cut) evaluates a successor from what it found for the state being
  // expanded (Heuristic::begin_successors); still admissible. With symmetry the successor is evaluated as reached.
  bool incremental_heuristic = true;
  double time_limit_seconds = 0;    // 0: none
  std::uint64_t node_limit = 0;     // expansions; 0: none
  std::size_t memory_limit_mb = 0;  // states and per-state data; 0: none
  // Empty: every applicable action is allowed. Called with the expanded state and each applicable action.
  ActionFilter action_filter;
};

struct SearchStatistics {
  std::uint64_t expanded = 0;
  std::uint64_t generated = 0;  // successors produced (duplicates included), as Fast Downward counts
  std::uint64_t evaluated = 0;  // heuristic evaluations
  // Expanded states evaluated once more from scratch (incremental LM-cut: their landmarks had not been kept).
  std::uint64_t reevaluated = 0;
  std::uint64_t reopened = 0;
  std::uint64_t filtered = 0;  // actions the action filter refused
  std::uint64_t pruned = 0;    // applicable actions left out by stubborn sets (not counted as generated)
  std::uint64_t registered_states = 0;
  std::uint64_t symmetry_classes = 0;   // classes of interchangeable objects the search used (0: none)
  std::uint64_t symmetric_objects = 0;  // objects in those classes
  double search_seconds = 0;
  std::size_t state_memory_bytes = 0;  // registry and per-state arrays
  std::size_t peak_memory_kb = 0;      // peak resident set of the process (VmHWM), 0 where unknown
  Cost initial_h = 0;
};

struct SearchResult {
  SearchStatus status = SearchStatus::Unsolvable;
  UnsolvableReason reason = UnsolvableReason::None;
  std::vector<ActionId> plan;
  Cost cost = 0;
  bool optimal = false;  // proven optimal: A* with an admissible heuristic
  SearchStatistics statistics;

  bool solved() const { return status == SearchStatus::Solved; }
  // One line for users: "solution found", "unsolvable: goal relaxed-unreachable from the start state", "time limit
  // of 2s reached", ...
  std::string message(const SearchOptions& options = {}) const;
};

// Plans from the task's initial state.
SearchResult find_plan(const GroundedTask& task, const SearchOptions& options = {});
// Plans from any state of the task (re-planning after a plan prefix or an environment change). `start` must have
// been made for `task` (task.make_state(), state_from(), successor()).
SearchResult plan_from(const GroundedTask& task, const State& start, const SearchOptions& options = {});

// The algorithms themselves, with a caller-provided heuristic (options.algorithm and options.heuristic are ignored).
SearchResult astar(const GroundedTask& task, const State& start, Heuristic& h, const SearchOptions& options);
SearchResult weighted_astar(const GroundedTask& task, const State& start, Heuristic& h, const SearchOptions& options);
SearchResult gbfs(const GroundedTask& task, const State& start, Heuristic& h, const SearchOptions& options);
// Greedy search alternating between 1 to max_gbfs_heuristics heuristics (the first one's value is reported as the
// initial h).
constexpr std::size_t max_gbfs_heuristics = 8;
SearchResult gbfs(const GroundedTask& task, const State& start, const std::vector<Heuristic*>& heuristics,
                  const SearchOptions& options);

// "astar", "gbfs", "wastar" (also "a*", "greedy", "lazy_wastar" is not accepted; case-insensitive).
std::optional<SearchAlgorithm> parse_search_algorithm(std::string_view name);
std::string_view to_string(SearchAlgorithm algorithm);
// The canonical names of every algorithm, in enum order: "astar", "gbfs", "wastar".
const std::vector<std::string>& search_algorithm_names();
std::string_view to_string(SearchStatus status);
std::string_view to_string(UnsolvableReason reason);

// Shortens a plan along itself, never making it costlier: from each of its states it jumps to the last later state
// of the plan that one action allowed by `filter` reaches at no more cost than the steps it replaces, or that is the
// same state (a loop is cut); then it drops each action that, together with the later actions that no longer apply
// without it, the goal does not need (greedy action elimination). A plan that does not execute from `start` is
// returned unchanged, and one that does not reach the goal only gets the shortcuts. Greedy search returns its plans
// shortened.
std::vector<ActionId> shorten_plan(const GroundedTask& task, const State& start, const std::vector<ActionId>& plan,
                                   const ActionFilter& filter = {});

// The cost of a plan (sum of action costs) and whether every action of the plan is a unit-cost action.
Cost plan_cost(const GroundedTask& task, const std::vector<ActionId>& plan);
bool is_unit_cost(const GroundedTask& task);

// Peak resident memory of this process in KB (Linux VmHWM), 0 where unknown.
std::size_t peak_memory_kb();

}  // namespace t2r::engine::search
