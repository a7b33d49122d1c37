#include "t2r/llm/cache.hpp"

#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <system_error>

#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include "endpoint_common.hpp"
#include "t2r/llm/error_codes.hpp"

namespace t2r::llm {

namespace {

using nlohmann::json;

constexpr std::array<std::uint32_t, 64> k_round = {
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};

std::uint32_t rotr(std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }

void compress(std::array<std::uint32_t, 8>& h, const unsigned char* block) {
  std::array<std::uint32_t, 64> w{};
  for (int i = 0; i < 16; ++i)
    w[i] = (std::uint32_t(block[4 * i]) << 24) | (std::uint32_t(block[4 * i + 1]) << 16) |
           (std::uint32_t(block[4 * i + 2]) << 8) | std::uint32_t(block[4 * i + 3]);
  for (int i = 16; i < 64; ++i) {
    std::uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
    std::uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
    w[i] = w[i - 16] + s0 + w[i - 7] + s1;
  }
  std::uint32_t a = h[0], b = h[1], c = h[2], d = h[3], e = h[4], f = h[5], g = h[6], hh = h[7];
  for (int i = 0; i < 64; ++i) {
    std::uint32_t s1 = rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25);
    std::uint32_t ch = (e & f) ^ (~e & g);
    std::uint32_t t1 = hh + s1 + ch + k_round[i] + w[i];
    std::uint32_t s0 = rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22);
    std::uint32_t maj = (a & b) ^ (a & c) ^ (b & c);
    std::uint32_t t2 = s0 + maj;
    hh = g;
    g = f;
    f = e;
    e = d + t1;
    d = c;
    c = b;
    b = a;
    a = t1 + t2;
  }
  h[0] += a;
  h[1] += b;
  h[2] += c;
  h[3] += d;
  h[4] += e;
  h[5] += f;
  h[6] += g;
  h[7] += hh;
}

json request_json(const ChatRequest& r) {
  json j;
  j["model"] = r.model;
  json messages = json::array();
  for (const auto& m : r.messages) messages.push_back({{"role", m.role}, {"content", m.content}});
  j["messages"] = std::move(messages);
  j["temperature"] = r.temperature ? json(*r.temperature) : json(nullptr);
  j["top_p"] = r.top_p ? json(*r.top_p) : json(nullptr);
  j["seed"] = r.seed ? json(*r.seed) : json(nullptr);
  j["max_tokens"] = r.max_tokens ? json(*r.max_tokens) : json(nullptr);
  j["stop"] = r.stop;
  if (r.response_schema)
    j["response_schema"] = {{"name", r.response_schema->name},
                            {"schema", r.response_schema->schema_json},
                            {"strict", r.response_schema->strict}};
  else
    j["response_schema"] = nullptr;
  return j;
}

json defaults_json(const ChatDefaults& d) {
  return {{"model", d.model},
          {"temperature", d.temperature},
          {"top_p", d.top_p},
          {"seed", d.seed ? json(*d.seed) : json(nullptr)},
          {"max_tokens", d.max_tokens ? json(*d.max_tokens) : json(nullptr)}};
}

std::optional<ChatStatus> status_from(const std::string& s) {
  for (ChatStatus st : {ChatStatus::Ok, ChatStatus::Truncated, ChatStatus::Refused})
    if (to_string(st) == s) return st;
  return std::nullopt;
}

std::string dump(const json& j) { return j.dump(1, ' ', false, json::error_handler_t::replace) + "\n"; }

// Writes next to the target and renames over it: readers see the old file or the new one, never a partial one.
std::string write_atomically(const std::filesystem::path& target, const std::string& text) {
  std::error_code ec;
  std::filesystem::create_directories(target.parent_path(), ec);
  if (ec) return fmt::format("cannot create {}: {}", target.parent_path().string(), ec.message());
  thread_local std::mt19937_64 rng{std::random_device{}()};
  std::filesystem::path tmp =
      target.parent_path() / fmt::format(".{}.{}.{:016x}.tmp", target.filename().string(), ::getpid(), rng());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) {
      std::filesystem::remove(tmp, ec);
      return fmt::format("cannot write {}", tmp.string());
    }
  }
  std::filesystem::rename(tmp, target, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    return fmt::format("cannot rename {} to {}: {}", tmp.string(), target.string(), ec.message());
  }
  return "";
}

std::optional<std::string> read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string profile_text(const RecordingProfile& p) {
  std::string seed = p.defaults.seed ? std::to_string(*p.defaults.seed) : "none";
  return fmt::format("{} model={} temperature={} top_p={} seed={} base_url={}", p.scope.kind, p.defaults.model,
                     detail::number_text(p.defaults.temperature), detail::number_text(p.defaults.top_p), seed,
                     p.scope.base_url);
}

}  // namespace

std::string sha256_hex(std::string_view data) {
  std::array<std::uint32_t, 8> h = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                    0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  std::size_t full = data.size() / 64;
  for (std::size_t i = 0; i < full; ++i) compress(h, reinterpret_cast<const unsigned char*>(data.data()) + 64 * i);
  std::array<unsigned char, 128> tail{};
  std::size_t rest = data.size() - 64 * full;
  for (std::size_t i = 0; i < rest; ++i) tail[i] = static_cast<unsigned char>(data[64 * full + i]);
  tail[rest] = 0x80;
  std::size_t tail_len = rest + 1 + 8 <= 64 ? 64 : 128;
  std::uint64_t bits = static_cast<std::uint64_t>(data.size()) * 8;
  for (int i = 0; i < 8; ++i) tail[tail_len - 1 - i] = static_cast<unsigned char>(bits >> (8 * i));
  compress(h, tail.data());
  if (tail_len == 128) compress(h, tail.data() + 64);
  std::string out;
  for (std::uint32_t v : h) out += fmt::format("{:08x}", v);
  return out;
}

std::string_view to_string(CacheMode m) {
  switch (m) {
    case CacheMode::Off: return "off";
    case CacheMode::ReadWrite: return "read-write";
    case CacheMode::ReplayOnly: return "replay-only";
  }
  return "unknown";
}

ReplyCache::ReplyCache(std::filesystem::path dir) : m_dir(std::move(dir)) {}

std::string ReplyCache::key(const CacheScope& scope, const ChatRequest& resolved) {
  json j = request_json(resolved);
  j["format"] = 1;
  j["kind"] = scope.kind;
  j["base_url"] = scope.base_url;
  // Keys of a json object are sorted, so equal requests give equal text.
  return sha256_hex(j.dump(-1, ' ', false, json::error_handler_t::replace));
}

std::filesystem::path ReplyCache::entry_path(const std::string& key) const {
  return m_dir / "replies" / key.substr(0, 2) / (key + ".json");
}

CacheLookup ReplyCache::load(const std::string& key) const {
  CacheLookup out;
  auto path = entry_path(key);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return out;
  auto text = read_file(path);
  auto unreadable = [&](std::string why) {
    out.kind = CacheLookup::Kind::Unreadable;
    out.error = fmt::format("the cached reply {} is unreadable: {}", path.string(), why);
    return out;
  };
  if (!text) return unreadable("cannot open it");
  json j = json::parse(*text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return unreadable("not valid JSON");
  if (!j.contains("key") || j["key"] != key) return unreadable("it belongs to another key");
  if (!j.contains("result") || !j["result"].is_object()) return unreadable("no result");
  const json& r = j["result"];
  auto status =
      r.contains("status") && r["status"].is_string() ? status_from(r["status"].get<std::string>()) : std::nullopt;
  if (!status || !r.contains("content") || !r["content"].is_string()) return unreadable("no status or content");
  ChatResult c;
  c.status = *status;
  c.code = r.value("code", "");
  c.content = r["content"].get<std::string>();
  c.finish_reason = r.value("finish_reason", "");
  c.model = r.value("model", "");
  c.system_fingerprint = r.value("system_fingerprint", "");
  c.error = r.value("error", "");
  if (r.contains("usage") && r["usage"].is_object()) {
    c.usage.prompt = r["usage"].value("prompt", std::int64_t{0});
    c.usage.completion = r["usage"].value("completion", std::int64_t{0});
    c.usage.total = r["usage"].value("total", std::int64_t{0});
  }
  c.http_status = r.value("http_status", 0L);
  c.from_cache = true;
  out.kind = CacheLookup::Kind::Hit;
  out.result = std::move(c);
  return out;
}

std::string ReplyCache::store(const std::string& key, const CacheScope& scope, const ChatRequest& resolved,
                              const ChatResult& result) const {
  json r = {{"status", std::string(to_string(result.status))},
            {"code", result.code},
            {"content", result.content},
            {"finish_reason", result.finish_reason},
            {"model", result.model},
            {"system_fingerprint", result.system_fingerprint},
            {"error", result.error},
            {"usage",
             {{"prompt", result.usage.prompt}, {"completion", result.usage.completion}, {"total", result.usage.total}}},
            {"http_status", result.http_status},
            {"latency_us", result.latency.count()}};
  json j = {{"format", "t2r-reply-cache/1"},
            {"key", key},
            {"scope", {{"kind", scope.kind}, {"base_url", scope.base_url}}},
            {"request", request_json(resolved)},
            {"result", std::move(r)}};
  return write_atomically(entry_path(key), dump(j));
}

std::string ReplyCache::store_profile(const RecordingProfile& p) const {
  json j = defaults_json(p.defaults);
  j["kind"] = p.scope.kind;
  j["base_url"] = p.scope.base_url;
  std::string text = dump(j);
  auto path = m_dir / "profiles" / (sha256_hex(text).substr(0, 16) + ".json");
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) return "";
  return write_atomically(path, text);
}

std::vector<RecordingProfile> ReplyCache::profiles() const {
  std::vector<RecordingProfile> out;
  std::error_code ec;
  auto dir = m_dir / "profiles";
  if (!std::filesystem::is_directory(dir, ec)) return out;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().extension() == ".json" && e.path().filename().string().front() != '.') files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    auto text = read_file(f);
    if (!text) continue;
    json j = json::parse(*text, nullptr, false);
    if (j.is_discarded() || !j.is_object()) continue;
    try {
      RecordingProfile p;
      p.scope.kind = j.at("kind").get<std::string>();
      p.scope.base_url = j.at("base_url").get<std::string>();
      p.defaults.model = j.at("model").get<std::string>();
      p.defaults.temperature = j.at("temperature").get<double>();
      p.defaults.top_p = j.at("top_p").get<double>();
      if (!j.at("seed").is_null()) p.defaults.seed = j.at("seed").get<std::int64_t>();
      if (!j.at("max_tokens").is_null()) p.defaults.max_tokens = j.at("max_tokens").get<int>();
      out.push_back(std::move(p));
    } catch (const json::exception&) {
      continue;  // a damaged profile file is skipped, the others still count
    }
  }
  return out;
}

CachingBackend::CachingBackend(std::shared_ptr<LlmBackend> inner, std::filesystem::path dir, CacheMode mode)
    : m_inner(std::move(inner)), m_cache(std::move(dir)), m_mode(mode) {}

CachingBackend::CachingBackend(std::filesystem::path dir, RecordingProfile profile)
    : m_cache(std::move(dir)), m_mode(CacheMode::ReplayOnly), m_profile(std::move(profile)) {}

std::shared_ptr<CachingBackend> CachingBackend::replay(std::filesystem::path dir, RecordingProfile profile) {
  return std::shared_ptr<CachingBackend>(new CachingBackend(std::move(dir), std::move(profile)));
}

ChatRequest CachingBackend::resolve(const ChatRequest& request) const {
  return m_inner ? m_inner->resolve(request) : llm::resolve(request, m_profile->defaults);
}

CacheScope CachingBackend::cache_scope() const { return m_inner ? m_inner->cache_scope() : m_profile->scope; }

std::string CachingBackend::describe() const {
  if (!m_inner) return fmt::format("replay of {} cache={}", profile_text(*m_profile), m_cache.dir().string());
  if (m_mode == CacheMode::Off) return m_inner->describe();
  if (m_mode == CacheMode::ReplayOnly)
    return fmt::format("replay of {} cache={}", m_inner->describe(), m_cache.dir().string());
  return fmt::format("{} cache={}", m_inner->describe(), m_cache.dir().string());
}

ChatResult CachingBackend::complete(const ChatRequest& request) {
  if (m_mode == CacheMode::Off) return m_inner->complete(request);
  auto started = std::chrono::steady_clock::now();
  ChatRequest resolved = resolve(request);
  CacheScope scope = cache_scope();
  std::string key = ReplyCache::key(scope, resolved);
  CacheLookup found = m_cache.load(key);
  auto elapsed = [&] {
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - started);
  };
  if (found.kind == CacheLookup::Kind::Hit) {
    ++m_hits;
    found.result.latency = elapsed();
    found.result.attempts = 0;
    return found.result;
  }
  ++m_misses;
  if (m_mode == CacheMode::ReplayOnly) {
    std::string why =
        found.kind == CacheLookup::Kind::Unreadable
            ? found.error
            : fmt::format("no recorded reply for this request (key {}) in {}", key, m_cache.dir().string());
    ChatResult miss = make_failure(
        ChatStatus::ReplayMiss, codes::replay_miss,
        why + fmt::format("; a replay answers only requests recorded with the same endpoint, model, messages and "
                          "sampling parameters ({} model={})",
                          scope.kind, resolved.model));
    miss.latency = elapsed();
    return miss;
  }
  ChatResult live = m_inner->complete(request);
  bool completed = live.ok() || live.status == ChatStatus::Truncated || live.status == ChatStatus::Refused;
  if (completed) {
    std::string err;
    if (!m_profile_stored.exchange(true)) {
      // Resolving an empty request yields exactly the defaults the backend fills in.
      ChatRequest d = m_inner->resolve(ChatRequest{});
      err = m_cache.store_profile(
          {scope, ChatDefaults{d.model, d.temperature.value_or(0.0), d.top_p.value_or(1.0), d.seed, d.max_tokens}});
    }
    if (err.empty()) err = m_cache.store(key, scope, resolved, live);
    if (err.empty()) {
      ++m_stored;
    } else {
      ++m_store_failures;
      std::lock_guard lock(m_error_mutex);
      m_last_store_error = err;
    }
  }
  return live;
}

CachingBackend::Stats CachingBackend::stats() const {
  return Stats{m_hits.load(), m_misses.load(), m_stored.load(), m_store_failures.load()};
}

std::string CachingBackend::last_store_error() const {
  std::lock_guard lock(m_error_mutex);
  return m_last_store_error;
}

domain::Expected<RecordingProfile> choose_profile(const ReplyCache& cache, const std::string& kind,
                                                  const std::string& base_url, const std::string& model) {
  std::vector<RecordingProfile> all = cache.profiles();
  std::vector<RecordingProfile> matching;
  for (const auto& p : all) {
    if (!kind.empty() && p.scope.kind != kind) continue;
    if (!base_url.empty() && p.scope.base_url != detail::normalise_base(base_url)) continue;
    if (!model.empty() && p.defaults.model != model) continue;
    matching.push_back(p);
  }
  domain::Diagnostics ds;
  if (matching.size() == 1) return matching.front();
  if (matching.empty()) {
    if (all.empty()) {
      ds.error(codes::replay_miss, fmt::format("the cache {} holds no recordings to replay", cache.dir().string()));
    } else {
      auto& d = ds.error(
          codes::replay_miss,
          fmt::format("no recording in {} matches the given backend, base URL and model", cache.dir().string()));
      for (const auto& p : all) d.note("recorded: " + profile_text(p));
    }
    return ds;
  }
  auto& d = ds.error(codes::config_error,
                     fmt::format("the cache {} holds {} recordings; choose one with --replay-of, --base-url or "
                                 "--model",
                                 cache.dir().string(), matching.size()));
  for (const auto& p : matching) d.note("recorded: " + profile_text(p));
  return ds;
}

}  // namespace t2r::llm
