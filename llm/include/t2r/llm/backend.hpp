// LlmBackend: the one interface between planners and whatever answers their prompts.
//
// Overview: a backend turns a ChatRequest into a ChatResult. Implementations: OpenAiBackend (any OpenAI-compatible
// server), OllamaBackend (Ollama's native API), CachingBackend (cache.hpp: record/replay decorator) and the offline
// oracle backend. Make one from flags with make_backend (backend_config.hpp):
//
//   auto backend = t2r::llm::make_backend(config, t2r::llm::make_oracle_backend);  // Expected<shared_ptr<LlmBackend>>
//   if (!backend) { print(render(backend.diagnostics())); return 2; }
//   ChatResult r = (*backend)->complete(request);
//   report.label = (*backend)->describe();  // "openai model=... temperature=0 top_p=1 seed=7 base_url=..."
//
// complete() is safe to call from several threads at once. describe() is what every report labels its results with;
// it never contains credentials.
#pragma once

#include <string>

#include "t2r/llm/chat.hpp"

namespace t2r::llm {

// Which endpoint answered: part of every cache key, so replies from different servers never mix. No credentials.
struct CacheScope {
  std::string kind;      // "openai", "ollama", "oracle", ...
  std::string base_url;  // "" for backends without one

  friend bool operator==(const CacheScope&, const CacheScope&) = default;
};

class LlmBackend {
 public:
  virtual ~LlmBackend() = default;

  virtual ChatResult complete(const ChatRequest& request) = 0;
  // backend/model/temperature/top_p/seed/base URL, e.g. "openai model=gpt-4o-mini temperature=0 top_p=1 seed=none
  // base_url=https://api.openai.com/v1". Never the key.
  virtual std::string describe() const = 0;

  // The request as this backend will send it (its defaults filled in); the cache keys on this.
  virtual ChatRequest resolve(const ChatRequest& request) const { return request; }
  virtual CacheScope cache_scope() const { return CacheScope{describe(), ""}; }
};

}  // namespace t2r::llm
