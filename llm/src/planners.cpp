#include "t2r/llm/planners.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "llm_method.hpp"
#include "t2r/domain/names.hpp"
#include "t2r/llm/error_codes.hpp"
#include "t2r/llm/offline_prompt.hpp"
#include "t2r/llm/prior_methods.hpp"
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

// The Re-planning Prompt of variant `v`, and at the start of an episode the Off-Planner's prompt when the method's P0
// comes from the model (ours-err-offline's does not: its first prompt is always the On-Planner's).
FirstPrompt replanning_prompt(Variant v, OfflinePlan offline = OfflinePlan::Llm) {
  return [=](const PromptLibrary& lib, const ReplanningInput& in, std::optional<Variant> variant) {
    if (offline == OfflinePlan::Llm && in.history.empty() && in.changes.empty())
      return build_offline_request(lib, in.task);
    return build_replanning_request(lib, in, variant.value_or(v));
  };
}

// Inner Monologue's dialogue opens with the scene as it is.
ChatRequest innermono_prompt(const PromptLibrary& lib, const ReplanningInput& in, std::optional<Variant>) {
  return build_innermono_request(lib, in.task, {"Scene: " + describe_scene(in.task, in.state)});
}

ChatRequest cape_prompt(const PromptLibrary& lib, const ReplanningInput& in, std::optional<Variant>) {
  return build_cape_request(lib, in.task, in.history, "");
}

ChatRequest progprompt_prompt(const PromptLibrary& lib, const ReplanningInput& in, std::optional<Variant>) {
  return build_progprompt_request(lib, in.task);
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
  using K = ReplyKind;
  std::vector<LlmMethodInfo> t = {
      {"text2reaction", "Text2Reaction: LLM Off-Planner, then the On-Planner with the Re-planning Prompt on changes",
       text2reaction(Variant::Full), K::Plan, replanning_prompt(Variant::Full)}};
  for (const auto& name : variant_names()) {
    Variant v = parse_variant(name).value_or(Variant::Full);
    if (v != Variant::Full) t.push_back({name, ablation_summary(v), text2reaction(v), K::Plan, replanning_prompt(v)});
  }
  t.push_back({"ours-no-online", "Text2Reaction without online re-planning (Off-Planner only)",
               text2reaction(Variant::Full, OfflinePlan::Llm, false), K::Plan, replanning_prompt(Variant::Full)});
  t.push_back({"ours-err-offline", "an optimal P0 with one erroneous action, then the On-Planner",
               text2reaction(Variant::Full, OfflinePlan::ErroneousOptimal), K::Plan,
               replanning_prompt(Variant::Full, OfflinePlan::ErroneousOptimal)});
  t.push_back({"innermono", "Inner Monologue: closed loop, next action from textual feedback",
               detail::make_inner_monologue, K::NextAction, innermono_prompt});
  t.push_back({"progprompt", "ProgPrompt: a plan program with asserts", detail::make_progprompt, K::PlanProgram,
               progprompt_prompt});
  t.push_back(
      {"cape", "CAPE: one step per call, causal error re-prompts", detail::make_cape, K::NextAction, cape_prompt});
  // Its proposals and votes extend the Re-planning Prompt, which is what is shown for it.
  t.push_back({"tot", "Tree-of-Thought over the three-hop steps", detail::make_tree_of_thought, K::Plan,
               replanning_prompt(Variant::Full)});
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

const LlmMethodInfo* find_llm_method(std::string_view name) {
  const auto& table = llm_methods();
  auto it = std::find_if(table.begin(), table.end(), [&](const LlmMethodInfo& m) { return m.name == name; });
  return it == table.end() ? nullptr : &*it;
}

domain::Expected<std::unique_ptr<engine::Method>> make_llm_method(const std::string& name,
                                                                  std::shared_ptr<LlmBackend> backend,
                                                                  const LlmMethodOptions& options) {
  domain::Diagnostics ds;
  if (!backend) {
    ds.error(codes::config_error, fmt::format("the LLM method '{}' has no backend", name));
    return ds;
  }
  const LlmMethodInfo* info = find_llm_method(name);
  if (!info) {
    std::string hint = domain::did_you_mean(domain::suggest(name, llm_method_names()));
    ds.error(codes::unknown_method,
             fmt::format("unknown LLM method '{}'{}", name, hint.empty() ? std::string() : ": " + hint));
    return ds;
  }
  std::shared_ptr<const PromptLibrary> lib = options.prompts;
  if (!lib) {
    auto loaded = PromptLibrary::load(options.prompts_dir);
    if (!loaded) return std::move(loaded.diagnostics());
    lib = std::make_shared<const PromptLibrary>(std::move(*loaded));
  }
  return info->make(name, std::move(backend), options, std::move(lib));
}

}  // namespace t2r::llm
