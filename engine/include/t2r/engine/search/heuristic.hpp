// Heuristics for the planner: blind, h_max, LM-cut and h_FF over the delete relaxation, and the landmark count.
//
// Overview: a Heuristic estimates the cost from a state to the goal; `infinity` marks a proven dead end (the goal is
// unreachable even in the delete relaxation). It is the only virtual call of the search, once per evaluated state.
// The relaxation drops delete effects and negative preconditions and goals, so h_max and LM-cut stay admissible on
// every task we ground. Conditional effects are supported natively: each effect is an edge of the relaxed task that
// carries its action's precondition plus its own condition; LM-cut cuts are sets of such edges and the cost of an
// *action* is reduced once per cut it appears in, whichever of its effects crossed it (a sound cost partitioning over
// disjunctive action landmarks, so the estimate never exceeds h+ of the task with conditional effects). The landmark
// count (LAMA's, inadmissible) counts the fact landmarks of the first state it evaluates still to be reached or
// needed again; its preferred operators achieve the next ones.
//
//   auto h = make_heuristic(HeuristicKind::LmCut, grounded);
//   Cost v = h->evaluate(state);           // Heuristic::infinity: dead end
//   std::vector<ActionId> preferred;
//   auto ff = make_heuristic(HeuristicKind::FF, grounded);
//   ff->evaluate(state, &preferred);       // actions of the relaxed plan applicable in `state`
//   PlanFit f = ff->plan_fit(preferred[0]); // what that action breaks of the relaxed plan, what it enables
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "t2r/engine/grounded_task.hpp"
#include "t2r/engine/state.hpp"

namespace t2r::engine::search {

using Cost = std::int64_t;

enum class HeuristicKind { Blind, HMax, LmCut, FF, LmCount };

// How an action fits a relaxed plan. An action of the plan whose deletes no other plan action needs shortens the plan
// by its cost; every atom it deletes that the plan needs and nothing in the plan adds again must be re-achieved.
// Ordered: fewer `breaks`, then more `enables`, then fewer `uses` is the better fit.
struct PlanFit {
  std::uint32_t breaks = 0;   // atoms it deletes that other actions of the plan need and no action of the plan adds
  std::uint32_t enables = 0;  // actions of the plan whose one missing precondition it adds
  std::uint32_t uses = 0;     // the other plan actions' preconditions among the atoms it deletes
  PlanFit& operator+=(const PlanFit& o) {
    breaks += o.breaks;
    enables += o.enables;
    uses += o.uses;
    return *this;
  }
  // Whether this is a worse fit than `o`.
  bool worse_than(const PlanFit& o) const {
    if (breaks != o.breaks) return breaks > o.breaks;
    if (enables != o.enables) return enables < o.enables;
    return uses > o.uses;
  }
};

class Heuristic {
 public:
  static constexpr Cost infinity = std::numeric_limits<Cost>::max();

  virtual ~Heuristic() = default;
  virtual std::string_view name() const = 0;
  // Never overestimates the optimal cost (blind, h_max, LM-cut).
  virtual bool admissible() const = 0;
  // Evaluating costs next to nothing (blind). A* then expands states in batches, which pays only when the state
  // lookups, not the evaluations, take the time.
  virtual bool trivial() const { return false; }
  // The estimate for `s`, or infinity for a dead end. When `preferred` is given, a heuristic that computes preferred
  // operators (h_FF) fills it (cleared first); the others leave it empty.
  virtual Cost evaluate(const State& s, std::vector<ActionId>* preferred = nullptr) = 0;
  // After evaluate(s), for an action applicable in `s`: how it fits the relaxed plan just computed for `s` (h_FF;
  // all zero for the heuristics without a relaxed plan). Greedy search takes a state's successors in this order.
  virtual PlanFit plan_fit(ActionId /*a*/) const { return {}; }

  // Path-dependent evaluation of successors (LM-cut: a successor keeps the landmarks of its parent that do not
  // contain the action reaching it). The search calls begin_successors(parent, key) before evaluating the successors
  // of `parent`, then evaluate_successor(child, a, key) for child = parent[a] exactly (not a symmetric image of it).
  // A key names a state for the search (its id): the heuristic may keep what it found for a successor under its key
  // until that state's own successors are evaluated; `no_key` asks it to keep nothing (the search will not expand
  // that state as given). The estimate stays admissible for an admissible heuristic but depends on the parent, so a
  // state keeps the value its first evaluation gave. By default both use evaluate().
  static constexpr std::uint32_t no_key = UINT32_MAX;
  virtual bool incremental() const { return false; }
  virtual void begin_successors(const State& /*parent*/, std::uint32_t /*key*/) {}
  virtual Cost evaluate_successor(const State& child, ActionId /*a*/, std::uint32_t /*key*/) { return evaluate(child); }
  // Bytes the heuristic keeps for states (the landmarks of incremental LM-cut); the search counts them as its own.
  virtual std::size_t memory_bytes() const { return 0; }
  // What memory_bytes() counts is a cache: cap_memory() bounds it, release_memory() drops it (a search near its
  // memory limit gives its states the room first).
  virtual void cap_memory(std::size_t /*bytes*/) {}
  virtual void release_memory() {}
  // Evaluations the search did not ask for: states whose kept data was missing when their successors came
  // (incremental LM-cut's fresh LM-cut of the state expanded). Counted over the heuristic's life.
  virtual std::uint64_t reevaluations() const { return 0; }
};

// One row per heuristic, in enum order: the canonical name (what flags print and accept), other spellings accepted,
// a note for `t2r plan --help` ("" for none) and the maker. Parsing, names, did-you-mean and help text come from it.
struct HeuristicInfo {
  HeuristicKind kind;
  std::string_view name;
  std::vector<std::string_view> aliases;
  std::string_view note;
  // The heuristic works on the task by reference: the task must outlive it.
  std::unique_ptr<Heuristic> (*make)(const GroundedTask& task);
};
const std::vector<HeuristicInfo>& heuristics();
const HeuristicInfo& heuristic_info(HeuristicKind kind);

// The heuristic works on `task` by reference: the task must outlive it.
std::unique_ptr<Heuristic> make_heuristic(HeuristicKind kind, const GroundedTask& task);

// A name or alias of heuristics() ("blind", "hmax", "lmcut", "ff", "lmcount"; also "h_max", "lm-cut", "hff", ...),
// case-insensitive.
std::optional<HeuristicKind> parse_heuristic_kind(std::string_view name);
std::string_view to_string(HeuristicKind kind);
// The canonical names of every kind, in enum order: what a flag accepts.
const std::vector<std::string>& heuristic_kind_names();
// "blind, hmax, lmcut, ff or lmcount (the landmark count of LAMA)": the choices as `t2r plan --help` lists them.
std::string heuristic_choices_text();

// Is the goal reachable from `s` in the delete relaxation (ignoring negative conditions)? False proves `s` a dead end.
bool relaxed_reachable(const GroundedTask& task, const State& s);

}  // namespace t2r::engine::search
