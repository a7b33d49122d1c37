// Memory: the current plan and every version it went through, for execution and for traces.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "t2r/engine/validator.hpp"

namespace t2r::engine {

struct PlanVersion {
  std::size_t at_step = 0;  // number of actions executed when this plan was stored
  std::string reason;       // "start", "change: ...", "step failed", ...
  std::vector<ActionCall> plan;
  std::vector<std::vector<ActionCall>> intermediate;  // P_t^1 .. P_t^{n-1}
};

class Memory {
 public:
  // The unexecuted rest of the current plan (P_t).
  const std::vector<ActionCall>& plan() const { return m_plan; }
  bool empty() const { return m_plan.empty(); }
  const ActionCall& next() const { return m_plan.front(); }
  void pop_front() { m_plan.erase(m_plan.begin()); }
  void store(std::size_t at_step, std::string reason, std::vector<ActionCall> plan,
             std::vector<std::vector<ActionCall>> intermediate = {}) {
    m_plan = plan;
    m_versions.push_back({at_step, std::move(reason), std::move(plan), std::move(intermediate)});
  }
  const std::vector<PlanVersion>& versions() const { return m_versions; }

 private:
  std::vector<ActionCall> m_plan;
  std::vector<PlanVersion> m_versions;
};

}  // namespace t2r::engine
