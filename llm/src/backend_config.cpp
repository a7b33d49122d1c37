#include "t2r/llm/backend_config.hpp"
#include "t2r/llm/mistakes_backend.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "endpoint_common.hpp"
#include "t2r/llm/cache.hpp"
#include "t2r/llm/error_codes.hpp"
#include "t2r/llm/ollama_backend.hpp"

namespace t2r::llm {

namespace {

std::optional<double> to_double(const std::string& s) {
  double v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);  // locale-independent, unlike stod
  if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<std::int64_t> to_int(const std::string& s) {
  std::int64_t v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<BackendKind> kind_from(const std::string& s) {
  if (s == "oracle") return BackendKind::Oracle;
  if (s == "openai") return BackendKind::OpenAi;
  if (s == "ollama") return BackendKind::Ollama;
  if (s == "replay") return BackendKind::Replay;
  return std::nullopt;
}

bool is_loopback_or_https(const std::string& url) {
  if (url.rfind("https://", 0) == 0) return true;
  auto scheme = url.find("://");
  std::string host = url.substr(scheme == std::string::npos ? 0 : scheme + 3);
  if (!host.empty() && host.front() == '[')
    host = host.substr(0, host.find(']') + 1);
  else
    host = host.substr(0, host.find_first_of("/:"));
  return host == "localhost" || host == "[::1]" || host.rfind("127.", 0) == 0;
}

}  // namespace

std::string_view to_string(BackendKind k) {
  switch (k) {
    case BackendKind::Oracle: return "oracle";
    case BackendKind::OpenAi: return "openai";
    case BackendKind::Ollama: return "ollama";
    case BackendKind::Replay: return "replay";
  }
  return "unknown";
}

std::optional<std::string> BackendConfig::getenv(const std::string& name) const {
  if (env) return env(name);
  const char* v = std::getenv(name.c_str());
  if (!v) return std::nullopt;
  return std::string(v);
}

ChatDefaults BackendConfig::defaults() const {
  ChatDefaults d;
  d.model = model;
  d.temperature = temperature.value_or(0.0);
  d.top_p = top_p.value_or(1.0);
  d.seed = seed;
  d.max_tokens = max_tokens;
  return d;
}

namespace {

// The LLM flags that take a value; the command's own flags are left to it.
const std::vector<std::string>& value_flags() {
  static const std::vector<std::string> flags = {
      "--llm",  "--base-url",        "--model",       "--api-key-env",     "--temperature", "--top-p",
      "--seed", "--max-tokens",      "--timeout",     "--connect-timeout", "--retries",     "--cache",
      "--rpm",  "--max-concurrency", "--token-field", "--replay-of",       "--mistakes"};
  return flags;
}

// Reads the values of the LLM flags into a BackendConfig, collecting every bad value as an E713 diagnostic.
class FlagValues {
 public:
  FlagValues(BackendConfig& c, domain::Diagnostics& ds) : m_c(c), m_ds(ds) {}

  // The flags whose value may also come from the environment, kept until `resolve_environment`.
  std::optional<std::string> llm, base_url, model, cache;

  void set(const std::string& flag, const std::string& value) {
    if (flag == "--llm")
      llm = value;
    else if (flag == "--base-url")
      base_url = value;
    else if (flag == "--model")
      model = value;
    else if (flag == "--cache")
      cache = value;
    else if (flag == "--api-key-env")
      api_key_env(value);
    else if (flag == "--token-field")
      token_field(value);
    else if (flag == "--replay-of")
      replay_of(value);
    else if (flag == "--mistakes")
      m_c.mistakes = value;
    else
      number(flag, value);
  }

  // --llm, --base-url, --model and --cache, else T2R_LLM, T2R_LLM_BASE_URL, T2R_LLM_MODEL and T2R_LLM_CACHE.
  void resolve_environment() {
    std::string kind_text = from_env(llm, "T2R_LLM");
    if (!kind_text.empty()) {
      if (auto k = kind_from(kind_text)) {
        m_c.kind = *k;
      } else {
        m_ds.error(codes::bad_flag,
                   domain::unknown_choice("LLM backend", kind_text, {"openai", "ollama", "replay", "oracle"}) +
                       (llm ? "" : " (from T2R_LLM)"));
      }
    }
    m_c.base_url = from_env(base_url, "T2R_LLM_BASE_URL");
    m_c.model = from_env(model, "T2R_LLM_MODEL");
    m_c.cache_dir = from_env(cache, "T2R_LLM_CACHE");
    if (!m_c.base_url.empty() && m_c.base_url.rfind("http://", 0) != 0 && m_c.base_url.rfind("https://", 0) != 0)
      bad("--base-url", m_c.base_url, "a URL starting with http:// or https://");
  }

 private:
  void bad(const std::string& flag, const std::string& value, const std::string& expected) {
    m_ds.error(codes::bad_flag, fmt::format("invalid value '{}' for {}: expected {}", value, flag, expected));
  }

  // "expected a, b or c", and the nearest choice when there is one.
  void bad_choice(const std::string& flag, const std::string& value, const std::vector<std::string>& choices) {
    const std::string expected = domain::spoken_list(choices, " or ");
    const std::string hint = domain::did_you_mean(domain::suggest(value, choices));
    bad(flag, value, hint.empty() ? expected : expected + "; " + hint);
  }

  std::optional<double> number_in(const std::string& flag, const std::string& value, double lo, double hi,
                                  bool lo_open) {
    auto v = to_double(value);
    if (!v || *v > hi || *v < lo || (lo_open && *v == lo)) {
      bad(flag, value,
          fmt::format("a number {} {} and <= {}", lo_open ? ">" : ">=", detail::number_text(lo),
                      detail::number_text(hi)));
      return std::nullopt;
    }
    return v;
  }

  std::optional<std::int64_t> int_in(const std::string& flag, const std::string& value, std::int64_t lo,
                                     std::int64_t hi) {
    auto v = to_int(value);
    if (!v || *v < lo || *v > hi) {
      bad(flag, value, fmt::format("an integer from {} to {}", lo, hi));
      return std::nullopt;
    }
    return v;
  }

  void api_key_env(const std::string& value) {
    if (value.empty() || value.find_first_of("= ") != std::string::npos)
      bad("--api-key-env", value, "the name of an environment variable (not the key itself)");
    m_c.api_key_env = value;
    m_c.api_key_env_given = true;
  }

  void token_field(const std::string& value) {
    if (value == "auto")
      m_c.token_field = TokenField::Auto;
    else if (value == "max_completion_tokens")
      m_c.token_field = TokenField::MaxCompletionTokens;
    else if (value == "max_tokens")
      m_c.token_field = TokenField::MaxTokens;
    else
      bad_choice("--token-field", value, {"auto", "max_completion_tokens", "max_tokens"});
  }

  void replay_of(const std::string& value) {
    if (value != "openai" && value != "ollama") bad_choice("--replay-of", value, {"openai", "ollama"});
    m_c.replay_of = value;
  }

  // The flags with a numeric value, each with its range.
  void number(const std::string& flag, const std::string& value) {
    if (flag == "--temperature") {
      m_c.temperature = number_in(flag, value, 0.0, 2.0, false);
    } else if (flag == "--top-p") {
      m_c.top_p = number_in(flag, value, 0.0, 1.0, true);
    } else if (flag == "--seed") {
      m_c.seed = int_in(flag, value, INT64_MIN, INT64_MAX);
    } else if (flag == "--max-tokens") {
      if (auto v = int_in(flag, value, 1, 1000000)) m_c.max_tokens = static_cast<int>(*v);
    } else if (flag == "--timeout") {
      if (auto v = number_in(flag, value, 0.0, 86400.0, true)) m_c.timeout_s = *v;
    } else if (flag == "--connect-timeout") {
      if (auto v = number_in(flag, value, 0.0, 3600.0, true)) m_c.connect_timeout_s = *v;
    } else if (flag == "--retries") {
      if (auto v = int_in(flag, value, 0, 10)) m_c.retries = static_cast<int>(*v);
    } else if (flag == "--rpm") {
      if (auto v = number_in(flag, value, 0.0, 1e6, false)) m_c.limits.requests_per_minute = *v;
    } else if (flag == "--max-concurrency") {
      if (auto v = int_in(flag, value, 0, 4096)) m_c.limits.max_concurrency = static_cast<int>(*v);
    }
  }

  std::string from_env(const std::optional<std::string>& flag_value, const char* var) const {
    if (flag_value) return *flag_value;
    auto v = m_c.getenv(var);
    return v ? *v : std::string();
  }

  BackendConfig& m_c;
  domain::Diagnostics& m_ds;
};

}  // namespace

domain::Expected<BackendConfig> parse_backend_flags(std::vector<std::string>& args, BackendConfig::Env env) {
  BackendConfig c;
  c.env = env;
  domain::Diagnostics ds;
  FlagValues values(c, ds);
  std::vector<std::string> rest;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string flag = args[i];
    std::string value;
    auto eq = flag.find('=');
    bool inline_value = flag.rfind("--", 0) == 0 && eq != std::string::npos;
    if (inline_value) {
      value = flag.substr(eq + 1);
      flag = flag.substr(0, eq);
    }
    if (std::find(value_flags().begin(), value_flags().end(), flag) == value_flags().end()) {
      rest.push_back(args[i]);
      continue;
    }
    if (!inline_value) {
      if (i + 1 >= args.size()) {
        ds.error(codes::bad_flag, fmt::format("{} needs a value", flag));
        continue;
      }
      value = args[++i];
    }
    values.set(flag, value);
  }
  values.resolve_environment();
  if (!c.mistakes.empty() && c.kind != BackendKind::Oracle)
    ds.error(codes::bad_flag,
             "--mistakes models the mistakes of a model over the oracle's answers: use it with --llm oracle");
  if (ds.has_errors()) return ds;
  args = std::move(rest);
  return c;
}

std::string backend_flags_help() {
  return "LLM options (environment variables in brackets):\n"
         "  --llm B               openai | ollama | replay | oracle [T2R_LLM] (default oracle)\n"
         "  --base-url URL        server base URL [T2R_LLM_BASE_URL] (openai: https://api.openai.com/v1,\n"
         "                        ollama: http://localhost:11434)\n"
         "  --model M             model name [T2R_LLM_MODEL]\n"
         "  --api-key-env NAME    variable holding the API key (default OPENAI_API_KEY)\n"
         "  --temperature T       sampling temperature, always sent (default 0)\n"
         "  --top-p P             nucleus sampling, always sent (default 1)\n"
         "  --seed N              sampling seed (best effort on every server)\n"
         "  --max-tokens N        reply token limit\n"
         "  --token-field F       auto | max_completion_tokens | max_tokens (default auto)\n"
         "  --timeout S           time per HTTP attempt in seconds (default 600; a retry gets it again)\n"
         "  --connect-timeout S   connect time in seconds (default 5)\n"
         "  --retries N           retries on connection errors, timeouts, 408, 409, 429, 5xx (default 2)\n"
         "  --cache DIR           record replies in DIR and answer repeats from it [T2R_LLM_CACHE]\n"
         "  --replay-of B         with --llm replay: the recorded backend (openai | ollama)\n"
         "  --rpm N               at most N requests per minute (default unlimited)\n"
         "  --max-concurrency N   at most N requests at once (default unlimited)\n"
         "  --mistakes PROFILE    with --llm oracle: make a model's mistakes at the profile's rates, seeded with\n"
         "                        --seed (mild, harsh: tasks/mistakes/; or a profile file)\n";
}

domain::Expected<EndpointOptions> endpoint_options(const BackendConfig& config) {
  domain::Diagnostics ds;
  bool ollama = config.kind == BackendKind::Ollama;
  EndpointOptions e;
  e.base_url = detail::normalise_base(config.base_url.empty()
                                          ? std::string(ollama ? default_ollama_base_url : default_openai_base_url)
                                          : config.base_url);
  e.api_key_env = config.api_key_env;
  if (!ollama || config.api_key_env_given) {
    if (auto key = config.getenv(config.api_key_env)) e.api_key = *key;
  }
  e.connect_timeout = std::chrono::milliseconds(static_cast<long long>(std::llround(config.connect_timeout_s * 1000)));
  e.timeout = std::chrono::milliseconds(static_cast<long long>(std::llround(config.timeout_s * 1000)));
  e.retry.max_retries = config.retries;
  e.limiter = config.limiter;
  if (!e.limiter && (config.limits.requests_per_minute > 0 || config.limits.max_concurrency > 0))
    e.limiter = std::make_shared<RateLimiter>(config.limits);
  if (!e.api_key.empty() && !is_loopback_or_https(e.base_url))
    ds.warning(codes::key_over_http, fmt::format("the API key from {} is sent unencrypted to {} (plain http)",
                                                 config.api_key_env, e.base_url));
  return domain::Expected<EndpointOptions>(std::move(e), std::move(ds));
}

domain::Expected<std::shared_ptr<LlmBackend>> make_backend(const BackendConfig& config, OracleFactory oracle) {
  domain::Diagnostics ds;
  std::shared_ptr<LlmBackend> backend;

  auto endpoint = [&] {
    auto e = endpoint_options(config);
    ds.append(e.diagnostics());
    return *e;
  };
  auto need_model = [&] {
    if (!config.model.empty()) return true;
    ds.error(codes::config_error,
             fmt::format("--llm {} needs a model: pass --model or set T2R_LLM_MODEL", to_string(config.kind)));
    return false;
  };

  switch (config.kind) {
    case BackendKind::Oracle: {
      if (!oracle) {
        ds.error(codes::config_error,
                 "the oracle backend is not available in this program; use --llm openai, ollama or replay");
        return ds;
      }
      auto made = oracle(config);
      if (!made) return made;
      backend = *made;
      break;
    }
    case BackendKind::OpenAi:
      if (!need_model()) return ds;
      backend = std::make_shared<OpenAiBackend>(endpoint(), config.defaults(), config.token_field);
      break;
    case BackendKind::Ollama:
      if (!need_model()) return ds;
      backend = std::make_shared<OllamaBackend>(endpoint(), config.defaults());
      break;
    case BackendKind::Replay: {
      if (config.cache_dir.empty()) {
        ds.error(codes::config_error, "--llm replay needs the recording: pass --cache DIR or set T2R_LLM_CACHE");
        return ds;
      }
      ReplyCache cache(config.cache_dir);
      auto chosen = choose_profile(cache, config.replay_of, config.base_url, config.model);
      if (!chosen) return chosen.diagnostics();
      RecordingProfile profile = *chosen;
      // Explicit sampling flags override what was recorded (and then only match replies recorded with them).
      if (config.temperature) profile.defaults.temperature = *config.temperature;
      if (config.top_p) profile.defaults.top_p = *config.top_p;
      if (config.seed) profile.defaults.seed = config.seed;
      if (config.max_tokens) profile.defaults.max_tokens = config.max_tokens;
      return domain::Expected<std::shared_ptr<LlmBackend>>(CachingBackend::replay(config.cache_dir, profile), ds);
    }
  }
  if (!config.cache_dir.empty())
    backend = std::make_shared<CachingBackend>(backend, config.cache_dir, CacheMode::ReadWrite);
  if (!config.mistakes.empty()) {
    // Over the cache: it keeps the oracle's own answers, the mistakes are made again from the seed.
    auto profile = load_mistakes_profile(config.mistakes);
    if (!profile) return profile.diagnostics();
    backend = std::make_shared<MistakesBackend>(backend, *profile, static_cast<std::uint64_t>(config.seed.value_or(1)));
  }
  return domain::Expected<std::shared_ptr<LlmBackend>>(backend, ds);
}

}  // namespace t2r::llm
