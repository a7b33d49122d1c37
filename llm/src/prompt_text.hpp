// Shared by the prompt builders: small text helpers and the values every task-describing prompt fills in.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "t2r/engine/grounded_task.hpp"
#include "t2r/llm/prompt_template.hpp"

namespace t2r::llm::detail {

// Without trailing newlines, carriage returns and spaces (template files end with a newline).
std::string trim_end(std::string s);
bool starts(std::string_view line, std::string_view prefix);
// Every line, the last one even when empty.
std::vector<std::string> lines_of(std::string_view text);

// The Constraint Statement of the task's domain, rendered for the prompt.
std::string constraint_text(const engine::GroundedTask& task);
// The placeholders of the Python-like prompts (Off-Planner, ProgPrompt): operations, objects, initial state, task,
// function name.
Values program_values(const engine::GroundedTask& task);

}  // namespace t2r::llm::detail
