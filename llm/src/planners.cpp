#include "t2r/llm/planners.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "llm_method.hpp"
#include "t2r/domain/names.hpp"
#include "t2r/llm/replanning_prompt.hpp"

namespace t2r::llm {

namespace {

using detail::OfflinePlan;

LlmMethodInfo::Make text2reaction(Variant v, OfflinePlan offline = OfflinePlan::Llm, bool online = true) {
  return [=](const std::string& name, std::shared_ptr<LlmBackend> b, const LlmMethodOptions& o,
             std::shared_ptr<const PromptLibrary> lib) {
    return detail::make_text2reaction(name, std::move(b), o, std::move(lib), v, offline, online);
  };
}

// The ablations of the Re-planning Prompt; their names are the variants' (replanning_prompt.hpp).
const char* ablation_summary(Variant v) {
  switch (v) {
    case Variant::NoProblem: return "ablation w/o P: the Re-planning Prompt without the Problem Statement";
    case Variant::NoConstraint: return "ablation w/o C: without the Constraint Statement";
    case Variant::NoDemos: return "ablation w/o D: without the Case Demonstrations";
    case Variant::OneStep: return "ablation: the three hops in a single step";
    case Variant::AnswerOnly: return "ablation: the final plan only, no reasoning";
    case Variant::NoConsequence: return "ablation w/o CI: no consequence inference";
    case Variant::NoAdjust: return "ablation w/o PA: the plan adjusted only in the final step";
    case Variant::NoCauseConsequence: return "ablation w/o CA&CI: plan adjustment only";
    case Variant::Full: break;
  }
  return "a variant of the Re-planning Prompt";
}

std::vector<LlmMethodInfo> method_table() {
  std::vector<LlmMethodInfo> t = {
      {"text2reaction", "Text2Reaction: LLM Off-Planner, then the On-Planner with the Re-planning Prompt on changes",
       text2reaction(Variant::Full)}};
  for (const auto& name : variant_names()) {
    Variant v = parse_variant(name).value_or(Variant::Full);
    if (v != Variant::Full) t.push_back({name, ablation_summary(v), text2reaction(v)});
  }
  t.push_back({"ours-no-online", "Text2Reaction without online re-planning (Off-Planner only)",
               text2reaction(Variant::Full, OfflinePlan::Llm, false)});
  t.push_back({"ours-err-offline", "an optimal P0 with one erroneous action, then the On-Planner",
               text2reaction(Variant::Full, OfflinePlan::ErroneousOptimal)});
  t.push_back(
      {"innermono", "Inner Monologue: closed loop, next action from textual feedback", detail::make_inner_monologue});
  t.push_back({"progprompt", "ProgPrompt: a plan program with asserts", detail::make_progprompt});
  t.push_back({"cape", "CAPE: one step per call, causal error re-prompts", detail::make_cape});
  t.push_back({"tot", "Tree-of-Thought over the three-hop steps", detail::make_tree_of_thought});
  return t;
}

}  // namespace

const std::vector<LlmMethodInfo>& llm_methods() {
  static const std::vector<LlmMethodInfo> table = method_table();
  return table;
}

const std::vector<std::string>& llm_method_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& m : llm_methods()) n.push_back(m.name);
    return n;
  }();
  return names;
}

std::unique_ptr<engine::Method> make_llm_method(const std::string& name, std::shared_ptr<LlmBackend> backend,
                                                const LlmMethodOptions& options, std::string* error) {
  auto fail = [&](std::string why) -> std::unique_ptr<engine::Method> {
    if (error) *error = std::move(why);
    return nullptr;
  };
  if (!backend) return fail("no LLM backend");
  const auto& table = llm_methods();
  auto it = std::find_if(table.begin(), table.end(), [&](const LlmMethodInfo& m) { return m.name == name; });
  if (it == table.end()) {
    std::string hint = domain::did_you_mean(domain::suggest(name, llm_method_names()));
    return fail(fmt::format("unknown LLM method '{}'{}", name, hint.empty() ? std::string() : ": " + hint));
  }
  std::shared_ptr<const PromptLibrary> lib = options.prompts;
  if (!lib) {
    auto loaded = PromptLibrary::load(options.prompts_dir);
    if (!loaded) return fail(domain::render(loaded.diagnostics()));
    lib = std::make_shared<const PromptLibrary>(std::move(*loaded));
  }
  return it->make(name, std::move(backend), options, std::move(lib));
}

}  // namespace t2r::llm
