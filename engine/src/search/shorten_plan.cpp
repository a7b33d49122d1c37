// Plan shortening along the plan itself (search.hpp); greedy search applies it to every plan it returns, because it
// links a state to the path it was first taken from, which on large tasks is often a detour (logistics with 30
// packages: 622 steps before, 251 after).
#include <unordered_map>
#include <vector>

#include "search_space.hpp"
#include "t2r/engine/search/search.hpp"

namespace t2r::engine::search {

namespace detail {

std::vector<ActionId> shorten_plan(const GroundedTask& task, const SuccessorGenerator& generator, const State& start,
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
      GroundedTask::apply(task.action(a), states[i], next);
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

}  // namespace detail

std::vector<ActionId> shorten_plan(const GroundedTask& task, const State& start, const std::vector<ActionId>& plan,
                                   const ActionFilter& filter) {
  return detail::shorten_plan(task, SuccessorGenerator(task), start, plan, filter);
}

}  // namespace t2r::engine::search
