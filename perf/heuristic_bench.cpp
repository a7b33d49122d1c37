// Heuristic benchmark: microseconds per evaluation of each heuristic on states of the shipped PDDL families, as a
// Markdown table. The states are a fixed random walk from the initial state (seeded, so every run and every build
// evaluates the same states); each round evaluates all of them once, and the table gives the median round.
//
//   build/perf/heuristic_bench [--rounds 7] [--states 200] [--filter SUBSTRING]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "t2r/engine/grounding.hpp"
#include "t2r/engine/search/heuristic.hpp"
#include "t2r/translators/load.hpp"

namespace {

namespace se = t2r::engine::search;

volatile se::Cost g_sink = 0;  // keeps the evaluations from being optimized away

struct Walk {
  std::vector<t2r::engine::State> states;
  std::vector<t2r::engine::ActionId> actions;  // actions[i] leads from states[i] to states[i + 1]
};

Walk random_walk(const t2r::engine::GroundedTask& g, std::size_t n) {
  std::mt19937 rng(20261217);
  Walk w;
  w.states.push_back(g.initial_state());
  while (w.states.size() < n) {
    auto ops = g.applicable_actions(w.states.back());
    if (ops.empty()) break;
    w.actions.push_back(ops[rng() % ops.size()]);
    w.states.push_back(g.successor(w.states.back(), w.actions.back()));
  }
  return w;
}

// Median microseconds per evaluation over `rounds` rounds of `one_round` (which evaluates `n` states).
template <class F>
double median_us(int rounds, std::size_t n, F&& one_round) {
  std::vector<double> us;
  for (int r = 0; r < rounds; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    one_round(r);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    us.push_back(sec * 1e6 / static_cast<double>(n));
  }
  std::sort(us.begin(), us.end());
  return us[us.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int rounds = 7;
  std::size_t states = 200;
  std::string filter;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--rounds")) rounds = std::max(1, std::atoi(argv[i + 1]));
    if (!std::strcmp(argv[i], "--states")) states = static_cast<std::size_t>(std::max(1, std::atoi(argv[i + 1])));
    if (!std::strcmp(argv[i], "--filter")) filter = argv[i + 1];
  }
  const std::vector<std::pair<const char*, const char*>> tasks = {
      {"gripper", "gripper-n100"},
      {"blocksworld", "random-n014"},
      {"blocksworld", "random-n100"},
      {"logistics", "p08-logistics-c5-s3-a2-p10"},
      {"logistics", "p10-logistics-c12-s5-a4-p80"},
      {"logistics", "p11-logistics-c20-s5-a6-p200"},
      {"kitchen", "chill-n100"},
  };
  std::printf(
      "| instance | action effects | heuristic | µs per evaluation (median of %d rounds) |\n|---|---|---|---|\n",
      rounds);
  for (const auto& [family, problem] : tasks) {
    const std::string name = std::string(family) + "/" + problem;
    if (!filter.empty() && name.find(filter) == std::string::npos) continue;
    const std::string dir = std::string(T2R_SOURCE_DIR) + "/tasks/pddl/" + family + "/";
    auto loaded = t2r::translators::load_problem(dir + "domain.pddl", dir + problem + ".pddl");
    if (!loaded) continue;
    auto g = t2r::engine::ground(loaded->task);
    if (!g) continue;
    const Walk walk = random_walk(g.value(), states);
    std::size_t effects = 0;
    for (const auto& a : g->actions()) effects += 1 + a.conditional.size();
    for (se::HeuristicKind k :
         {se::HeuristicKind::HMax, se::HeuristicKind::LmCut, se::HeuristicKind::FF, se::HeuristicKind::LmCount}) {
      // LM-cut takes tens of milliseconds per state beyond a few thousand effects (it is meant for A* on small and
      // medium tasks); it would dominate the run.
      if (k == se::HeuristicKind::LmCut && effects > 5000) continue;
      auto h = se::make_heuristic(k, g.value());
      std::vector<t2r::engine::ActionId> preferred;
      h->evaluate(walk.states.front(), &preferred);  // the landmark count builds its graph on the first state
      const double us = median_us(rounds, walk.states.size(), [&](int) {
        for (const auto& s : walk.states) g_sink = g_sink + h->evaluate(s, &preferred);
      });
      std::printf("| %s | %zu | %s | %.1f |\n", name.c_str(), effects, std::string(se::to_string(k)).c_str(), us);
      std::fflush(stdout);
      if (!h->incremental()) continue;
      // As A* calls it: each state of the walk evaluated as the successor of the one before, whose landmarks were
      // kept when it was evaluated (keys differ between rounds, so every round starts with one fresh evaluation).
      const auto n = static_cast<std::uint32_t>(walk.states.size());
      const double inc = median_us(rounds, n - 1, [&](int r) {
        const std::uint32_t base = static_cast<std::uint32_t>(r) * n;
        for (std::uint32_t i = 1; i < n; ++i) {
          h->begin_successors(walk.states[i - 1], base + i - 1);
          g_sink = g_sink + h->evaluate_successor(walk.states[i], walk.actions[i - 1], base + i);
        }
      });
      std::printf("| %s | %zu | %s (incremental) | %.1f |\n", name.c_str(), effects,
                  std::string(se::to_string(k)).c_str(), inc);
      std::fflush(stdout);
    }
  }
  return 0;
}
