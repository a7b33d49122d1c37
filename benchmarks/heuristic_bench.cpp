// Heuristic benchmark: microseconds per evaluation of each heuristic on states of the shipped PDDL families, as a
// Markdown table. The states are a fixed random walk from the initial state (seeded, so every run and every build
// evaluates the same states); each round evaluates all of them once, and the table gives the median round.
//
//   build/benchmarks/heuristic_bench [--rounds 7] [--states 200] [--filter SUBSTRING]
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

std::vector<t2r::engine::State> random_walk(const t2r::engine::GroundedTask& g, std::size_t n) {
  std::mt19937 rng(20261217);
  std::vector<t2r::engine::State> out{g.initial_state()};
  while (out.size() < n) {
    auto ops = g.applicable_actions(out.back());
    if (ops.empty()) break;
    out.push_back(g.successor(out.back(), ops[rng() % ops.size()]));
  }
  return out;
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
  std::printf("| instance | action effects | heuristic | µs per evaluation (median of %d rounds) |\n|---|---|---|---|\n",
              rounds);
  for (const auto& [family, problem] : tasks) {
    const std::string name = std::string(family) + "/" + problem;
    if (!filter.empty() && name.find(filter) == std::string::npos) continue;
    const std::string dir = std::string(T2R_SOURCE_DIR) + "/tasks/pddl/" + family + "/";
    auto loaded = t2r::translators::load_problem(dir + "domain.pddl", dir + problem + ".pddl");
    if (!loaded) continue;
    auto g = t2r::engine::ground(loaded->task);
    if (!g) continue;
    const auto walk = random_walk(g.value(), states);
    std::size_t effects = 0;
    for (const auto& a : g->actions()) effects += 1 + a.conditional.size();
    for (se::HeuristicKind k :
         {se::HeuristicKind::HMax, se::HeuristicKind::LmCut, se::HeuristicKind::FF, se::HeuristicKind::LmCount}) {
      // LM-cut takes tens of milliseconds per state beyond a few thousand effects (it is meant for A* on small and
      // medium tasks); it would dominate the run.
      if (k == se::HeuristicKind::LmCut && effects > 5000) continue;
      auto h = se::make_heuristic(k, g.value());
      std::vector<t2r::engine::ActionId> preferred;
      h->evaluate(walk.front(), &preferred);  // the landmark count builds its graph on the first state
      std::vector<double> us;
      for (int r = 0; r < rounds; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        for (const auto& s : walk) g_sink = g_sink + h->evaluate(s, &preferred);
        const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        us.push_back(sec * 1e6 / static_cast<double>(walk.size()));
      }
      std::sort(us.begin(), us.end());
      std::printf("| %s | %zu | %s | %.1f |\n", name.c_str(), effects, std::string(se::to_string(k)).c_str(),
                  us[us.size() / 2]);
      std::fflush(stdout);
    }
  }
  return 0;
}
