// Prompts of the prior LLM methods the paper compares with, over the same client and templates.
//
// Overview:
//   - Inner Monologue: a closed-loop dialogue; after each action the feedback (success or failure, a scene
//     description, the human's remark about a change) is appended and the model names the next action or "Done".
//   - ProgPrompt: a Python-like plan program with `assert(...)` / `else:` recovery lines. The program is read, never
//     executed (translators' `parse_program`, program_reader.hpp); asserts are answered by the simulator's state or,
//     as in the original, by a second LLM call (`build_assert_request`).
//   - CAPE: one step per call; after a precondition failure the error is written in the original's causal template
//     ("Error: I am not holding the Knife. A correct step would be to"), from tasks/prompts/cape_errors.txt.
//   - Tree-of-Thought: b candidates for each reasoning step, then value votes (`build_tot_*`).
//
//   ChatRequest r = build_innermono_request(lib, grounded, dialogue);
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/engine/episode/method.hpp"
#include "t2r/engine/grounded_task.hpp"
#include "t2r/engine/validator.hpp"
#include "t2r/llm/chat.hpp"
#include "t2r/llm/prompt_template.hpp"

namespace t2r::llm {

// The scene in words for closed-loop prompts: the true facts, in the paper's notation.
std::string describe_scene(const engine::GroundedTask& task, const engine::State& state);

// Inner Monologue. `dialogue` holds the lines so far ("Robot: Pick(Apple, CounterTop)", "Success.", "Human: ...").
ChatRequest build_innermono_request(const PromptLibrary& lib, const engine::GroundedTask& task,
                                    const std::vector<std::string>& dialogue);

// CAPE. `error` is "" or the causal error sentence for the last failed step.
// `history`: the attempted steps, a failed one with its error sentence as the reason.
ChatRequest build_cape_request(const PromptLibrary& lib, const engine::GroundedTask& task,
                               const std::vector<engine::ExecutedStep>& history, const std::string& error);
// "Error: I am not holding the Knife. A correct step would be to" for the failed step's first false precondition.
std::string cape_error(const PromptLibrary& lib, const engine::GroundedTask& task, const engine::ActionCall& step,
                       const std::vector<domain::GroundLiteral>& unsatisfied);

// ProgPrompt.
ChatRequest build_progprompt_request(const PromptLibrary& lib, const engine::GroundedTask& task);
// The scene is described in words (describe_scene) and the condition is asked as written.
ChatRequest build_assert_request(const PromptLibrary& lib, const engine::GroundedTask& task, const engine::State& state,
                                 const std::string& condition_text);

// Tree-of-Thought: propose one candidate for step `depth` (0 = the final plan) after `thoughts`; vote among
// `candidates` (their text).
ChatRequest build_tot_propose_request(const PromptLibrary& lib, const ChatRequest& replanning,
                                      const std::vector<std::string>& thoughts, std::size_t depth,
                                      std::size_t candidate);
ChatRequest build_tot_vote_request(const PromptLibrary& lib, const ChatRequest& replanning,
                                   const std::vector<std::string>& thoughts,
                                   const std::vector<std::string>& candidates);

}  // namespace t2r::llm
