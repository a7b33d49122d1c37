// The interface every planning method implements to run in an episode (Text2Reaction, its ablations, the prior LLM
// methods, the STRIPS and learned baselines).
//
// Overview: the Executor (executor.hpp) calls `Method::react` with an Event — the episode starts, the environment
// changed (with its sentence E_t), a step failed at execution, a step succeeded, or the plan ran out — and an
// EpisodeView of what the robot knows: the task, the observed state, the executed history H_t and Memory (the current
// plan P_t). The method answers with a Proposal: keep the plan, replace it, or give up. Plan-based methods
// (Text2Reaction) replan on Start and Change; closed-loop methods (Inner Monologue, CAPE) also answer StepDone and
// StepFailed. Counters (LLM calls, tokens, repair rounds) and the prompt/reply exchanges go into the trace.
//
//   class Keep : public Method {
//     std::string name() const override { return "keep"; }
//     Proposal react(const EpisodeView&, const Event&) override { return {}; }
//   };
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "t2r/engine/episode/memory.hpp"
#include "t2r/engine/grounded_task.hpp"
#include "t2r/engine/validator.hpp"

namespace t2r::engine {

enum class EventKind { Start, Change, StepDone, StepFailed, PlanExhausted };
const char* to_string(EventKind k);

struct Event {
  EventKind kind = EventKind::Start;
  std::string change_text;                           // Change: E_t, the sentence(s) describing what happened
  std::vector<const domain::Interference*> changes;  // Change: the interferences that fired (several at once possible)
  ActionCall step;                                   // StepDone / StepFailed: the step
  std::vector<std::string> unsatisfied;              // StepFailed: the preconditions that were false
  std::string failure_reason;                        // StepFailed: motion or other reason
};

// An attempted step of H_t. A failed step changed nothing; `reason` says why it failed, in the verifier's words
// ("not closed(Fridge) does not hold", "motion infeasible: ...").
struct ExecutedStep {
  ActionCall call;
  bool succeeded = true;
  std::string reason;

  ExecutedStep(ActionCall c, bool ok = true, std::string why = {})  // NOLINT: a plain call is a step that succeeded
      : call(std::move(c)), succeeded(ok), reason(std::move(why)) {}
};

struct EpisodeView {
  const GroundedTask& task;
  const State& state;                        // the world state the robot observes now
  const std::vector<ExecutedStep>& history;  // H_t
  const Memory& memory;                      // P_t and the plan history
};

// One prompt/reply exchange with a model (or a symbolic backend answering like one), for traces.
struct Exchange {
  std::string purpose;  // "off-planner", "on-planner", "repair 1", "next action", ...
  std::string prompt;   // the messages as sent, rendered
  std::string reply;
  std::uint64_t prompt_tokens = 0, completion_tokens = 0;
  double seconds = 0;
};

struct MethodCounters {
  std::uint64_t llm_calls = 0;
  std::uint64_t prompt_tokens = 0;
  std::uint64_t completion_tokens = 0;
  std::uint64_t repair_rounds = 0;
  std::uint64_t rejected_plans = 0;  // proposals the verifier rejected
  double planning_seconds = 0;       // symbolic search inside the method
  double prompting_seconds = 0;      // building prompts + waiting for replies
  double verification_seconds = 0;   // parsing + verifying replies
  MethodCounters& operator+=(const MethodCounters& o);
};

struct Proposal {
  // Rejected: the method's plan was still rejected by its verifier after the repair rounds; the episode ends, since
  // no rejected plan is executed.
  enum class Status { KeepPlan, NewPlan, GiveUp, ExternalError, Rejected };
  Status status = Status::KeepPlan;
  std::vector<ActionCall> plan;  // NewPlan: P_{t+1}
  // NewPlan: the method generated this plan now, so the executability rate judges it from the state it is emitted in
  // (false: a plan handed to the method, e.g. ours-err-offline's P0, or the continuation of its earlier plan).
  bool judged = true;
  // The model's answer held no usable plan, or names that do not exist (its plan is what was left): the episode is
  // not executable in the paper's sense, whatever happens next.
  bool malformed = false;
  std::vector<std::vector<ActionCall>> intermediate;  // P_t^1 .. P_t^{n-1} from multi-step reasoning, if any
  std::string note;                                   // GiveUp / ExternalError: why
  MethodCounters counters;
  std::vector<Exchange> exchanges;
};

class Method {
 public:
  virtual ~Method() = default;
  virtual std::string name() const = 0;
  // Which backend/model/temperature/seed produced the answers ("symbolic" for planners); reports print it.
  virtual std::string describe() const { return name(); }
  virtual Proposal react(const EpisodeView& view, const Event& event) = 0;
};

}  // namespace t2r::engine
