#include "t2r/llm/prompt_context.hpp"

namespace t2r::llm {

const char* to_string(PromptPurpose p) {
  switch (p) {
    case PromptPurpose::OffPlanner: return "off-planner";
    case PromptPurpose::OnPlanner: return "on-planner";
    case PromptPurpose::NextAction: return "next action";
    case PromptPurpose::Program: return "plan program";
    case PromptPurpose::AssertCheck: return "assert";
    case PromptPurpose::TotPropose: return "tot propose";
    case PromptPurpose::TotVote: return "tot vote";
  }
  return "?";
}

}  // namespace t2r::llm
