// BackendConfig: the LLM flags and environment variables every LLM-using command shares, and make_backend.
//
// Overview: a subcommand lets parse_backend_flags take the LLM flags out of its argument list, then makes the backend:
//
//   std::vector<std::string> args = ...;               // e.g. {"--llm", "openai", "--model", "m", "task.t2r"}
//   auto config = t2r::llm::parse_backend_flags(args);  // args is now {"task.t2r"}
//   if (!config) { std::cerr << render(config.diagnostics()); return exit_usage; }
//   auto backend = t2r::llm::make_backend(*config, t2r::llm::make_oracle_backend);
//   if (!backend) { std::cerr << render(backend.diagnostics()); return exit_usage; }
//
// Flags (env): --llm openai|ollama|replay|oracle (T2R_LLM, default oracle), --base-url (T2R_LLM_BASE_URL), --model
// (T2R_LLM_MODEL), --api-key-env NAME (default OPENAI_API_KEY), --temperature, --top-p, --seed, --max-tokens,
// --token-field auto|max_completion_tokens|max_tokens, --timeout S, --connect-timeout S, --retries N,
// --cache DIR (T2R_LLM_CACHE), --replay-of openai|ollama, --rpm N, --max-concurrency N. docs/llm.md explains them.
//
// The oracle backend lives with the planners, above this client layer: a program that offers `--llm oracle` passes
// its maker (oracle_backend.hpp: make_oracle_backend) to make_backend.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/llm/backend.hpp"
#include "t2r/llm/openai_backend.hpp"
#include "t2r/llm/rate_limit.hpp"

namespace t2r::llm {

enum class BackendKind { Oracle, OpenAi, Ollama, Replay };
std::string_view to_string(BackendKind k);

inline constexpr const char* default_openai_base_url = "https://api.openai.com/v1";
inline constexpr const char* default_ollama_base_url = "http://localhost:11434";

struct BackendConfig {
  using Env = std::function<std::optional<std::string>(const std::string&)>;

  BackendKind kind = BackendKind::Oracle;
  // --llm oracle: task files the oracle knows besides the shipped ones (domain path, task path), e.g. the task of
  // `t2r run` or the variants of a user's suite.
  std::vector<std::pair<std::string, std::string>> oracle_tasks;
  // --mistakes PROFILE (with --llm oracle): the seeded model of LLM mistakes over the oracle (mistakes_backend.hpp),
  // seeded with --seed (default 1).
  std::string mistakes;
  std::string base_url;  // "" = the backend's default
  std::string model;
  std::string api_key_env = "OPENAI_API_KEY";
  bool api_key_env_given = false;     // ollama sends a key only when a variable was named explicitly
  std::optional<double> temperature;  // unset: 0
  std::optional<double> top_p;        // unset: 1
  std::optional<std::int64_t> seed;
  std::optional<int> max_tokens;
  TokenField token_field = TokenField::Auto;
  double timeout_s = 600.0;
  double connect_timeout_s = 5.0;
  int retries = 2;
  std::string cache_dir;  // "" = no cache; with --llm replay the recording to answer from
  std::string replay_of;  // "", "openai" or "ollama": which recorded endpoint a replay answers for
  RateLimits limits;
  std::shared_ptr<RateLimiter> limiter;  // shared by every backend made from this config; made from `limits` if null
  Env env;                               // where variables are read; null = the process environment

  std::optional<std::string> getenv(const std::string& name) const;
  ChatDefaults defaults() const;
};

// Removes the LLM flags (both `--flag value` and `--flag=value`) from `args`, leaving the rest in order. Environment
// variables fill what the flags leave unset. All bad values are reported (E713), not just the first.
domain::Expected<BackendConfig> parse_backend_flags(std::vector<std::string>& args, BackendConfig::Env env = nullptr);

// The help text for these flags, for a subcommand's --help.
std::string backend_flags_help();

// How an HTTP backend of this config reaches its server (base URL default, key, timeouts, retries, limiter), for
// code that needs the endpoint without a model, such as `t2r llm ping` listing models. Warns (W701) when a key
// would travel over plain http to another host.
domain::Expected<EndpointOptions> endpoint_options(const BackendConfig& config);

// How `--llm oracle` is made (make_oracle_backend); null where the program offers no oracle.
using OracleFactory = domain::Expected<std::shared_ptr<LlmBackend>> (*)(const BackendConfig&);

// The backend the config asks for, wrapped in the reply cache when --cache is given; `oracle` makes `--llm oracle`.
// E712 for an unusable configuration (no model, replay without a recording, oracle not available).
domain::Expected<std::shared_ptr<LlmBackend>> make_backend(const BackendConfig& config, OracleFactory oracle);

}  // namespace t2r::llm
