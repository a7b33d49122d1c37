#include <catch2/catch.hpp>

#include <map>

#include "t2r/llm/backend_config.hpp"
#include "t2r/llm/cache.hpp"
#include "t2r/llm/ollama_backend.hpp"
#include "t2r/llm/oracle_backend.hpp"

using namespace t2r::llm;
using Catch::Matchers::Contains;

namespace {

BackendConfig::Env env_of(std::map<std::string, std::string> vars) {
  return [vars](const std::string& name) -> std::optional<std::string> {
    auto it = vars.find(name);
    if (it == vars.end()) return std::nullopt;
    return it->second;
  };
}

}  // namespace

TEST_CASE("config: flags are taken out of the arguments, the rest stays in order") {
  std::vector<std::string> args = {"domain.t2r",
                                   "--llm",
                                   "openai",
                                   "--model=gpt-4o-mini",
                                   "--temperature",
                                   "0.7",
                                   "--top-p",
                                   "0.95",
                                   "--seed",
                                   "-3",
                                   "--max-tokens",
                                   "512",
                                   "--timeout",
                                   "30.5",
                                   "--connect-timeout=2",
                                   "--retries",
                                   "4",
                                   "task.task",
                                   "--rpm",
                                   "120",
                                   "--max-concurrency",
                                   "3",
                                   "--token-field",
                                   "max_tokens",
                                   "--verbose"};
  auto c = parse_backend_flags(args, env_of({}));
  REQUIRE(c);
  CHECK(args == std::vector<std::string>{"domain.t2r", "task.task", "--verbose"});
  CHECK(c->kind == BackendKind::OpenAi);
  CHECK(c->model == "gpt-4o-mini");
  CHECK(c->temperature == 0.7);
  CHECK(c->top_p == 0.95);
  CHECK(c->seed == -3);
  CHECK(c->max_tokens == 512);
  CHECK(c->timeout_s == 30.5);
  CHECK(c->connect_timeout_s == 2.0);
  CHECK(c->retries == 4);
  CHECK(c->limits.requests_per_minute == 120.0);
  CHECK(c->limits.max_concurrency == 3);
  CHECK(c->token_field == TokenField::MaxTokens);
  CHECK(c->api_key_env == "OPENAI_API_KEY");
  CHECK_FALSE(c->api_key_env_given);
}

TEST_CASE("config: defaults are the oracle backend, temperature 0, top_p 1, 2 retries, 600 s and 5 s") {
  std::vector<std::string> args;
  auto c = parse_backend_flags(args, env_of({}));
  REQUIRE(c);
  CHECK(c->kind == BackendKind::Oracle);
  CHECK(c->defaults().temperature == 0.0);
  CHECK(c->defaults().top_p == 1.0);
  CHECK(c->retries == 2);
  CHECK(c->timeout_s == 600.0);
  CHECK(c->connect_timeout_s == 5.0);
  CHECK(c->cache_dir.empty());
}

TEST_CASE("config: environment variables fill what the flags leave unset") {
  std::vector<std::string> args = {"--model", "from-flag"};
  auto c = parse_backend_flags(args, env_of({{"T2R_LLM", "ollama"},
                                             {"T2R_LLM_BASE_URL", "http://gpu:11434"},
                                             {"T2R_LLM_MODEL", "from-env"},
                                             {"T2R_LLM_CACHE", "/tmp/c"}}));
  REQUIRE(c);
  CHECK(c->kind == BackendKind::Ollama);
  CHECK(c->base_url == "http://gpu:11434");
  CHECK(c->model == "from-flag");
  CHECK(c->cache_dir == "/tmp/c");
}

TEST_CASE("config: every bad value is reported with E713") {
  std::vector<std::string> args = {"--llm",     "opneai", "--temperature", "warm",           "--top-p",       "0",
                                   "--retries", "99",     "--base-url",    "localhost:8000", "--token-field", "max",
                                   "--timeout"};
  auto c = parse_backend_flags(args, env_of({}));
  REQUIRE_FALSE(c);
  std::vector<std::string> messages;
  for (const auto& d : c.diagnostics()) {
    CHECK(d.code == "E713");
    messages.push_back(d.message);
  }
  CHECK(messages == std::vector<std::string>{
                        "invalid value 'warm' for --temperature: expected a number >= 0 and <= 2",
                        "invalid value '0' for --top-p: expected a number > 0 and <= 1",
                        "invalid value '99' for --retries: expected an integer from 0 to 10",
                        "invalid value 'max' for --token-field: expected auto, max_completion_tokens or max_tokens; "
                        "did you mean 'max_completion_tokens' or 'max_tokens'?",
                        "--timeout needs a value",
                        "unknown LLM backend 'opneai': expected one of openai, ollama, replay, oracle; did you mean "
                        "'openai'?",
                        "invalid value 'localhost:8000' for --base-url: expected a URL starting with http:// or "
                        "https://",
                    });
  CHECK(c.diagnostics().items()[5].notes.empty());
  CHECK(args.size() == 13);  // untouched on failure
}

TEST_CASE("config: a near miss of an enumerated value gets the nearest choice") {
  std::vector<std::string> args = {"--token-field", "max_token", "--replay-of", "olama"};
  auto c = parse_backend_flags(args, env_of({}));
  REQUIRE_FALSE(c);
  REQUIRE(c.diagnostics().items().size() == 2);
  CHECK(c.diagnostics().items()[0].message ==
        "invalid value 'max_token' for --token-field: expected auto, max_completion_tokens or max_tokens; did you mean "
        "'max_tokens'?");
  CHECK(c.diagnostics().items()[1].message ==
        "invalid value 'olama' for --replay-of: expected openai or ollama; did you mean 'ollama'?");
}

TEST_CASE("config: --api-key-env takes a variable name, not a key") {
  std::vector<std::string> args = {"--api-key-env", "sk-abc=def"};
  auto c = parse_backend_flags(args, env_of({}));
  REQUIRE_FALSE(c);
  CHECK(c.diagnostics().items()[0].message ==
        "invalid value 'sk-abc=def' for --api-key-env: expected the name of an environment variable (not the key "
        "itself)");
}

TEST_CASE("make_backend: openai and ollama need a model; oracle needs its factory") {
  BackendConfig c;
  c.env = env_of({});
  c.kind = BackendKind::OpenAi;
  auto r = make_backend(c, t2r::llm::make_oracle_backend);
  REQUIRE_FALSE(r);
  CHECK(r.diagnostics().items()[0].code == "E712");
  CHECK(r.diagnostics().items()[0].message == "--llm openai needs a model: pass --model or set T2R_LLM_MODEL");

  c.kind = BackendKind::Oracle;
  r = make_backend(c, nullptr);
  REQUIRE_FALSE(r);
  CHECK(r.diagnostics().items()[0].message ==
        "the oracle backend is not available in this program; use --llm openai, ollama or replay");
}

TEST_CASE("make_backend: defaults, the key variable and the cache wrapper") {
  BackendConfig c;
  c.kind = BackendKind::OpenAi;
  c.model = "gpt-4o-mini";
  c.seed = 5;
  c.env = env_of({{"OPENAI_API_KEY", "sk-live-xyz"}});
  auto r = make_backend(c, t2r::llm::make_oracle_backend);
  REQUIRE(r);
  CHECK((*r)->describe() == "openai model=gpt-4o-mini temperature=0 top_p=1 seed=5 base_url=https://api.openai.com/v1");
  auto* openai = dynamic_cast<OpenAiBackend*>(r->get());
  REQUIRE(openai);
  CHECK(openai->endpoint().api_key == "sk-live-xyz");
  CHECK(openai->endpoint().retry.max_retries == 2);
  CHECK(openai->endpoint().timeout == std::chrono::seconds(600));
  CHECK(r.diagnostics().empty());

  // A key sent over plain http to another host is worth a warning; loopback is not.
  c.base_url = "http://gpu-box:8000/v1";
  r = make_backend(c, t2r::llm::make_oracle_backend);
  REQUIRE(r);
  REQUIRE(r.diagnostics().size() == 1);
  CHECK(r.diagnostics().items()[0].code == "W701");
  CHECK(r.diagnostics().items()[0].message ==
        "the API key from OPENAI_API_KEY is sent unencrypted to http://gpu-box:8000/v1 (plain http)");
  CHECK(r.diagnostics().items()[0].message.find("sk-live") == std::string::npos);
  c.base_url = "http://127.0.0.1:8000/v1";
  CHECK(make_backend(c, t2r::llm::make_oracle_backend).diagnostics().empty());

  // Ollama gets no key unless a variable is named.
  c.kind = BackendKind::Ollama;
  c.base_url.clear();
  r = make_backend(c, t2r::llm::make_oracle_backend);
  REQUIRE(r);
  auto* ollama = dynamic_cast<OllamaBackend*>(r->get());
  REQUIRE(ollama);
  CHECK(ollama->endpoint().api_key.empty());
  CHECK(ollama->endpoint().base_url == "http://localhost:11434");
  c.api_key_env_given = true;
  r = make_backend(c, t2r::llm::make_oracle_backend);
  CHECK(dynamic_cast<OllamaBackend*>(r->get())->endpoint().api_key == "sk-live-xyz");

  c.cache_dir = "/tmp/t2r-cache-wrap";
  r = make_backend(c, t2r::llm::make_oracle_backend);
  REQUIRE(r);
  auto* cached = dynamic_cast<CachingBackend*>(r->get());
  REQUIRE(cached);
  CHECK(cached->mode() == CacheMode::ReadWrite);
  CHECK_THAT(cached->describe(), Contains("cache=/tmp/t2r-cache-wrap"));

  c.limits.max_concurrency = 2;
  c.cache_dir.clear();
  r = make_backend(c, t2r::llm::make_oracle_backend);
  REQUIRE(dynamic_cast<OllamaBackend*>(r->get())->endpoint().limiter);
  CHECK(dynamic_cast<OllamaBackend*>(r->get())->endpoint().limiter->limits().max_concurrency == 2);
}
