// Planner benchmark: per instance and configuration, plan cost, expansions, expansions per CPU second, search time and
// peak memory, as a Markdown table (medians over repetitions; the machine is shared, so CPU time is the rate's base).
//
//   build/perf/planner_bench [--repetitions 5] [--time-limit 10] [--filter SUBSTRING]
//
// Configurations ending in -sym search with object symmetries (SearchOptions::symmetry); gbfs-ff-lmcount alternates
// h_FF and the landmark count (LAMA's pair).
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "t2r/engine/grounding.hpp"
#include "t2r/engine/search/search.hpp"
#include "t2r/translators/load.hpp"
#include "t2r_test/models.hpp"

namespace {

namespace se = t2r::engine::search;
namespace fs = std::filesystem;

struct Config {
  const char* name;
  se::SearchAlgorithm alg;
  se::HeuristicKind h;
  bool symmetry = false;
  std::vector<se::HeuristicKind> more = {};  // GBFS: heuristics alternated with h
};

struct Instance {
  std::string name;
  t2r::domain::TaskPtr task;
  std::vector<Config> configs;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

std::vector<Instance> instances(const std::string& filter) {
  const std::vector<Config> optimal = {{"astar-blind", se::SearchAlgorithm::AStar, se::HeuristicKind::Blind},
                                       {"astar-hmax", se::SearchAlgorithm::AStar, se::HeuristicKind::HMax},
                                       {"astar-lmcut", se::SearchAlgorithm::AStar, se::HeuristicKind::LmCut},
                                       {"astar-blind-sym", se::SearchAlgorithm::AStar, se::HeuristicKind::Blind, true},
                                       {"astar-lmcut-sym", se::SearchAlgorithm::AStar, se::HeuristicKind::LmCut, true},
                                       {"gbfs-ff", se::SearchAlgorithm::GBFS, se::HeuristicKind::FF}};
  const std::vector<Config> large = {
      {"gbfs-ff", se::SearchAlgorithm::GBFS, se::HeuristicKind::FF},
      {"gbfs-ff-lmcount", se::SearchAlgorithm::GBFS, se::HeuristicKind::FF, false, {se::HeuristicKind::LmCount}}};
  std::vector<Instance> out;
  for (std::size_t n : {8, 10, 12}) {
    out.push_back({fmt::format("gripper-code-n{}", n),
                   t2r_test::gripper_task(n),
                   {{"astar-blind", se::SearchAlgorithm::AStar, se::HeuristicKind::Blind}}});
  }
  const fs::path root = fs::path(T2R_SOURCE_DIR) / "tasks" / "pddl";
  for (const char* family : {"gripper", "blocksworld", "logistics", "kitchen", "kitchen_clean"}) {
    const fs::path dir = root / family;
    if (!fs::exists(dir / "domain.pddl")) continue;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.path().extension() == ".pddl" && e.path().filename() != "domain.pddl") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& p : files) {
      const std::string name = std::string(family) + "/" + p.stem().string();
      if (!filter.empty() && name.find(filter) == std::string::npos) continue;
      auto loaded = t2r::translators::load_problem((dir / "domain.pddl").string(), p.string());
      if (!loaded) {
        std::fprintf(stderr, "%s: %s\n", name.c_str(), t2r::domain::render(loaded.diagnostics()).c_str());
        continue;
      }
      // Small instances get every configuration; those with more than 40 objects only the satisficing one.
      out.push_back({name, loaded->task, loaded->task->objects().size() > 40 ? large : optimal});
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int reps = 3;
  double time_limit = 10;
  std::string filter;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--repetitions")) reps = std::max(1, std::atoi(argv[i + 1]));
    if (!std::strcmp(argv[i], "--time-limit")) time_limit = std::atof(argv[i + 1]);
    if (!std::strcmp(argv[i], "--filter")) filter = argv[i + 1];
  }
  std::printf(
      "| instance | configuration | status | cost | expanded | expansions/s (CPU) | search time (CPU, s) | "
      "search time (wall, s) | peak memory (KB) |\n|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& inst : instances(filter)) {
    auto g = t2r::engine::ground(inst.task);
    if (!g) continue;
    for (const auto& c : inst.configs) {
      se::SearchOptions o;
      o.algorithm = c.alg;
      o.heuristic = c.h;
      o.symmetry = c.symmetry;
      o.more_heuristics = c.more;
      o.time_limit_seconds = time_limit;
      std::vector<double> cpu, wall;
      se::SearchResult r;
      for (int k = 0; k < reps; ++k) {
        const std::clock_t c0 = std::clock();
        r = se::find_plan(g.value(), o);
        cpu.push_back(static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
        wall.push_back(r.statistics.search_seconds);
        if (!r.solved()) break;  // a limit: do not repeat it
      }
      const double cpu_med = median(cpu);
      std::printf("| %s | %s | %s | %s | %llu | %.0f | %.4f | %.4f | %zu |\n", inst.name.c_str(), c.name,
                  std::string(se::to_string(r.status)).c_str(), r.solved() ? std::to_string(r.cost).c_str() : "-",
                  static_cast<unsigned long long>(r.statistics.expanded),
                  cpu_med > 0 ? static_cast<double>(r.statistics.expanded) / cpu_med : 0.0, cpu_med, median(wall),
                  r.statistics.peak_memory_kb);
      std::fflush(stdout);
    }
  }
  return 0;
}
