#include "t2r/bench/learned.hpp"

#include <chrono>
#include <optional>

#include <fmt/format.h>

#include "t2r/bench/model_view.hpp"
#include "t2r/translators/load.hpp"

namespace t2r::bench {

namespace {

using Clock = std::chrono::steady_clock;

// Wraps the expert and writes down each decision: the state at its last reaction and the step executed from it.
// Every change of the world state reaches the method (a step as StepDone/StepFailed, an interference as Change), so
// the state saved at the last reaction is the one the next step starts from.
class Recorder : public engine::Method {
 public:
  Recorder(engine::Method& expert, const engine::GroundedTask& task, std::vector<engine::Demonstration>& out)
      : m_expert(expert), m_task(task), m_out(out) {}
  std::string name() const override { return m_expert.name(); }
  engine::Proposal react(const engine::EpisodeView& view, const engine::Event& event) override {
    if (event.kind == engine::EventKind::StepDone && m_last) {
      auto id = m_task.find_action(event.step.schema, event.step.args);
      if (id.valid()) m_out.push_back({&m_task, *m_last, {id}});
    }
    m_last = view.state;
    return m_expert.react(view, event);
  }

 private:
  engine::Method& m_expert;
  const engine::GroundedTask& m_task;
  std::vector<engine::Demonstration>& m_out;
  std::optional<engine::State> m_last;
};

class LearnedBaseline : public engine::Method {
 public:
  LearnedBaseline(const PreparedVariant& v, std::shared_ptr<const engine::LearnedPolicy> policy)
      : m_policy(std::move(policy)), m_view(v.world, v.baseline, v.hidden_predicates) {}

  std::string name() const override { return "learned"; }
  std::string describe() const override {
    return fmt::format("learned: averaged perceptron over relational features ({} weights), own model",
                       m_policy->weights().size());
  }

  engine::Proposal react(const engine::EpisodeView& view, const engine::Event& event) override {
    if (event.kind == engine::EventKind::StepDone) {
      m_repeats = 0;
      return {};
    }
    if (event.kind == engine::EventKind::StepFailed) {
      bool same = m_last_failed && m_last_failed->schema == event.step.schema && m_last_failed->args == event.step.args;
      m_repeats = same ? m_repeats + 1 : 1;
      m_last_failed = event.step;
      if (m_repeats >= k_max_repeated_failures) {
        engine::Proposal p;
        p.status = engine::Proposal::Status::GiveUp;
        p.note = fmt::format("{} failed {} times in a row and the policy knows nothing else to do",
                             engine::call_name(view.task, event.step), m_repeats);
        return p;
      }
    }
    auto t0 = Clock::now();
    engine::Proposal p;
    engine::State mine = m_view.observe(view.state);
    auto plan = m_policy->rollout(m_view.model(), mine, k_max_plan_length);
    p.counters.planning_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    if (plan.empty() && !m_view.model().is_goal(mine)) {
      p.status = engine::Proposal::Status::GiveUp;
      p.note = "the policy proposes no action";
      return p;
    }
    p.status = engine::Proposal::Status::NewPlan;
    for (auto a : plan) {
      const auto& ga = m_view.model().action(a);
      p.plan.push_back(m_view.to_world(engine::ActionCall{ga.schema, ga.args}));
    }
    return p;
  }

 private:
  static constexpr std::size_t k_max_repeated_failures = 3;
  static constexpr std::size_t k_max_plan_length = 100;
  std::shared_ptr<const engine::LearnedPolicy> m_policy;
  ModelView m_view;
  std::optional<engine::ActionCall> m_last_failed;
  std::size_t m_repeats = 0;
};

}  // namespace

std::vector<const Variant*> training_variants(const Suite& suite) {
  std::vector<const Variant*> out;
  for (const auto& v : suite.variants)
    if (v.training) out.push_back(&v);
  if (out.empty())
    for (const auto& v : suite.variants)
      if (v.seen) out.push_back(&v);
  return out;
}

domain::Expected<TrainedPolicy> train_learned(const Suite& suite, const engine::TrainingOptions& options,
                                              const MotionSettings& motion) {
  domain::Diagnostics ds;
  auto variants = training_variants(suite);
  if (variants.empty()) {
    ds.error("E273", fmt::format("suite '{}' has no training variants: mark the demonstrations with \"training\": true "
                                 "(or \"seen\": true)",
                                 suite.name));
    return ds;
  }
  std::vector<std::shared_ptr<const PreparedVariant>> prepared;  // the demonstrations point into these
  std::vector<engine::Demonstration> demos;
  TrainedPolicy out;
  out.file.suite = suite.name;
  for (const Variant* v : variants) {
    auto p = prepare_variant(suite, *v);
    if (!p) {
      ds.error("E270", fmt::format("training variant '{}' cannot be prepared", v->id));
      ds.append(p.diagnostics());
      continue;
    }
    prepared.push_back(p.value());
    const PreparedVariant& pv = *prepared.back();
    auto m = make_episode_motion(pv, motion);
    StripsOptions so;
    so.full_model = true;
    auto expert = make_strips_method(pv, so, m.get());
    Recorder recorder(*expert, pv.world, demos);
    auto r = engine::run_episode(pv.world, recorder, episode_options(pv, k_classification_search_seconds, m.get()));
    if (!r.success) {
      ds.error("E270", fmt::format("training variant '{}': the optimal planner does not reach the goal ({})", v->id,
                                   r.end_reason));
      continue;
    }
    out.file.training_variants.push_back(v->id);
  }
  if (ds.has_errors()) return ds;
  engine::TrainingReport report;
  auto policy = engine::LearnedPolicy::train(demos, options, &report);
  out.file.epochs = options.epochs;
  out.file.examples = report.examples;
  out.file.final_mistakes = report.final_mistakes;
  out.file.weights = policy.weights();
  out.policy = std::make_shared<const engine::LearnedPolicy>(std::move(policy));
  return out;
}

domain::Expected<std::shared_ptr<const engine::LearnedPolicy>> load_learned_model(const std::string& path) {
  auto src = translators::read_source(path);
  if (!src) return std::move(src.diagnostics());
  auto m = translators::read_learned_model(src.value());
  if (!m) return std::move(m.diagnostics());
  return std::make_shared<const engine::LearnedPolicy>(std::move(m->weights));
}

domain::Expected<std::unique_ptr<engine::Method>> make_learned_method(const MethodContext& c) {
  std::shared_ptr<const engine::LearnedPolicy> policy = c.learned_policy;
  if (!policy) {
    if (c.learned_model_path.empty()) {
      domain::Diagnostics ds;
      ds.error("E267",
               "method 'learned' needs a trained policy: pass --learned-model FILE (written by `t2r learn`) "
               "or run it in `t2r bench`, which trains it from the suite's training variants");
      return ds;
    }
    auto loaded = load_learned_model(c.learned_model_path);
    if (!loaded) {
      domain::Diagnostics ds;
      ds.error("E267", fmt::format("method 'learned' cannot read its model '{}'", c.learned_model_path));
      ds.append(loaded.diagnostics());
      return ds;
    }
    policy = loaded.value();
  }
  return std::unique_ptr<engine::Method>(std::make_unique<LearnedBaseline>(c.variant, std::move(policy)));
}

}  // namespace t2r::bench
