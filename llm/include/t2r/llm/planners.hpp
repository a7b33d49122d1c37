// The LLM planning methods: Text2Reaction, its ablations and variants, and the prior methods, as engine Methods.
//
// Overview: each method is an engine::Method (engine/episode/method.hpp) over an LlmBackend. Every plan a model
// proposes is parsed (translators' reply parser) and verified in simulation (engine's plan_verifier) from the state
// it will be executed in before it goes into Memory; a rejected plan goes back to the model with the verifier's
// verdict for at most `repair_rounds` rounds (0 = the paper's behaviour: the plan is executed as proposed, minus
// steps naming things that do not exist). Calls, tokens, repair rounds, rejected plans and time are counted in the
// Proposal counters; every exchange goes into the trace. llm_methods() is the one table of them (name, summary,
// maker, reply kind, first prompt): flags, did-you-mean, `t2r bench --help`, `t2r llm prompt|answer` and reports all
// read it.
//
//   text2reaction         Off-Planner (ProgPrompt-style) on Start, On-Planner (Re-planning Prompt) on Change
//   no-problem ... no-cause-consequence   the eight ablations of the Re-planning Prompt
//   ours-no-online        Off-Planner only
//   ours-err-offline      P0 = an optimal plan with one random erroneous action (seeded), On-Planner on Change
//   innermono             closed loop, next action from textual feedback
//   progprompt            plan program with asserts, asserts answered by the simulator (or an LLM call)
//   cape                  one step per call, causal error re-prompts on precondition failures
//   tot                   Tree-of-Thought over the three-hop steps, b candidates and value votes per step
//
//   auto m = make_llm_method("text2reaction", backend, {});
//   if (!m) std::cerr << render(m.diagnostics());
//   else EpisodeResult r = run_episode(grounded, **m);
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/engine/episode/method.hpp"
#include "t2r/llm/backend.hpp"
#include "t2r/llm/chat.hpp"
#include "t2r/llm/prompt_template.hpp"
#include "t2r/llm/replanning_prompt.hpp"

namespace t2r::llm {

struct LlmMethodOptions {
  std::size_t repair_rounds = 2;
  std::string prompts_dir;  // "" = default_prompts_dir(); read when `prompts` is null
  // The prompt library, loaded once and shared by the methods of a run (read-only, so safe across threads).
  std::shared_ptr<const PromptLibrary> prompts;
  std::uint64_t seed = 1;               // ours-err-offline: which step is replaced, and by what
  std::size_t tot_breadth = 3;          // candidates per step
  std::size_t tot_votes = 1;            // vote calls per step
  std::size_t tot_depth = 3;            // reasoning steps before the final plan
  bool llm_asserts = false;             // progprompt: answer asserts with a second LLM call instead of the simulator
  std::size_t max_dialogue_lines = 60;  // innermono: the dialogue is cut to its last lines
  // The episode's motion feasibility (null without a scene): handed to symbolic backends with every request
  // (PromptContext::allows) and used for ours-err-offline's ground-truth plan.
  engine::StepCheck world_check;
  // A reply's plan with an operation its object's group does not declare is rejected (E403), as `t2r validate` and
  // `t2r llm parse` reject it; false (`--allow-undeclared`) accepts it everywhere alike.
  bool require_declared = true;
};

// What a method's replies are: a plan (its final plan line, or a program read as one), the one next action (or
// "Done"), or a ProgPrompt plan program with asserts (program_run.hpp).
enum class ReplyKind { Plan, NextAction, PlanProgram };

// The first prompt a method sends in a situation of an episode (`t2r llm prompt|answer` show and send it): the
// situation is the Re-planning Prompt's input, with no history and no change at the start of the episode; `variant`
// replaces the method's own Re-planning Prompt variant when given.
using FirstPrompt = std::function<ChatRequest(const PromptLibrary& lib, const ReplanningInput& situation,
                                              std::optional<Variant> variant)>;

// One row per method: its name (for flags, did-you-mean and reports), a one-line summary (`t2r bench --help`), how
// it is made, what its replies are and how its first prompt of a situation is built. The ablations are named after
// their Re-planning Prompt variants (replanning_prompt.hpp).
struct LlmMethodInfo {
  using Make = std::function<std::unique_ptr<engine::Method>(
      const std::string& name, std::shared_ptr<LlmBackend> backend, const LlmMethodOptions& options,
      std::shared_ptr<const PromptLibrary> prompts)>;
  std::string name;
  std::string summary;
  Make make;
  ReplyKind reply = ReplyKind::Plan;
  FirstPrompt first_prompt;
};
// Every LLM method, in the order reports list them; the first, text2reaction, is the one used when none is named.
const std::vector<LlmMethodInfo>& llm_methods();
const std::vector<std::string>& llm_method_names();
// The row of `name`, or null.
const LlmMethodInfo* find_llm_method(std::string_view name);

// The method, or the reason it cannot be made: no backend (E712), an unknown name (E716, with "did you mean"), prompt
// templates that cannot be read (E720).
domain::Expected<std::unique_ptr<engine::Method>> make_llm_method(const std::string& name,
                                                                  std::shared_ptr<LlmBackend> backend,
                                                                  const LlmMethodOptions& options);

}  // namespace t2r::llm
