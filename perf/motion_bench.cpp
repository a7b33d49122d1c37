// Motion feasibility speed on the shipped Walk-Place scene: a feasible base query, an arm query, proving a
// closed-door query infeasible, and the cache hit rate of a breadth-first search that filters every expansion.
//
//   build/perf/motion_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
//
// Each timed query runs with the cache off and a fresh seed, so it is a real plan, not a lookup. The counters
// p50_ms / p95_ms are over all iterations of one run.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <unordered_set>

#include "t2r/engine/grounding.hpp"
#include "t2r/engine/motion/feasibility.hpp"
#include "t2r/translators/load.hpp"
#include "t2r/translators/scene_json.hpp"

namespace {

using namespace t2r;

struct Fixture {
  translators::LoadedProblem problem;
  domain::Scene scene;
  engine::GroundedTask g;

  engine::ActionId action(const char* op, std::vector<const char*> args) const {
    std::vector<domain::ObjectId> ids;
    for (auto* a : args) ids.push_back(problem.task->find_object(a));
    return g.find_action(problem.domain->find_schema(op), ids);
  }
  engine::AtomId atom(const char* pred, std::vector<const char*> args) const {
    std::vector<domain::ObjectId> ids;
    for (auto* a : args) ids.push_back(problem.task->find_object(a));
    return g.find_atom({problem.domain->find_predicate(pred), ids});
  }
};

Fixture& fixture() {
  static Fixture f = [] {
    std::string root = T2R_SOURCE_DIR;
    auto p = translators::load_problem(root + "/tasks/domains/walkplace.t2r",
                                       root + "/tasks/realworld/walk_place_door_closed.task");
    auto src = translators::read_source(root + "/tasks/scenes/walkplace.json");
    auto scene = translators::read_scene(src.value());
    auto g = engine::ground(p->task);
    return Fixture{p.value(), scene.value(), std::move(g.value())};
  }();
  return f;
}

void percentiles(benchmark::State& state, std::vector<double>& ms) {
  if (ms.empty()) return;
  std::sort(ms.begin(), ms.end());
  state.counters["p50_ms"] = ms[ms.size() / 2];
  state.counters["p95_ms"] = ms[std::min(ms.size() - 1, ms.size() * 95 / 100)];
}

void run_queries(benchmark::State& state, const engine::State& s, engine::ActionId a, engine::MotionStatus expect) {
  auto& f = fixture();
  std::vector<double> ms;
  std::uint32_t seed = 1;
  std::size_t wrong = 0;
  for (auto _ : state) {
    state.PauseTiming();
    engine::MotionOptions o;
    o.cache = false;
    o.seed = seed++;
    auto checker = engine::make_motion_checker(f.scene, f.g, o);
    state.ResumeTiming();
    auto t0 = std::chrono::steady_clock::now();
    auto v = checker->check(f.g, s, a);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    wrong += v.status != expect;
    benchmark::DoNotOptimize(v);
  }
  state.counters["wrong_verdicts"] = static_cast<double>(wrong);
  percentiles(state, ms);
}

void BM_BaseFeasible(benchmark::State& state) {
  auto& f = fixture();
  engine::State s = f.g.initial_state();
  s.reset(f.atom("closed", {"Door1"}));
  run_queries(state, s, f.action("GoTo", {"Microwave"}), engine::MotionStatus::Feasible);
}

void BM_ArmFeasible(benchmark::State& state) {
  auto& f = fixture();
  engine::State s = f.g.initial_state();
  s.set(f.atom("near", {"Table"}));
  run_queries(state, s, f.action("Pick", {"Bread", "Table"}), engine::MotionStatus::Feasible);
}

void BM_ClosedDoorInfeasible(benchmark::State& state) {
  auto& f = fixture();
  run_queries(state, f.g.initial_state(), f.action("GoTo", {"Microwave"}), engine::MotionStatus::Infeasible);
}

// Breadth-first search over the whole reachable state space with the motion filter on every expansion: what a
// planner pays. Reports the cache hit rate of the run.
void BM_SearchWithFilter(benchmark::State& state) {
  auto& f = fixture();
  double hit_rate = 0, states = 0, planned = 0;
  for (auto _ : state) {
    auto checker = engine::make_motion_checker(f.scene, f.g, {});
    auto filter = engine::make_action_filter(*checker, f.g);
    std::unordered_set<engine::State, engine::StateHash> seen{f.g.initial_state()};
    std::deque<engine::State> open{f.g.initial_state()};
    while (!open.empty()) {
      engine::State s = std::move(open.front());
      open.pop_front();
      for (engine::ActionId a : f.g.applicable_actions(s)) {
        if (!filter(s, a)) continue;
        engine::State t = f.g.successor(s, a);
        if (seen.insert(t).second) open.push_back(std::move(t));
      }
    }
    auto st = checker->stats();
    hit_rate = st.hit_rate();
    planned = static_cast<double>(st.queries - st.cache_hits);
    states = static_cast<double>(seen.size());
  }
  state.counters["states"] = states;
  state.counters["motion_queries_planned"] = planned;
  state.counters["cache_hit_rate"] = hit_rate;
}

BENCHMARK(BM_BaseFeasible)->Unit(benchmark::kMillisecond)->Iterations(200);
BENCHMARK(BM_ArmFeasible)->Unit(benchmark::kMillisecond)->Iterations(200);
BENCHMARK(BM_ClosedDoorInfeasible)->Unit(benchmark::kMillisecond)->Iterations(50);
BENCHMARK(BM_SearchWithFilter)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
