// What the oracle reads in a chat: the kind of prompt, the answer format it asks for and its fields, as text.
//
// Overview: the oracle backend (oracle_backend.hpp) is a model like any other: it gets the chat messages and nothing
// else. `read_prompt` is its first step, reading only words: which of the project's prompts this is (by the wording of
// the shipped templates in tasks/prompts/), which output format the system message asks for, and the text of each
// field (Task, Process, Change, Original Plan, the facts at the start, the scene, a CAPE error, repair verdicts).
// Nothing is resolved here; oracle_knowledge.hpp turns the fields into a belief about the world.
//
//   PromptReading r = read_prompt(request.messages);
//   if (!r.understood) answer("I do not understand the request.");
//   r.purpose == PromptPurpose::OnPlanner; r.directive == "Put washed lettuce in the refrigerator."
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "t2r/llm/chat.hpp"
#include "t2r/llm/prompt_context.hpp"

namespace t2r::llm {

struct RepairRound {
  std::string rejected_reply;  // the assistant's answer the verdict is about
  std::string verdict;         // the user's message that rejected it
};

struct PromptReading {
  bool understood = false;  // one of the project's prompts
  PromptPurpose purpose = PromptPurpose::OnPlanner;
  ReplyFormat format = ReplyFormat::ThreeHop;
  std::string directive;                     // "Task: ..." / "# Task: ..."
  std::vector<std::string> objects;          // "Objects in the scene: ..." or "objects = [...]"; empty: not listed
  std::optional<std::string> initial_facts;  // "# Facts at the start: ..."
  std::optional<std::string> process;        // "Process: ..." (On-Planner), "Steps so far: ..." (CAPE)
  std::string change;                        // "Change: ..." ("(none)" is kept as written)
  std::optional<std::string> original_plan;  // "Original Plan: ..."
  std::string error;                         // CAPE: the sentence of its "Error: ..." line
  std::optional<std::string> scene;          // Inner Monologue, asserts: the last "Scene: ..." line
  std::string question;                      // asserts: the condition asked about
  std::vector<RepairRound> repairs;          // the rejected answers and their verdicts, oldest first
  std::size_t depth = 0;                     // ToT propose: the step asked for (0 = the final plan)
  std::size_t candidate = 0;                 // ToT propose: which candidate (0-based)
  std::vector<std::string> candidates;       // ToT vote: the candidates' texts
};

PromptReading read_prompt(const std::vector<ChatMessage>& messages);

// Splits "A(x, y), B(z) (failed), C" at the commas outside parentheses and brackets; items trimmed, empty ones and
// "(none)" dropped.
std::vector<std::string> split_items(std::string_view text);

}  // namespace t2r::llm
