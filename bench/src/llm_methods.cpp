// The LLM methods of the registry: every method the LLM bridge makes (llm/planners.hpp), over the run's backend.
#include <map>

#include <fmt/format.h>

#include "t2r/bench/methods.hpp"
#include "t2r/llm/oracle_backend.hpp"
#include "t2r/llm/planners.hpp"

namespace t2r::bench {

namespace {

std::string summary_of(const std::string& name) {
  static const std::map<std::string, std::string> k = {
      {"text2reaction", "Text2Reaction: LLM Off-Planner, then the On-Planner with the Re-planning Prompt on changes"},
      {"ours-no-online", "Text2Reaction without online re-planning (Off-Planner only)"},
      {"ours-err-offline", "an optimal P0 with one erroneous action, then the On-Planner"},
      {"innermono", "Inner Monologue: closed loop, next action from textual feedback"},
      {"progprompt", "ProgPrompt: a plan program with asserts"},
      {"cape", "CAPE: one step per call, causal error re-prompts"},
      {"tot", "Tree-of-Thought over the three-hop steps"},
      {"no-problem", "ablation w/o P: the Re-planning Prompt without the Problem Statement"},
      {"no-constraint", "ablation w/o C: without the Constraint Statement"},
      {"no-demos", "ablation w/o D: without the Case Demonstrations"},
      {"one-step", "ablation: the three hops in a single step"},
      {"answer-only", "ablation: the final plan only, no reasoning"},
      {"no-consequence", "ablation w/o CI: no consequence inference"},
      {"no-adjust", "ablation w/o PA: the plan adjusted only in the final step"},
      {"no-cause-consequence", "ablation w/o CA&CI: plan adjustment only"}};
  auto it = k.find(name);
  return it == k.end() ? "a variant of the Re-planning Prompt" : it->second;
}

}  // namespace

std::vector<MethodInfo> llm_method_infos() {
  std::vector<MethodInfo> out;
  for (const auto& name : llm::llm_method_names()) {
    out.push_back({name, summary_of(name), true,
                   [name](const MethodContext& c) -> domain::Expected<std::unique_ptr<engine::Method>> {
                     llm::LlmMethodOptions o;
                     o.seed = c.seed;
                     o.repair_rounds = c.repair_rounds;
                     o.require_declared = c.require_declared;
                     if (c.motion) {
                       o.world_check = [m = c.motion](const engine::State& s, engine::ActionId a) {
                         return m->step_check(s, a);
                       };
                     }
                     std::string error;
                     auto m = llm::make_llm_method(name, c.backend, o, &error);
                     if (!m) {
                       domain::Diagnostics ds;
                       ds.error("E267", fmt::format("method '{}' cannot be made: {}", name, error));
                       return ds;
                     }
                     return m;
                   }});
  }
  return out;
}

void prepare_llm_backends() { llm::register_oracle_backend(); }

}  // namespace t2r::bench
