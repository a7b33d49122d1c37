// Text2Reaction and its variants as an LLM method: the Off-Planner on Start, the On-Planner (the Re-planning Prompt of
// a variant) on a change, a failed step or a plan that ran out. Tree-of-Thought (tree_of_thought.cpp) builds on it.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "llm_method.hpp"
#include "t2r/llm/replanning_prompt.hpp"

namespace t2r::llm::detail {

class Text2Reaction : public LlmMethod {
 public:
  Text2Reaction(std::string name, std::shared_ptr<LlmBackend> b, LlmMethodOptions o, LibraryPtr lib, Variant v,
                OfflinePlan offline, bool online)
      : LlmMethod(std::move(name), std::move(b), std::move(o), std::move(lib)),
        m_variant(v),
        m_offline(offline),
        m_online(online) {}

  engine::Proposal react(const engine::EpisodeView& view, const engine::Event& event) override;

  // The On-Planner's feedback: a change, a failed step (in the verifier's words), or a plan that ran out short of
  // the goal. Memory keeps the changes seen so far, so that the Process shows them where they happened.
  ReplanningInput replanning_input(const engine::EpisodeView& view, const engine::Event& event);

 protected:
  engine::Proposal erroneous_optimal(const engine::EpisodeView& view);

  Variant m_variant;
  OfflinePlan m_offline;
  bool m_online;
  std::vector<std::pair<std::size_t, std::string>> m_seen_changes;
};

}  // namespace t2r::llm::detail
