#include "t2r/engine/episode/method.hpp"

namespace t2r::engine {

const char* to_string(EventKind k) {
  switch (k) {
    case EventKind::Start: return "start";
    case EventKind::Change: return "change";
    case EventKind::StepDone: return "step done";
    case EventKind::StepFailed: return "step failed";
    case EventKind::PlanExhausted: return "plan exhausted";
  }
  return "?";
}

MethodCounters& MethodCounters::operator+=(const MethodCounters& o) {
  llm_calls += o.llm_calls;
  prompt_tokens += o.prompt_tokens;
  completion_tokens += o.completion_tokens;
  repair_rounds += o.repair_rounds;
  rejected_plans += o.rejected_plans;
  planning_seconds += o.planning_seconds;
  prompting_seconds += o.prompting_seconds;
  verification_seconds += o.verification_seconds;
  return *this;
}

}  // namespace t2r::engine
