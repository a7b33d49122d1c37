// The reply cache: content-addressed replies on disk, for reruns that cost no calls and runs that can be shipped.
//
// Overview: a reply is stored under the SHA-256 of what determines it — backend kind, base URL, model, messages and
// sampling parameters (temperature, top_p, seed, token limit, stop, schema) — and never anything secret. Files are
// written to a temporary name and renamed, so a reader never sees half an entry, even with parallel runs sharing a
// directory. CachingBackend puts the cache in front of any backend:
//
//   auto live = std::make_shared<t2r::llm::OpenAiBackend>(endpoint, defaults);
//   t2r::llm::CachingBackend cached(live, "runs/cache", t2r::llm::CacheMode::ReadWrite);  // record
//   ...
//   auto replay = t2r::llm::CachingBackend::replay("runs/cache", profile);  // replay-only: a miss is error E711
//
// Layout: DIR/replies/ab/<key>.json (one reply, with the request it answers) and DIR/profiles/<id>.json (the endpoint,
// model and sampling defaults of each recording backend, so `--llm replay --cache DIR` needs no other flags).
// Completed replies are stored (ok, cut at the length limit, refused); transport and HTTP failures never are.
#pragma once

#include <atomic>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/llm/backend.hpp"

namespace t2r::llm {

// Lower-case hex SHA-256 (FIPS 180-4).
std::string sha256_hex(std::string_view data);

enum class CacheMode { Off, ReadWrite, ReplayOnly };
std::string_view to_string(CacheMode m);

// Who recorded: the endpoint and the defaults its requests were resolved with.
struct RecordingProfile {
  CacheScope scope;
  ChatDefaults defaults;
};

struct CacheLookup {
  enum class Kind { Hit, Miss, Unreadable } kind = Kind::Miss;
  ChatResult result;  // for a hit
  std::string error;  // for an unreadable entry
};

class ReplyCache {
 public:
  explicit ReplyCache(std::filesystem::path dir);

  // The key of a resolved request: hex SHA-256 of its canonical JSON.
  static std::string key(const CacheScope& scope, const ChatRequest& resolved);
  std::filesystem::path entry_path(const std::string& key) const;

  CacheLookup load(const std::string& key) const;
  // Atomic (temporary file + rename). Returns "" or why it could not write.
  std::string store(const std::string& key, const CacheScope& scope, const ChatRequest& resolved,
                    const ChatResult& result) const;
  std::string store_profile(const RecordingProfile& profile) const;
  // Every profile recorded in this directory; unreadable profile files are skipped.
  std::vector<RecordingProfile> profiles() const;

  const std::filesystem::path& dir() const { return m_dir; }

 private:
  std::filesystem::path m_dir;
};

class CachingBackend final : public LlmBackend {
 public:
  struct Stats {
    std::size_t hits = 0;
    std::size_t misses = 0;
    std::size_t stored = 0;
    std::size_t store_failures = 0;
  };

  // ReadWrite: hits come from disk, misses go to `inner` and are recorded. ReplayOnly: `inner` only resolves
  // requests and names the scope; it is never called. Off: every request goes to `inner`.
  CachingBackend(std::shared_ptr<LlmBackend> inner, std::filesystem::path dir, CacheMode mode);
  // Replay-only without a live backend: requests are resolved with the recorded profile's defaults.
  static std::shared_ptr<CachingBackend> replay(std::filesystem::path dir, RecordingProfile profile);

  ChatResult complete(const ChatRequest& request) override;
  std::string describe() const override;
  ChatRequest resolve(const ChatRequest& request) const override;
  CacheScope cache_scope() const override;

  CacheMode mode() const { return m_mode; }
  Stats stats() const;
  // The last store failure, "" if none: a full disk must not fail a run, but it must not go unnoticed either.
  std::string last_store_error() const;

 private:
  CachingBackend(std::filesystem::path dir, RecordingProfile profile);

  std::shared_ptr<LlmBackend> m_inner;
  ReplyCache m_cache;
  CacheMode m_mode;
  std::optional<RecordingProfile> m_profile;  // replay without a live backend
  std::atomic<bool> m_profile_stored{false};
  std::atomic<std::size_t> m_hits{0}, m_misses{0}, m_stored{0}, m_store_failures{0};
  mutable std::mutex m_error_mutex;
  std::string m_last_store_error;
};

// The profile a replay should use: the only one recorded in `dir` that matches the given filters (each may be empty).
// E711 when none matches, E712 when several do (the message lists them).
domain::Expected<RecordingProfile> choose_profile(const ReplyCache& cache, const std::string& kind,
                                                  const std::string& base_url, const std::string& model);

}  // namespace t2r::llm
