// The LLM methods of the registry: every method of the LLM bridge's table (llm/planners.hpp), over the run's backend.
#include <fmt/format.h>

#include "t2r/bench/methods.hpp"
#include "t2r/llm/planners.hpp"

namespace t2r::bench {

std::vector<MethodInfo> llm_method_infos() {
  std::vector<MethodInfo> out;
  for (const auto& info : llm::llm_methods()) {
    out.push_back({info.name, info.summary, true,
                   [name = info.name](const MethodContext& c) -> domain::Expected<std::unique_ptr<engine::Method>> {
                     llm::LlmMethodOptions o;
                     o.seed = c.seed;
                     o.repair_rounds = c.repair_rounds;
                     o.require_declared = c.require_declared;
                     o.prompts = c.prompts;
                     if (c.motion) {
                       o.world_check = [m = c.motion](const engine::State& s, engine::ActionId a) {
                         return m->step_check(s, a);
                       };
                     }
                     auto m = llm::make_llm_method(name, c.backend, o);
                     if (!m) {
                       domain::Diagnostics ds;
                       ds.error("E267", fmt::format("method '{}' cannot be made", name));
                       ds.append(m.diagnostics());
                       return ds;
                     }
                     return m;
                   }});
  }
  return out;
}

std::shared_ptr<const llm::PromptLibrary> load_prompts_once(const std::vector<const MethodInfo*>& methods) {
  bool llm = false;
  for (const auto* m : methods) llm = llm || m->uses_llm;
  if (!llm) return nullptr;
  auto lib = llm::PromptLibrary::load();
  // A library that does not load is left to the methods, which report it when they are made.
  if (!lib) return nullptr;
  return std::make_shared<const llm::PromptLibrary>(std::move(*lib));
}

}  // namespace t2r::bench
