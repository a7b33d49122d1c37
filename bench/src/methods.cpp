#include "t2r/bench/methods.hpp"

#include <algorithm>
#include <chrono>

#include <fmt/format.h>

#include "t2r/engine/motion/feasibility.hpp"
#include "t2r/engine/search/search.hpp"

namespace t2r::bench {

namespace {

using Clock = std::chrono::steady_clock;
namespace search = engine::search;

search::SearchOptions optimal_search(double time_limit_seconds) {
  search::SearchOptions o;
  o.algorithm = search::SearchAlgorithm::AStar;
  o.heuristic = search::HeuristicKind::LmCut;
  o.time_limit_seconds = time_limit_seconds;
  return o;
}

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

// ---------------------------------------------------------------------------------------------------------------
// Motion in episodes

EpisodeMotion::EpisodeMotion(const PreparedVariant& variant, const MotionSettings& settings) : m_world(variant.world) {
  engine::MotionOptions mo;
  mo.budget_ms = settings.budget_ms;
  mo.max_checks = settings.max_checks;
  m_checker = engine::make_motion_checker(*variant.variant->scene, variant.world, mo);
}

EpisodeMotion::~EpisodeMotion() = default;

bool EpisodeMotion::allows(const engine::State& s, engine::ActionId a) {
  auto t0 = Clock::now();
  auto st = m_checker->check(m_world, s, a).status;
  m_seconds += seconds_since(t0);
  return engine::passes(st);
}

engine::StepCheckResult EpisodeMotion::step_check(const engine::State& s, engine::ActionId a) {
  auto t0 = Clock::now();
  engine::MotionVerdict v = m_checker->check(m_world, s, a);
  m_seconds += seconds_since(t0);
  return engine::step_check_result(v, true);
}

std::unique_ptr<EpisodeMotion> make_episode_motion(const PreparedVariant& variant, const MotionSettings& settings) {
  if (!settings.enabled || !variant.variant || !variant.variant->scene) return nullptr;
  return std::make_unique<EpisodeMotion>(variant, settings);
}

// ---------------------------------------------------------------------------------------------------------------
// ModelView

ModelView::ModelView(const engine::GroundedTask& world, const engine::GroundedTask& model,
                     const std::vector<std::string>& hidden_predicates)
    : m_world(world), m_model(model) {
  const auto& wt = world.task();
  const auto& mt = model.task();
  m_object_to_world.resize(mt.objects().size(), domain::ObjectId::none());
  m_object_to_model.resize(wt.objects().size(), domain::ObjectId::none());
  for (std::size_t i = 0; i < mt.objects().size(); ++i) {
    auto w = wt.find_object(mt.objects()[i].name);
    m_object_to_world[i] = w;
    if (w.valid()) m_object_to_model[w.index()] = domain::ObjectId{static_cast<std::uint32_t>(i)};
  }
  m_world_atom.reserve(model.num_atoms());
  m_visible.reserve(model.num_atoms());
  for (const auto& a : model.atoms()) {
    const auto& pname = model.domain().predicate(a.predicate).name;
    bool visible = std::find(hidden_predicates.begin(), hidden_predicates.end(), pname) == hidden_predicates.end();
    domain::GroundAtom w{world.domain().find_predicate(pname), {}};
    if (!w.predicate.valid()) visible = false;
    for (auto o : a.args) {
      auto wo = m_object_to_world[o.index()];
      if (!wo.valid()) visible = false;
      w.args.push_back(wo);
    }
    m_world_atom.push_back(std::move(w));
    m_visible.push_back(visible);
  }
}

engine::State ModelView::observe(const engine::State& world_state) const {
  if (identity()) return world_state;
  engine::State s = m_model.make_state();
  for (std::size_t i = 0; i < m_world_atom.size(); ++i)
    if (m_visible[i] && m_world.holds(m_world_atom[i], world_state))
      s.set(domain::AtomId{static_cast<std::uint32_t>(i)});
  m_model.evaluate_axioms(s);  // derived atoms follow from what is seen
  return s;
}

engine::State ModelView::to_world_state(const engine::State& model_state) const {
  if (identity()) return model_state;
  engine::State s = m_world.make_state();
  for (std::size_t i = 0; i < m_world_atom.size(); ++i) {
    if (!m_visible[i] || !model_state.test(domain::AtomId{static_cast<std::uint32_t>(i)})) continue;
    auto w = m_world.find_atom(m_world_atom[i]);
    if (w.valid()) s.set(w);
  }
  m_world.evaluate_axioms(s);
  return s;
}

engine::ActionCall ModelView::to_world(const engine::ActionCall& call) const {
  if (identity()) return call;
  engine::ActionCall out;
  out.schema = m_world.domain().find_schema(m_model.domain().schema(call.schema).name);
  for (auto o : call.args) out.args.push_back(m_object_to_world[o.index()]);
  return out;
}

engine::ActionCall ModelView::to_model(const engine::ActionCall& call) const {
  if (identity()) return call;
  engine::ActionCall out;
  out.schema = call.schema.valid() ? m_model.domain().find_schema(m_world.domain().schema(call.schema).name)
                                   : domain::SchemaId::none();
  for (auto o : call.args) {
    auto m = o.valid() ? m_object_to_model[o.index()] : domain::ObjectId::none();
    if (!m.valid()) out.schema = domain::SchemaId::none();
    out.args.push_back(m);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------------------------
// strips

namespace {

class StripsMethod : public engine::Method {
 public:
  StripsMethod(const PreparedVariant& v, const StripsOptions& o, EpisodeMotion* motion)
      : m_options(o),
        m_motion(motion),
        m_view(v.world, o.full_model ? v.world : v.baseline,
               o.full_model ? std::vector<std::string>{} : v.hidden_predicates) {}

  std::string name() const override { return m_options.full_model ? "strips-full" : "strips"; }
  std::string describe() const override {
    return fmt::format("symbolic: A* with LM-cut, {} model ({} objects, {} atoms)",
                       m_options.full_model ? "world" : "own", m_view.model().task().objects().size(),
                       m_view.model().num_atoms());
  }

  engine::Proposal react(const engine::EpisodeView& view, const engine::Event& event) override {
    switch (event.kind) {
      case engine::EventKind::StepDone: m_repeats = 0; return {};
      case engine::EventKind::StepFailed: {
        bool same =
            m_last_failed && m_last_failed->schema == event.step.schema && m_last_failed->args == event.step.args;
        m_repeats = same ? m_repeats + 1 : 1;
        m_last_failed = event.step;
        if (m_repeats >= m_options.max_repeated_failures) {
          engine::Proposal p;
          p.status = engine::Proposal::Status::GiveUp;
          p.note = fmt::format("{} failed {} times in a row and my model cannot explain why",
                               engine::call_name(view.task, event.step), m_repeats);
          return p;
        }
        return replan(view);
      }
      case engine::EventKind::Start:
      case engine::EventKind::Change:
      case engine::EventKind::PlanExhausted: return replan(view);
    }
    return {};
  }

 private:
  engine::Proposal replan(const engine::EpisodeView& view) {
    engine::Proposal p;
    auto t0 = Clock::now();
    const double motion_before = m_motion ? m_motion->seconds() : 0;
    engine::State mine = m_view.observe(view.state);
    auto so = optimal_search(m_options.time_limit_seconds);
    if (m_motion) {
      // The planner sees motion through its own model: what it believes the world is, checked in the scene.
      so.action_filter = [this](const engine::State& s, engine::ActionId a) {
        if (m_view.identity()) return m_motion->allows(s, a);
        const auto& ga = m_view.model().action(a);
        auto call = m_view.to_world(engine::ActionCall{ga.schema, ga.args});
        auto wa = m_view.world().find_action(call.schema, call.args);
        return !wa.valid() || m_motion->allows(m_view.to_world_state(s), wa);
      };
    }
    auto r = search::plan_from(m_view.model(), mine, so);
    // Motion queries made during the search are motion time, not planning time.
    p.counters.planning_seconds = seconds_since(t0) - (m_motion ? m_motion->seconds() - motion_before : 0.0);
    if (!r.solved()) {
      p.status = engine::Proposal::Status::GiveUp;
      p.note = "no plan in my model: " + r.message();
      return p;
    }
    p.status = engine::Proposal::Status::NewPlan;
    for (auto a : r.plan) {
      const auto& ga = m_view.model().action(a);
      p.plan.push_back(m_view.to_world(engine::ActionCall{ga.schema, ga.args}));
    }
    return p;
  }

  StripsOptions m_options;
  EpisodeMotion* m_motion;
  ModelView m_view;
  std::optional<engine::ActionCall> m_last_failed;
  std::size_t m_repeats = 0;
};

}  // namespace

std::unique_ptr<engine::Method> make_strips_method(const PreparedVariant& variant, const StripsOptions& options,
                                                   EpisodeMotion* motion) {
  return std::make_unique<StripsMethod>(variant, options, motion);
}

// ---------------------------------------------------------------------------------------------------------------
// Registry

std::vector<MethodInfo> llm_method_infos();  // llm_methods.cpp

const std::vector<MethodInfo>& methods() {
  static const std::vector<MethodInfo> all = [] {
    std::vector<MethodInfo> out = llm_method_infos();
    out.push_back({"strips",
                   "optimal STRIPS re-planning (A*, LM-cut) on every change and failure, with the baselines' model",
                   false, [](const MethodContext& c) -> domain::Expected<std::unique_ptr<engine::Method>> {
                     StripsOptions o;
                     o.time_limit_seconds = c.search_time_limit_seconds;
                     return make_strips_method(c.variant, o, c.motion);
                   }});
    out.push_back({"strips-full", "optimal STRIPS re-planning with the full world model (the L_gt reference)", false,
                   [](const MethodContext& c) -> domain::Expected<std::unique_ptr<engine::Method>> {
                     StripsOptions o;
                     o.full_model = true;
                     o.time_limit_seconds = c.search_time_limit_seconds;
                     return make_strips_method(c.variant, o, c.motion);
                   }});
    out.push_back({"learned", "a policy learned from the optimal planner's demonstrations (t2r learn)", false,
                   [](const MethodContext& c) { return make_learned_method(c); }});
    return out;
  }();
  return all;
}

const MethodInfo* find_method(const std::string& name) {
  for (const auto& m : methods())
    if (m.name == name) return &m;
  return nullptr;
}

domain::Expected<std::vector<const MethodInfo*>> parse_method_list(const std::string& list) {
  std::vector<const MethodInfo*> out;
  domain::Diagnostics ds;
  std::vector<std::string> names;
  for (const auto& m : methods()) names.push_back(m.name);
  std::size_t start = 0;
  while (start <= list.size()) {
    auto comma = list.find(',', start);
    std::string n = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    start = comma == std::string::npos ? list.size() + 1 : comma + 1;
    while (!n.empty() && n.front() == ' ') n.erase(n.begin());
    while (!n.empty() && n.back() == ' ') n.pop_back();
    if (n.empty()) continue;
    const MethodInfo* m = find_method(n);
    if (!m) {
      ds.error("E266", domain::unknown_choice("method", n, names));
      continue;
    }
    if (std::find(out.begin(), out.end(), m) == out.end()) out.push_back(m);
  }
  if (out.empty() && !ds.has_errors()) ds.error("E266", "no method given (--methods a,b,...)");
  if (ds.has_errors()) return ds;
  return out;
}

std::optional<std::optional<std::uint64_t>> CostCache::find(const engine::State& s) const {
  std::lock_guard<std::mutex> lock(m_mutex);
  auto it = m_costs.find(s);
  if (it == m_costs.end()) return std::nullopt;
  return it->second;
}

void CostCache::insert(const engine::State& s, std::optional<std::uint64_t> cost) {
  std::lock_guard<std::mutex> lock(m_mutex);
  m_costs.emplace(s, cost);
}

engine::EpisodeOptions episode_options(const PreparedVariant& variant, double time_limit_seconds, EpisodeMotion* motion,
                                       double* classification_seconds, CostCache* costs) {
  engine::EpisodeOptions o;
  const engine::GroundedTask* world = &variant.world;
  o.cost_to_go = [world, time_limit_seconds, motion, classification_seconds,
                  costs](const engine::State& s) -> std::optional<std::uint64_t> {
    auto t0 = Clock::now();
    const double motion_before = motion ? motion->seconds() : 0;
    std::optional<std::uint64_t> cost;
    if (auto known = costs ? costs->find(s) : std::nullopt) {
      cost = *known;
    } else {
      auto so = optimal_search(time_limit_seconds);
      if (motion)
        so.action_filter = [motion](const engine::State& x, engine::ActionId a) { return motion->allows(x, a); };
      auto r = search::plan_from(*world, s, so);
      if (r.solved()) cost = static_cast<std::uint64_t>(r.cost);
      // A search cut short by a limit proves nothing: only decided costs are remembered.
      if (costs && (r.solved() || r.status == search::SearchStatus::Unsolvable)) costs->insert(s, cost);
    }
    if (classification_seconds)
      *classification_seconds += seconds_since(t0) - (motion ? motion->seconds() - motion_before : 0.0);
    return cost;
  };
  if (motion) o.check = [motion](const engine::State& s, engine::ActionId a) { return motion->step_check(s, a); };
  return o;
}

std::optional<std::size_t> optimal_length(const engine::GroundedTask& task, const engine::State& from,
                                          double time_limit_seconds, EpisodeMotion* motion) {
  auto so = optimal_search(time_limit_seconds);
  if (motion) so.action_filter = [motion](const engine::State& x, engine::ActionId a) { return motion->allows(x, a); };
  auto r = search::plan_from(task, from, so);
  if (!r.solved()) return std::nullopt;
  return r.plan.size();
}

}  // namespace t2r::bench
