// PromptContext: what the oracle understood from a prompt's words — the kind of prompt, the answer format, and its
// belief about the world (task, state, history, plan, change).
//
// Overview: prompts are words only; no structured context travels beside a ChatRequest. The oracle backend
// (oracle_backend.hpp) reads the messages (oracle_reading.hpp), forms this belief from the text and the shipped task
// files (oracle_knowledge.hpp) and answers from it, so its answer depends on the words alone, like an LLM's.
// PromptPurpose and ReplyFormat also name the kinds of prompt and answer for the prompt builders.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "t2r/domain/task.hpp"
#include "t2r/engine/grounded_task.hpp"
#include "t2r/engine/state.hpp"
#include "t2r/engine/validator.hpp"

namespace t2r::llm {

enum class PromptPurpose {
  OffPlanner,   // initial plan from the task description
  OnPlanner,    // the Re-planning Prompt after a change (and its repair rounds)
  NextAction,   // one next action (Inner Monologue, CAPE)
  Program,      // a ProgPrompt plan program
  AssertCheck,  // is a ProgPrompt assert true now?
  TotPropose,   // Tree-of-Thought: one candidate for the next reasoning step
  TotVote,      // Tree-of-Thought: which candidate is best
};
const char* to_string(PromptPurpose p);

// The answer layout the prompt asks for.
enum class ReplyFormat {
  ThreeHop,            // Step i: Cause / Consequence / Plan ... Final Plan
  OneStep,             // one step with all three hops, then Final Plan
  AnswerOnly,          // Final Plan only
  NoConsequence,       // Cause / Plan per step
  NoAdjust,            // Cause / Consequence per step, a Plan only in the last step
  NoCauseConsequence,  // Plan per step
  Program,             // def task(): with one call per line, assert(...) / else: lines
  Action,              // one action, or "Done"
  Vote,                // "Best: N"
  TrueFalse,           // "True" or "False"
};

struct PromptContext {
  PromptPurpose purpose = PromptPurpose::OnPlanner;
  ReplyFormat format = ReplyFormat::ThreeHop;
  const engine::GroundedTask* task = nullptr;               // the task the prompt is about (the oracle's knowledge)
  engine::State state;                                      // what the oracle believes the state is now
  std::vector<engine::ActionCall> history;                  // H_t (executed actions)
  std::vector<engine::ActionCall> plan;                     // P_t (the unexecuted rest), or the plan being judged
  std::vector<domain::Interference> changes;                // the changes that just happened (E_t as edits)
  std::string change_text;                                  // E_t
  std::size_t depth = 0;                                    // TotPropose: the step to write (1-based); 0 = final answer
  std::size_t candidate = 0;                                // TotPropose: which of the b candidates this is
  std::vector<std::vector<engine::ActionCall>> candidates;  // TotVote: the candidates' plans
  std::vector<domain::GroundLiteral> question;              // AssertCheck: the literals asked about (a conjunction)
  // What the scene allows beyond the symbolic model, judged in the believed state (motion feasibility): the oracle
  // plans and judges plans only with actions it accepts. Empty: everything.
  engine::StepCheck world;
  // Per predicate of the task's domain: people change it in some known task of the domain (an interference edits it),
  // so a plan program asserts it before relying on it.
  std::vector<bool> changed_by_people;
};

}  // namespace t2r::llm
