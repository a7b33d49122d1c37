#include "t2r/engine/learned/learned_method.hpp"

#include <chrono>

#include <fmt/format.h>

namespace t2r::engine {

std::string LearnedMethod::describe() const {
  return fmt::format("learned (averaged perceptron, {} features)", m_policy->weights().size());
}

Proposal LearnedMethod::react(const EpisodeView& view, const Event& event) {
  if (event.kind == EventKind::StepDone) return {};
  auto t0 = std::chrono::steady_clock::now();
  Proposal p;
  std::vector<ActionId> plan = m_policy->rollout(view.task, view.state, m_max);
  p.counters.planning_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (plan.empty() && !view.task.is_goal(view.state)) {
    p.status = Proposal::Status::GiveUp;
    p.note = "the policy proposes no action";
    return p;
  }
  p.status = Proposal::Status::NewPlan;
  for (ActionId a : plan) p.plan.push_back({view.task.action(a).schema, view.task.action(a).args});
  return p;
}

}  // namespace t2r::engine
