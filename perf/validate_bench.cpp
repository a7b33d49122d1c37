// Validation throughput on long generated plans, and grounding time.
//
//   build/perf/validate_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "t2r/engine/grounding.hpp"
#include "t2r/engine/validator.hpp"
#include "t2r_test/models.hpp"

namespace {

using namespace t2r::engine;

// The gripper plan that carries balls two at a time and comes back: 3n-1 steps for even n, repeated back and forth
// until `steps` actions, ending in a state that need not be the goal (the validator reports that; speed is the point).
std::vector<ActionCall> gripper_plan(const GroundedTask& g, std::size_t n, std::size_t steps) {
  const auto& d = g.domain();
  const auto& t = g.task();
  auto room_a = t.find_object("A"), room_b = t.find_object("B");
  auto left = t.find_object("Left"), right = t.find_object("Right");
  auto pick = d.find_schema("pick"), drop = d.find_schema("drop"), move = d.find_schema("move");
  std::vector<ActionCall> plan;
  auto from = room_a, to = room_b;
  while (plan.size() < steps) {
    for (std::size_t i = 0; i + 1 < n && plan.size() < steps; i += 2) {
      auto b1 = t.find_object(fmt::format("Ball{}", i + 1)), b2 = t.find_object(fmt::format("Ball{}", i + 2));
      plan.push_back({pick, {b1, from, left}});
      plan.push_back({pick, {b2, from, right}});
      plan.push_back({move, {from, to}});
      plan.push_back({drop, {b1, to, left}});
      plan.push_back({drop, {b2, to, right}});
      plan.push_back({move, {to, from}});
    }
    // The balls are now in `to` and the robot is back in `from`: go and carry them the other way.
    std::swap(from, to);
    plan.push_back({move, {to, from}});
  }
  plan.resize(steps);
  return plan;
}

void BM_ValidateGripperPlan(benchmark::State& state) {
  const auto steps = static_cast<std::size_t>(state.range(0));
  auto task = t2r_test::gripper_task(20);
  auto g = ground(task).value();
  auto plan = gripper_plan(g, 20, steps);
  std::size_t executed = 0;
  for (auto _ : state) {
    auto r = validate_plan(g, g.initial_state(), plan);
    executed += r.executed;
    benchmark::DoNotOptimize(r.verdict);
  }
  state.counters["actions_per_s"] = benchmark::Counter(static_cast<double>(executed), benchmark::Counter::kIsRate);
  state.counters["executed"] = static_cast<double>(executed) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_ValidateGripperPlan)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_GroundGripper(benchmark::State& state) {
  auto task = t2r_test::gripper_task(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    auto g = ground(task);
    benchmark::DoNotOptimize(g.ok());
  }
}
BENCHMARK(BM_GroundGripper)->Arg(20)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
