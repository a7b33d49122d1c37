// The method registry: every planning method a benchmark can run, by name.
//
// Overview: a method is made fresh for each episode from a MethodContext (the prepared variant with its world and
// baseline models, the LLM backend, the seed). `strips` re-plans optimally (A* with LM-cut) on every change and
// failure with its OWN model: `strips` itself gets the reduced baseline model of the variant (for most suites that is
// the full model; for `realworld` it lacks the unseen objects and attributes) and observes the world through it, so
// atoms its model lacks are invisible to it; `strips-full` always plans with the world model and is what L_gt is
// measured with. The LLM methods (text2reaction, its variants and ablations, the prior methods) come from the LLM
// bridge; `learned` from the learned baseline (learned.hpp).
//
// Motion: a variant whose task has a scene (PreparedVariant::scene) runs with motion checks. One checker is made per
// episode (make_episode_motion) and shared by the executor's step check, the planners' action filter and the change
// classification, all on the episode's thread; it times every query, so reports split motion time from planning.
//
//   const MethodInfo* m = find_method("strips");
//   auto method = m->make(context);   // Expected<std::unique_ptr<engine::Method>>
//   EpisodeResult r = run_episode(prepared->world, **method, episode_options(*prepared));
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "t2r/bench/model_view.hpp"
#include "t2r/bench/suite.hpp"
#include "t2r/domain/diagnostic.hpp"
#include "t2r/engine/episode/executor.hpp"
#include "t2r/engine/episode/method.hpp"

namespace t2r::llm {
class LlmBackend;
class PromptLibrary;
}  // namespace t2r::llm
namespace t2r::engine {
class LearnedPolicy;
class FeasibilityChecker;
}  // namespace t2r::engine

namespace t2r::bench {

// The motion checker of one episode, timing every query (see the overview). Not thread-safe, like the checker.
class EpisodeMotion;

// A symbolic method's time for one search during an episode (the STRIPS baselines' re-planning).
inline constexpr double k_method_search_seconds = 30;
// The time of one cost-to-go search when a change is classified (episode_options).
inline constexpr double k_classification_search_seconds = 10;

struct MethodContext {
  const PreparedVariant& variant;
  std::shared_ptr<llm::LlmBackend> backend;  // null when no LLM method is run
  std::uint64_t seed = 1;
  std::string learned_model_path;  // `learned`: the trained policy file (t2r learn), read when no policy is given
  double search_time_limit_seconds = k_method_search_seconds;
  std::shared_ptr<const engine::LearnedPolicy> learned_policy = nullptr;  // `learned`: trained or loaded once
  EpisodeMotion* motion = nullptr;  // the episode's motion checks, null without a scene
  std::size_t repair_rounds = 2;    // LLM methods: rounds a rejected plan goes back
  // LLM methods: an operation its object's group does not declare rejects the plan (E403), as in `t2r validate`;
  // false: `--allow-undeclared`.
  bool require_declared = true;
  // LLM methods: the prompt library of the run (load_prompts_once), shared read-only by every episode's method; null:
  // each method reads the templates itself.
  std::shared_ptr<const llm::PromptLibrary> prompts = nullptr;
};

using MethodFactory = std::function<domain::Expected<std::unique_ptr<engine::Method>>(const MethodContext&)>;

struct MethodInfo {
  std::string name;
  std::string summary;
  bool uses_llm = false;
  MethodFactory make;
};

// The prompt library for the LLM methods among `methods`, read once for a whole run; null when none of them uses an
// LLM or the templates do not load (the methods then report why when they are made).
std::shared_ptr<const llm::PromptLibrary> load_prompts_once(const std::vector<const MethodInfo*>& methods);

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
// With `motion`, motion-infeasible actions are inapplicable to the planner (so it inserts the Open(Door1) it needs).
std::unique_ptr<engine::Method> make_strips_method(const PreparedVariant& variant, const StripsOptions& options = {},
                                                   EpisodeMotion* motion = nullptr);

// The learned baseline (learned.hpp): the context's policy, or the one in its model file. E267 when there is neither,
// with the file's own diagnostics (E001, E160, E272) when it does not load.
domain::Expected<std::unique_ptr<engine::Method>> make_learned_method(const MethodContext& context);

struct MotionSettings {
  bool enabled = true;           // `--no-motion` turns the checks off
  double budget_ms = 50;         // per query (`--motion-budget-ms`)
  std::uint64_t max_checks = 0;  // per query, validity checks (0: unlimited): a budget that does not depend on load
};

class EpisodeMotion {
 public:
  EpisodeMotion(const PreparedVariant& variant, const MotionSettings& settings);
  ~EpisodeMotion();
  EpisodeMotion(const EpisodeMotion&) = delete;
  EpisodeMotion& operator=(const EpisodeMotion&) = delete;

  engine::FeasibilityChecker& checker() { return *m_checker; }
  // True when the world action is not motion-infeasible in the world state (Unknown counts as possible).
  bool allows(const engine::State& world_state, engine::ActionId world_action);
  engine::StepCheckResult step_check(const engine::State& world_state, engine::ActionId world_action);
  double seconds() const { return m_seconds; }  // time in motion queries so far

 private:
  const engine::GroundedTask& m_world;
  std::unique_ptr<engine::FeasibilityChecker> m_checker;
  double m_seconds = 0;
};

// The episode's motion checks: null when the variant has no scene or motion is off.
std::unique_ptr<EpisodeMotion> make_episode_motion(const PreparedVariant& variant, const MotionSettings& settings);

// The episode options a benchmark uses: the step limit, the engine's change classification by optimal cost-to-go in
// the world model, and with `motion` the motion check of every step (and motion-aware costs-to-go).
// Optimal costs-to-go in one variant's world, shared by all its episodes (thread-safe): the episodes of different
// methods pass through many of the same states, and a cost depends on the state alone (motion proofs of
// infeasibility are geometric, so they do not depend on timing).
class CostCache {
 public:
  std::optional<std::optional<std::uint64_t>> find(const engine::State& s) const;
  void insert(const engine::State& s, std::optional<std::uint64_t> cost);

 private:
  mutable std::mutex m_mutex;
  std::unordered_map<engine::State, std::optional<std::uint64_t>, engine::StateHash> m_costs;
};

// `classification_seconds`, when given, accumulates the time of those costs-to-go (motion queries excluded);
// `costs`, when given, remembers them across episodes of the variant.
engine::EpisodeOptions episode_options(const PreparedVariant& variant,
                                       double time_limit_seconds = k_classification_search_seconds,
                                       EpisodeMotion* motion = nullptr, double* classification_seconds = nullptr,
                                       CostCache* costs = nullptr);

// The optimal plan length from the world's initial state (|A| of Table II), nullopt if none within the limit.
std::optional<std::size_t> optimal_length(const engine::GroundedTask& task, const engine::State& from,
                                          double time_limit_seconds = 30, EpisodeMotion* motion = nullptr);

}  // namespace t2r::bench
