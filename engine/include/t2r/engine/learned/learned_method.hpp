// The learned baseline as a Method: on start, after each change, after a failed step and when its plan runs out it
// rolls its policy out from the observed state.
#pragma once

#include <memory>
#include <string>

#include "t2r/engine/episode/method.hpp"
#include "t2r/engine/learned/policy.hpp"

namespace t2r::engine {

class LearnedMethod : public Method {
 public:
  LearnedMethod(std::shared_ptr<const LearnedPolicy> policy, std::size_t max_plan_length = 100)
      : m_policy(std::move(policy)), m_max(max_plan_length) {}
  std::string name() const override { return "learned"; }
  std::string describe() const override;
  Proposal react(const EpisodeView& view, const Event& event) override;

 private:
  std::shared_ptr<const LearnedPolicy> m_policy;
  std::size_t m_max;
};

}  // namespace t2r::engine
