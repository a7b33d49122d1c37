// The Off-Planner prompt: an initial plan P0 from the task description, ProgPrompt-style.
//
// Overview: like ProgPrompt, the prompt is Python-like: an import line naming the robot's operations, the list of
// objects in the scene, a worked example program, then the header of the function to complete, named after the
// directive. The reply (one call per line, `# subgoal` comments allowed) is read by translators' reply parser.
//
//   ChatRequest req = build_offline_request(lib, grounded);
#pragma once

#include <string>

#include "t2r/engine/grounded_task.hpp"
#include "t2r/llm/chat.hpp"
#include "t2r/llm/prompt_template.hpp"

namespace t2r::llm {

// "put_washed_lettuce_in_the_refrigerator" from "Put washed lettuce in the refrigerator."
std::string function_name(const std::string& directive);

ChatRequest build_offline_request(const PromptLibrary& lib, const engine::GroundedTask& task);

}  // namespace t2r::llm
