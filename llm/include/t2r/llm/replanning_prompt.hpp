// The Re-planning Prompt L = (P, C, D) of Text2Reaction and its eight ablations.
//
// Overview: the On-Planner's request is a system message with the Problem Statement P and the output format, and a
// user message with the Constraint Statement C (rendered from the domain, translators' render_constraint_statement),
// the Case Demonstrations D, then the query: Task (the directive), Process (H_t), Change (E_t), Original Plan (P_t).
// The variants drop a part or change the reasoning format, exactly as the paper's Table III ablations:
//
//   text2reaction        P + C + D, multi-step three-hop (Cause / Consequence / Plan per step, Final Plan)
//   no-problem           w/o P          no-constraint   w/o C           no-demos   w/o D
//   one-step             reasoning in one step          answer-only     the final plan only
//   no-consequence       w/o CI         no-adjust       w/o PA (a plan only in the last step)
//   no-cause-consequence w/o CA&CI (plans only)
//
// The demonstrations are stored in the full three-hop format and shown in the variant's own format.
//
//   ReplanningInput in{grounded, state, history, plan, change_text, changes};
//   ChatRequest req = build_replanning_request(lib, in, Variant::Full);
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "t2r/engine/episode/method.hpp"
#include "t2r/engine/grounded_task.hpp"
#include "t2r/engine/validator.hpp"
#include "t2r/llm/chat.hpp"
#include "t2r/llm/prompt_context.hpp"
#include "t2r/llm/prompt_template.hpp"

namespace t2r::llm {

enum class Variant {
  Full,
  NoProblem,
  NoConstraint,
  NoDemos,
  OneStep,
  AnswerOnly,
  NoConsequence,
  NoAdjust,
  NoCauseConsequence,
};
// "full" (also "text2reaction"), "no-problem", ... ; nullopt for an unknown name.
std::optional<Variant> parse_variant(std::string_view name);
const char* to_string(Variant v);
const std::vector<std::string>& variant_names();
ReplyFormat reply_format(Variant v);

// The prompt is words only: `state` and `changes` are for the caller's bookkeeping and never reach a backend.
struct ReplanningInput {
  const engine::GroundedTask& task;
  const engine::State& state;
  std::vector<engine::ExecutedStep> history;  // H_t, failed attempts marked
  std::vector<engine::ActionCall> plan;       // P_t
  std::string change_text;                    // E_t (a change, or the feedback of a failed step)
  std::vector<domain::Interference> changes;
  // Earlier changes, shown in the Process where they happened: (steps attempted before it, its sentence).
  std::vector<std::pair<std::size_t, std::string>> earlier_changes = {};
};

// "GoTo(Fridge), Open(Fridge)" or "(none)".
std::string render_actions(const engine::GroundedTask& task, const std::vector<engine::ActionCall>& calls);
// H_t as the Process shows it: "GoTo(Fridge), Pick(Lettuce, Fridge) (failed: closed(Fridge) does not hold)".
// Earlier changes appear between the steps as "[change: sentence]".
std::string render_process(const engine::GroundedTask& task, const std::vector<engine::ExecutedStep>& steps,
                           const std::vector<std::pair<std::size_t, std::string>>& changes = {});
// The feedback sentence of a failed step (template step_failed): "Pick(Lettuce, Fridge) failed: ... does not hold."
std::string failure_feedback(const PromptLibrary& lib, const engine::GroundedTask& task,
                             const engine::ExecutedStep& step);

// A demonstration shown in the format of a variant (lines of the hops the variant drops are removed).
std::string render_demonstration(std::string_view demo, ReplyFormat format);

ChatRequest build_replanning_request(const PromptLibrary& lib, const ReplanningInput& in, Variant variant);

// The follow-up after a rejected reply: the conversation so far, the reply, and the verifier's verdict.
ChatRequest build_repair_request(const PromptLibrary& lib, const ChatRequest& previous, const std::string& reply,
                                 const std::string& verdict);

// All messages of a request as one text ("[system]\n...\n\n[user]\n..."), for traces and `t2r llm prompt`.
std::string render_messages(const ChatRequest& request);

}  // namespace t2r::llm
