#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "t2r/llm/backend_config.hpp"
#include "t2r/llm/cache.hpp"
#include "t2r/llm/openai_backend.hpp"
#include "t2r/llm/oracle_backend.hpp"
#include "t2r_test/llm_server.hpp"

using namespace t2r::llm;
using namespace std::chrono_literals;
using Catch::Matchers::Contains;

namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("t2r_llm_cache_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<fs::path> files_under(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out.push_back(e.path());
  return out;
}

ChatRequest ask(std::string text) {
  ChatRequest r;
  r.messages = {{"system", "plan"}, {"user", std::move(text)}};
  return r;
}

std::shared_ptr<OpenAiBackend> live(const t2r_test::LlmTestServer& server, std::string key = "") {
  EndpointOptions e;
  e.base_url = server.openai_base();
  e.api_key = std::move(key);
  e.api_key_env = "T2R_TEST_KEY";
  e.retry.initial_backoff_s = 0.01;
  ChatDefaults d;
  d.model = "test-model";
  d.seed = 3;
  return std::make_shared<OpenAiBackend>(e, d);
}

}  // namespace

TEST_CASE("cache key: equal requests give equal keys; every field that shapes the reply changes it") {
  CacheScope scope{"openai", "http://h/v1"};
  ChatDefaults d;
  d.model = "m";
  ChatRequest base = resolve(ask("hi"), d);
  std::string k = ReplyCache::key(scope, base);
  CHECK(k.size() == 64);
  CHECK(ReplyCache::key(scope, resolve(ask("hi"), d)) == k);

  auto differs = [&](auto change) {
    ChatRequest r = base;
    CacheScope s = scope;
    change(r, s);
    return ReplyCache::key(s, r) != k;
  };
  CHECK(differs([](ChatRequest& r, CacheScope&) { r.model = "m2"; }));
  CHECK(differs([](ChatRequest& r, CacheScope&) { r.messages[1].content = "hi!"; }));
  CHECK(differs([](ChatRequest& r, CacheScope&) { r.messages[0].role = "user"; }));
  CHECK(differs([](ChatRequest& r, CacheScope&) { r.temperature = 0.5; }));
  CHECK(differs([](ChatRequest& r, CacheScope&) { r.top_p = 0.9; }));
  CHECK(differs([](ChatRequest& r, CacheScope&) { r.seed = 1; }));
  CHECK(differs([](ChatRequest& r, CacheScope&) { r.max_tokens = 10; }));
  CHECK(differs([](ChatRequest& r, CacheScope&) { r.stop = {"x"}; }));
  CHECK(differs([](ChatRequest& r, CacheScope&) { r.response_schema = JsonSchema{"s", "{}", true}; }));
  CHECK(differs([](ChatRequest&, CacheScope& s) { s.kind = "ollama"; }));
  CHECK(differs([](ChatRequest&, CacheScope& s) { s.base_url = "http://other/v1"; }));
}

TEST_CASE("caching backend: a miss is sent and recorded, a repeat costs no call") {
  auto& server = t2r_test::LlmTestServer::shared();
  server.reset();
  auto dir = fresh_dir("record");
  CachingBackend cached(live(server), dir, CacheMode::ReadWrite);
  ChatResult first = cached.complete(ask("apple [[reply=three_hop]]"));
  REQUIRE(first.ok());
  CHECK_FALSE(first.from_cache);
  ChatResult second = cached.complete(ask("apple [[reply=three_hop]]"));
  REQUIRE(second.ok());
  CHECK(second.from_cache);
  CHECK(second.attempts == 0);
  CHECK(second.content == first.content);
  CHECK(second.usage == first.usage);
  CHECK(second.model == "test-model");
  CHECK(second.system_fingerprint == "fp_test");
  CHECK(server.requests().size() == 1);
  CHECK(cached.stats().hits == 1);
  CHECK(cached.stats().misses == 1);
  CHECK(cached.stats().stored == 1);

  // The entry holds the request it answers, and nothing is left half-written.
  std::string key = ReplyCache::key(cached.cache_scope(), cached.resolve(ask("apple [[reply=three_hop]]")));
  auto entry = nlohmann::json::parse(slurp(ReplyCache(dir).entry_path(key)));
  CHECK(entry["format"] == "t2r-reply-cache/1");
  CHECK(entry["request"]["seed"] == 3);
  CHECK(entry["scope"]["base_url"] == server.openai_base());
  for (const auto& f : files_under(dir)) CHECK(f.extension() == ".json");
  CHECK(cached.describe() == live(server)->describe() + " cache=" + dir.string());
}

TEST_CASE("caching backend: failures are not recorded, cut and refused replies are") {
  auto& server = t2r_test::LlmTestServer::shared();
  server.reset();
  auto dir = fresh_dir("failures");
  CachingBackend cached(live(server), dir, CacheMode::ReadWrite);
  CHECK(cached.complete(ask("[[status=400]]")).code == "E705");
  CHECK(cached.complete(ask("[[status=400]]")).code == "E705");
  CHECK(server.requests().size() == 2);
  CHECK(cached.complete(ask("[[finish=length]]")).status == ChatStatus::Truncated);
  ChatResult again = cached.complete(ask("[[finish=length]]"));
  CHECK(again.status == ChatStatus::Truncated);
  CHECK(again.code == "E709");
  CHECK(again.from_cache);
  CHECK(server.requests().size() == 3);
}

TEST_CASE("replay: answers recorded requests without a server and a miss is E711") {
  auto& server = t2r_test::LlmTestServer::shared();
  auto dir = fresh_dir("replay");
  {
    CachingBackend record(live(server), dir, CacheMode::ReadWrite);
    REQUIRE(record.complete(ask("recorded [[reply=json]]")).ok());
  }
  // Someone else replays with only the directory: the profile recorded there supplies endpoint, model and sampling.
  BackendConfig config;
  config.kind = BackendKind::Replay;
  config.cache_dir = dir.string();
  auto backend = make_backend(config, t2r::llm::make_oracle_backend);
  REQUIRE(backend);
  server.reset();
  ChatResult hit = (*backend)->complete(ask("recorded [[reply=json]]"));
  REQUIRE(hit.ok());
  CHECK(hit.from_cache);
  CHECK_THAT(hit.content, Contains("Put(Apple, Fridge)"));
  CHECK((*backend)->describe() == "replay of openai model=test-model temperature=0 top_p=1 seed=3 base_url=" +
                                      server.openai_base() + " cache=" + dir.string());

  ChatResult miss = (*backend)->complete(ask("never recorded"));
  CHECK(miss.status == ChatStatus::ReplayMiss);
  CHECK(miss.code == "E711");
  CHECK_THAT(miss.error, Contains("no recorded reply for this request (key "));
  CHECK_THAT(miss.error, Contains("a replay answers only requests recorded with the same endpoint, model, messages and "
                                  "sampling parameters (openai model=test-model)"));
  CHECK(server.requests().empty());

  // A different seed is a different request.
  config.seed = 4;
  auto reseeded = make_backend(config, t2r::llm::make_oracle_backend);
  REQUIRE(reseeded);
  CHECK((*reseeded)->complete(ask("recorded [[reply=json]]")).code == "E711");
}

TEST_CASE("replay: an empty directory, an ambiguous one and a damaged entry are clear errors") {
  auto& server = t2r_test::LlmTestServer::shared();
  auto empty = fresh_dir("empty");
  BackendConfig config;
  config.kind = BackendKind::Replay;
  config.cache_dir = empty.string();
  auto none = make_backend(config, t2r::llm::make_oracle_backend);
  REQUIRE_FALSE(none);
  CHECK(none.diagnostics().items()[0].code == "E711");
  CHECK(none.diagnostics().items()[0].message == "the cache " + empty.string() + " holds no recordings to replay");

  config.cache_dir.clear();
  auto no_dir = make_backend(config, t2r::llm::make_oracle_backend);
  REQUIRE_FALSE(no_dir);
  CHECK(no_dir.diagnostics().items()[0].message ==
        "--llm replay needs the recording: pass --cache DIR or set T2R_LLM_CACHE");

  auto two = fresh_dir("two");
  {
    CachingBackend a(live(server), two, CacheMode::ReadWrite);
    REQUIRE(a.complete(ask("one")).ok());
    EndpointOptions e;
    e.base_url = server.openai_base();
    ChatDefaults d;
    d.model = "other-model";
    CachingBackend b(std::make_shared<OpenAiBackend>(e, d), two, CacheMode::ReadWrite);
    REQUIRE(b.complete(ask("two")).ok());
  }
  config.cache_dir = two.string();
  auto ambiguous = make_backend(config, t2r::llm::make_oracle_backend);
  REQUIRE_FALSE(ambiguous);
  const auto& d = ambiguous.diagnostics().items()[0];
  CHECK(d.code == "E712");
  CHECK(d.message ==
        "the cache " + two.string() + " holds 2 recordings; choose one with --replay-of, --base-url or --model");
  CHECK(d.notes.size() == 2);
  config.model = "other-model";
  auto chosen = make_backend(config, t2r::llm::make_oracle_backend);
  REQUIRE(chosen);
  CHECK((*chosen)->complete(ask("two")).ok());
  CHECK((*chosen)->complete(ask("one")).code == "E711");

  // A damaged entry is reported as such in replay, and overwritten in read-write mode.
  ReplyCache cache(two);
  auto scope = (*chosen)->cache_scope();
  std::string key = ReplyCache::key(scope, (*chosen)->resolve(ask("two")));
  std::ofstream(cache.entry_path(key), std::ios::trunc) << "{\"key\": tru";
  ChatResult damaged = (*chosen)->complete(ask("two"));
  CHECK(damaged.code == "E711");
  CHECK_THAT(damaged.error, Contains("is unreadable: not valid JSON"));
}

TEST_CASE("caching backend: parallel requests share a directory safely") {
  auto& server = t2r_test::LlmTestServer::shared();
  server.reset();
  auto dir = fresh_dir("parallel");
  auto cached = std::make_shared<CachingBackend>(live(server), dir, CacheMode::ReadWrite);
  std::vector<std::thread> threads;
  std::atomic<int> ok{0};
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < 5; ++i)
        if (cached->complete(ask("q" + std::to_string((t + i) % 6))).ok()) ++ok;
    });
  for (auto& th : threads) th.join();
  CHECK(ok == 20);
  for (int i = 0; i < 6; ++i) {
    ChatResult r = cached->complete(ask("q" + std::to_string(i)));
    CHECK(r.from_cache);
    CHECK(r.content == "echo: q" + std::to_string(i));
  }
  for (const auto& f : files_under(dir)) CHECK(f.filename().string().front() != '.');  // no temporary files left
}

TEST_CASE("the API key never reaches a cache file, an error message, describe() or the request body") {
  const std::string key = "sk-t2r-test-NEVER-LEAK-5f0c2e";
  auto& server = t2r_test::LlmTestServer::shared();
  server.reset();
  auto dir = fresh_dir("secret");
  ::setenv("T2R_LEAK_TEST_KEY", key.c_str(), 1);

  std::vector<std::string> args = {"--llm",   "openai",     "--base-url",    server.openai_base(),
                                   "--model", "test-model", "--api-key-env", "T2R_LEAK_TEST_KEY",
                                   "--cache", dir.string(), "--retries",     "1"};
  auto config = parse_backend_flags(args);
  REQUIRE(config);
  auto backend = make_backend(*config, t2r::llm::make_oracle_backend);
  REQUIRE(backend);
  std::vector<std::string> messages = {(*backend)->describe()};
  for (const char* prompt : {"plain [[reply=three_hop]]", "[[status=401;echo_auth]]", "[[status=500;echo_auth]]",
                             "[[status=429;echo_auth;retry_after=999]]", "[[status=400;echo_auth;error_style=string]]",
                             "[[finish=length;reply=pong]]", "[[refusal]]", "[[invalid_json]]"}) {
    ChatResult r = (*backend)->complete(ask(prompt));
    messages.push_back(r.error);
    messages.push_back(r.content);
  }
  for (const auto& d : backend.diagnostics()) messages.push_back(d.message);

  // The server really received the key, and echoed it back in its error bodies...
  auto sent = server.requests();
  REQUIRE(sent.size() >= 8);
  bool echoed_back = false;
  for (const auto& s : sent) {
    CHECK(s["headers"]["authorization"] == "Bearer " + key);
    CHECK(s["raw"].get<std::string>().find(key) == std::string::npos);
  }
  for (const auto& m : messages) {
    CHECK(m.find(key) == std::string::npos);
    if (m.find("received Authorization: Bearer [redacted]") != std::string::npos) echoed_back = true;
  }
  CHECK(echoed_back);
  // ...and none of it reached the disk.
  auto files = files_under(dir);
  CHECK(files.size() >= 3);  // a profile and at least two replies
  for (const auto& f : files) {
    INFO(f.string());
    CHECK(slurp(f).find(key) == std::string::npos);
    CHECK(slurp(f).find("NEVER-LEAK") == std::string::npos);
  }
  ::unsetenv("T2R_LEAK_TEST_KEY");
}
