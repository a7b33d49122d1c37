// Planner entry points and the names of algorithms, statuses and reasons; the searches are in astar.cpp and
// greedy.cpp.
#include "t2r/engine/search/search.hpp"

#include <cctype>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "t2r/domain/names.hpp"

namespace t2r::engine::search {

SearchResult plan_from(const GroundedTask& task, const State& start, const SearchOptions& options) {
  auto h = make_heuristic(options.heuristic, task);
  switch (options.algorithm) {
    case SearchAlgorithm::AStar: return astar(task, start, *h, options);
    case SearchAlgorithm::GBFS: {
      std::vector<std::unique_ptr<Heuristic>> more;
      std::vector<Heuristic*> all{h.get()};
      for (HeuristicKind k : options.more_heuristics) {
        more.push_back(make_heuristic(k, task));
        all.push_back(more.back().get());
      }
      return gbfs(task, start, all, options);
    }
    case SearchAlgorithm::WeightedAStar: return weighted_astar(task, start, *h, options);
  }
  return {};
}

SearchResult find_plan(const GroundedTask& task, const SearchOptions& options) {
  return plan_from(task, task.initial_state(), options);
}

std::string SearchResult::message(const SearchOptions& options) const {
  switch (status) {
    case SearchStatus::Solved: return "solution found";
    case SearchStatus::Unsolvable: return fmt::format("task is unsolvable (proved: {})", to_string(reason));
    case SearchStatus::TimeLimit:
      return fmt::format("no plan found within the time limit of {}s", options.time_limit_seconds);
    case SearchStatus::NodeLimit:
      return fmt::format("no plan found within the node limit of {} expansions", options.node_limit);
    case SearchStatus::MemoryLimit:
      return fmt::format("no plan found within the memory limit of {} MB", options.memory_limit_mb);
  }
  return "?";
}

std::optional<SearchAlgorithm> parse_search_algorithm(std::string_view name) {
  const std::string n = domain::to_lower(name);
  if (n == "astar" || n == "a*") return SearchAlgorithm::AStar;
  if (n == "gbfs" || n == "greedy") return SearchAlgorithm::GBFS;
  if (n == "wastar" || n == "wa*" || n == "weighted-astar") return SearchAlgorithm::WeightedAStar;
  return std::nullopt;
}

std::string_view to_string(SearchAlgorithm algorithm) {
  switch (algorithm) {
    case SearchAlgorithm::AStar: return "astar";
    case SearchAlgorithm::GBFS: return "gbfs";
    case SearchAlgorithm::WeightedAStar: return "wastar";
  }
  return "?";
}

const std::vector<std::string>& search_algorithm_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (SearchAlgorithm a : {SearchAlgorithm::AStar, SearchAlgorithm::GBFS, SearchAlgorithm::WeightedAStar})
      out.emplace_back(to_string(a));
    return out;
  }();
  return names;
}

std::string_view to_string(SearchStatus status) {
  switch (status) {
    case SearchStatus::Solved: return "solved";
    case SearchStatus::Unsolvable: return "unsolvable";
    case SearchStatus::TimeLimit: return "time-limit";
    case SearchStatus::NodeLimit: return "node-limit";
    case SearchStatus::MemoryLimit: return "memory-limit";
  }
  return "?";
}

std::string_view to_string(UnsolvableReason reason) {
  switch (reason) {
    case UnsolvableReason::None: return "none";
    case UnsolvableReason::GoalRelaxedUnreachable: return "goal relaxed-unreachable";
    case UnsolvableReason::SearchSpaceExhausted: return "search space exhausted";
  }
  return "?";
}

Cost plan_cost(const GroundedTask& task, const std::vector<ActionId>& plan) {
  Cost c = 0;
  for (ActionId a : plan) c += task.action(a).cost;
  return c;
}

bool is_unit_cost(const GroundedTask& task) {
  for (const auto& a : task.actions()) {
    if (a.cost != 1) return false;
  }
  return true;
}

std::size_t peak_memory_kb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return static_cast<std::size_t>(std::stoull(line.substr(6)));
  }
  return 0;
}

}  // namespace t2r::engine::search
