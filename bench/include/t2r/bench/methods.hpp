// The method registry: every planning method a benchmark can run, by name.
//
// Overview: a method is made fresh for each episode from a MethodContext (the prepared variant with its world and
// baseline models, the LLM backend, the seed). `strips` re-plans optimally (A* with LM-cut) on every change and
// failure with its OWN model: `strips` itself gets the reduced baseline model of the variant (for most suites that is
// the full model; for `realworld` it lacks the unseen objects and attributes) and observes the world through it, so
// atoms its model lacks are invisible to it; `strips-full` always plans with the world model and is what L_gt is
// measured with. The LLM methods (text2reaction, its variants and ablations, the prior methods) come from the LLM
// bridge; `learned` from the learned baseline (make_learned_method below).
//
//   const MethodInfo* m = find_method("strips");
//   auto method = m->make(context);   // Expected<std::unique_ptr<engine::Method>>
//   EpisodeResult r = run_episode(prepared->world, **method, episode_options(*prepared));
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "t2r/bench/model_view.hpp"
#include "t2r/bench/suite.hpp"
#include "t2r/domain/diagnostic.hpp"
#include "t2r/engine/episode/executor.hpp"
#include "t2r/engine/episode/method.hpp"

namespace t2r::llm {
class LlmBackend;
}

namespace t2r::bench {

struct MethodContext {
  const PreparedVariant& variant;
  std::shared_ptr<llm::LlmBackend> backend;  // null when no LLM method is run
  std::uint64_t seed = 1;
  std::string learned_model_path;  // `learned`: the trained policy file (t2r learn)
  double search_time_limit_seconds = 30;
};

using MethodFactory = std::function<domain::Expected<std::unique_ptr<engine::Method>>(const MethodContext&)>;

struct MethodInfo {
  std::string name;
  std::string summary;
  bool uses_llm = false;
  MethodFactory make;
};

// Makes `--llm oracle` available when the LLM bridge is built in (call once before llm::make_backend).
void prepare_llm_backends();

// Every registered method, in the order reports list them.
const std::vector<MethodInfo>& methods();
// nullptr when unknown.
const MethodInfo* find_method(const std::string& name);
// Parses "a,b,c": E266 for an unknown name (did you mean), duplicates removed.
domain::Expected<std::vector<const MethodInfo*>> parse_method_list(const std::string& list);

struct StripsOptions {
  bool full_model = false;  // plan with the world model instead of the variant's baseline model
  double time_limit_seconds = 30;
  std::size_t max_repeated_failures = 3;  // give up after the same step failed this often in a row
};
std::unique_ptr<engine::Method> make_strips_method(const PreparedVariant& variant, const StripsOptions& options = {});

// The learned baseline: defined by the learned-policy component (engine/include/t2r/engine/learned/). Builds without
// it answer E267.
domain::Expected<std::unique_ptr<engine::Method>> make_learned_method(const MethodContext& context);

// The episode options a benchmark uses: the step limit, and the engine's change classification by optimal
// cost-to-go in the world model.
engine::EpisodeOptions episode_options(const PreparedVariant& variant, double time_limit_seconds = 10);

// The optimal plan length from the world's initial state (|A| of Table II), nullopt if none within the limit.
std::optional<std::size_t> optimal_length(const engine::GroundedTask& task, const engine::State& from,
                                          double time_limit_seconds = 30);

}  // namespace t2r::bench
