// What `t2r bench`, `t2r run` and `t2r learn` share: finding a suite by name, the flags of a method's episode
// (seed, learned model, motion), and the LLM backend the chosen methods need.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "t2r/bench/methods.hpp"
#include "t2r/bench/suite.hpp"
#include "t2r/llm/backend_config.hpp"
#include "t2r/tools/command.hpp"
#include "t2r/tools/flags.hpp"

namespace t2r::tools {

// `--no-motion`, `--motion-budget-ms N`.
const FlagSpec& motion_run_flag_spec();
bool read_motion_run_flags(const Args& args, const ParsedFlags& f, bench::MotionSettings& out);

// `--no-motion`, `--motion-budget-ms N`, `--learned-model FILE`, `--seed N`, `--repair-rounds N`,
// `--allow-undeclared`.
const FlagSpec& episode_flag_spec();
struct EpisodeFlags {
  bench::MotionSettings motion;
  std::string learned_model;
  std::uint64_t seed = 1;
  std::size_t repair_rounds = 2;  // LLM methods: rounds a rejected plan goes back to the model (0: none, as the paper)
  bool require_declared = true;   // LLM methods: E403 rejects an undeclared operation; `--allow-undeclared`: false
};
bool read_episode_flags(const Args& args, const ParsedFlags& f, EpisodeFlags& out);

// The suite named by `--suite` (a name such as alfred20, or a file), loaded; prints why not and returns nullopt.
std::optional<bench::Suite> load_suite_flag(const Args& args, const std::string& name_or_path);

// Splits off the LLM flags (llm/backend_config.hpp) and parses the rest with `spec`. Prints why not and returns false.
bool parse_with_llm_flags(const Args& args, const FlagSpec& spec, llm::BackendConfig& config, Args& own,
                          ParsedFlags& f);

// The backend when one of `methods` needs it, else null. Prints why not and returns false. `known_tasks` (domain path,
// task path) are the run's tasks, which the oracle knows besides the shipped ones.
bool make_backend_for(const std::vector<const bench::MethodInfo*>& methods, llm::BackendConfig config,
                      const std::vector<std::pair<std::string, std::string>>& known_tasks,
                      std::shared_ptr<llm::LlmBackend>& out);

// "t2r bench --suite ..." as typed, for reports.
std::string command_line(const Args& args);

}  // namespace t2r::tools
