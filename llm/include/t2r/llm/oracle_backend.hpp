// The oracle backend: a symbolic LlmBackend that answers our prompts by planning with the engine.
//
// Overview: no language model can be reached from our machines, so the offline default backend plans instead. It
// reads the structured PromptContext the prompt builders attach (it cannot read prose; a request without one is
// E712), plans from the state the prompt describes with A* and LM-cut (engine/search), and writes a genuine answer in
// exactly the format the prompt asks for: for the Re-planning Prompt, multi-step three-hop reasoning — cause: which
// goal literals or preconditions of the remaining plan the change affects; consequence: what must be added or can be
// dropped; adjustment: the edited sequence — and a Final Plan line; for the prior methods a next action, a plan
// program with asserts, a vote or True/False. Its answers go through the same reply parser and verifier as an LLM's.
// It shows the pipeline and the methods' structural limits, not an LLM's competence; reports name it.
//
//   register_oracle_backend();  // once, before make_backend(config) with --llm oracle
//   auto backend = std::make_shared<OracleBackend>();
//   ChatResult r = backend->complete(build_replanning_request(lib, in, Variant::Full));
#pragma once

#include <string>

#include "t2r/engine/search/search.hpp"
#include "t2r/llm/backend.hpp"
#include "t2r/llm/prompt_context.hpp"

namespace t2r::llm {

struct OracleOptions {
  double time_limit_seconds = 10;  // per planning call
};

class OracleBackend : public LlmBackend {
 public:
  explicit OracleBackend(OracleOptions options = {}) : m_options(options) {}
  ChatResult complete(const ChatRequest& request) override;
  std::string describe() const override { return "oracle (symbolic: A* with LM-cut writing the requested format)"; }
  CacheScope cache_scope() const override { return CacheScope{"oracle", ""}; }

 private:
  OracleOptions m_options;
};

// The answer text for a context (what complete() returns as content), or "" with `error` set.
std::string oracle_answer(const PromptContext& context, const OracleOptions& options, std::string& error);

// Sets BackendConfig::oracle_factory so `--llm oracle` (the default) makes an OracleBackend.
void register_oracle_backend();

}  // namespace t2r::llm
