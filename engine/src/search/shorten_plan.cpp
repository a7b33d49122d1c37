// Plan shortening along the plan itself (search.hpp): shortcuts and action elimination in turn. Greedy search applies
// it to every plan it returns, because it links a state to the path it was first taken from, which on large tasks is
// often a detour (logistics with 30 packages: 622 steps before, 210 after).
#include <unordered_map>
#include <vector>

#include "search_space.hpp"
#include "t2r/engine/search/search.hpp"

namespace t2r::engine::search {

namespace detail {

namespace {

// Greedy action elimination (Nakhost and Müller 2010): drop an action together with the later ones that no longer
// apply without it, if the rest still reaches the goal. Removing actions never adds cost. Quadratic in the plan's
// length at worst, but each try only tests and applies ground actions (logistics, 1,500 steps: well under a second).
std::vector<ActionId> eliminate_actions(const GroundedTask& task, const State& start, std::vector<ActionId> plan,
                                        const ActionFilter& filter) {
  if (!task.reaches_goal(start, plan)) return plan;  // elimination keeps a plan a plan; it needs one to start from
  auto allowed = [&](ActionId a, const State& s) { return task.is_applicable(a, s) && (!filter || filter(s, a)); };
  State before = start, s = task.make_state();
  std::vector<ActionId> kept;
  for (std::size_t i = 0; i < plan.size();) {
    s = before;
    kept.clear();
    for (std::size_t j = i + 1; j < plan.size(); ++j) {
      if (!allowed(plan[j], s)) continue;
      task.apply(task.action(plan[j]), s, s);
      kept.push_back(plan[j]);
    }
    if (task.is_goal(s)) {
      plan.resize(i);
      plan.insert(plan.end(), kept.begin(), kept.end());
      continue;  // the action now at i is tried next, from the same state
    }
    task.apply(task.action(plan[i]), before, before);
    ++i;
  }
  return plan;
}

// From each state of the plan, a jump to the last later state one allowed action reaches at no more cost than the
// steps it replaces, or that is the same state (a loop).
std::vector<ActionId> shortcuts(const GroundedTask& task, const SuccessorGenerator& generator, const State& start,
                                const std::vector<ActionId>& plan, const ActionFilter& filter) {
  std::vector<State> states{start};
  std::vector<Cost> cost_before{0};  // cost_before[k]: cost of the plan's first k steps
  for (ActionId a : plan) {
    if (!task.is_applicable(a, states.back())) return plan;  // not a plan from `start`: nothing to shorten along
    states.push_back(task.successor(states.back(), a));
    cost_before.push_back(cost_before.back() + task.action(a).cost);
  }
  std::unordered_map<State, std::size_t, StateHash> last;
  for (std::size_t i = 0; i < states.size(); ++i) last[states[i]] = i;
  std::vector<ActionId> ops, out;
  State next = task.make_state();
  for (std::size_t i = 0; i + 1 < states.size();) {
    if (const std::size_t j = last[states[i]]; j > i) {
      i = j;
      continue;
    }
    std::size_t best = i + 1;
    ActionId best_action = plan[i];
    generator.applicable(states[i], ops);
    for (ActionId a : ops) {
      next = states[i];
      task.apply(task.action(a), states[i], next);
      const auto it = last.find(next);
      if (it == last.end() || it->second <= best) continue;
      if (task.action(a).cost > cost_before[it->second] - cost_before[i]) continue;
      if (filter && !filter(states[i], a)) continue;
      best = it->second;
      best_action = a;
    }
    out.push_back(best_action);
    i = best;
  }
  return out;
}

}  // namespace

// Each pass may open the way for the other (an eliminated action makes two states one action apart), so they take
// turns until a round changes nothing; every change removes at least one step, so that is at most len(plan) rounds.
std::vector<ActionId> shorten_plan(const GroundedTask& task, const SuccessorGenerator& generator, const State& start,
                                   std::vector<ActionId> plan, const ActionFilter& filter) {
  for (;;) {
    std::vector<ActionId> next =
        eliminate_actions(task, start, shortcuts(task, generator, start, plan, filter), filter);
    if (next.size() == plan.size()) return next;  // each pass removes a step or returns the plan as it was
    plan = std::move(next);
  }
}

}  // namespace detail

std::vector<ActionId> shorten_plan(const GroundedTask& task, const State& start, const std::vector<ActionId>& plan,
                                   const ActionFilter& filter) {
  return detail::shorten_plan(task, SuccessorGenerator(task), start, plan, filter);
}

}  // namespace t2r::engine::search
