// The learned baseline: a policy trained by imitation from demonstrations (plans of the optimal planner), mapping the
// goal and the state to the next action.
//
// Overview: each candidate action is described by sparse relational features — its operation, the categories of its
// arguments, how each argument appears in the goal (satisfied or not) and in the state, which goal literals its effects
// achieve or destroy. A linear score over these features is trained with an averaged perceptron, in a fixed order, so
// training is deterministic. The policy generalises only as far as its features allow: categories, predicates and
// relations it never saw in training carry no weight, so it fails on objects and attributes it never met — the
// behaviour the paper reports for the learning-based baseline.
//
//   std::vector<Demonstration> demos = ...;          // (grounded task, start state, expert actions)
//   LearnedPolicy p = LearnedPolicy::train(demos, {});
//   std::vector<ActionId> plan = p.rollout(grounded, grounded.initial_state(), 100);
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "t2r/engine/grounded_task.hpp"

namespace t2r::engine {

struct Demonstration {
  const GroundedTask* task = nullptr;
  State start;
  std::vector<ActionId> actions;  // executable from start, in order
};

struct TrainingOptions {
  std::size_t epochs = 12;
};

struct TrainingReport {
  std::size_t examples = 0;        // decisions in the demonstrations
  std::size_t final_mistakes = 0;  // decisions the policy still gets wrong in the last epoch
  std::size_t features = 0;        // features with a non-zero weight
};

class LearnedPolicy {
 public:
  LearnedPolicy() = default;
  explicit LearnedPolicy(std::map<std::string, double> weights) : m_weights(std::move(weights)) {}

  static LearnedPolicy train(const std::vector<Demonstration>& demos, const TrainingOptions& options,
                             TrainingReport* report = nullptr);

  // The features of applying `a` in `s` (sorted, unique).
  static std::vector<std::string> features(const GroundedTask& task, const State& s, ActionId a);
  double score(const GroundedTask& task, const State& s, ActionId a) const;

  // The best applicable action in `s` whose successor is not in `avoid` (ties: lowest id); none() if there is none.
  ActionId choose(const GroundedTask& task, const State& s, const std::vector<State>& avoid) const;
  // Greedy rollout until the goal holds, no action is left or max_steps; never revisits a state.
  std::vector<ActionId> rollout(const GroundedTask& task, const State& start, std::size_t max_steps) const;

  const std::map<std::string, double>& weights() const { return m_weights; }

 private:
  std::map<std::string, double> m_weights;
};

}  // namespace t2r::engine
