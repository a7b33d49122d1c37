// The oracle backend: a symbolic LlmBackend that reads our prompts' words and answers by planning with the engine.
//
// Overview: no language model can be reached from our machines, so the offline default backend plans instead. It is a
// model like any other: it gets the chat messages and nothing else. It reads them (oracle_reading.hpp), forms a belief
// about the world from the words and the shipped task files (oracle_knowledge.hpp: the task found by its directive,
// its initial scene, then only what the Process, the Change, failure feedback and repair verdicts say), plans from that
// belief with A* and LM-cut (engine/search; with the task's scene, actions proven motion-infeasible in the believed
// state are left out), and writes its answer in exactly the format the prompt asks for: for the Re-planning Prompt,
// multi-step three-hop reasoning and a Final Plan line; for the prior methods a next action, a plan program with
// asserts, a vote or True/False. The same text always gets the same answer — in-process, from a cache, or served over
// HTTP (`t2r llm serve-oracle`). Its answers go through the same reply parser and verifier as an LLM's. It shows the
// pipeline and the methods' structural limits (what their prompts say), not an LLM's competence; reports name it.
//
//   auto backend = make_backend(config, make_oracle_backend);  // --llm oracle, with the config's extra tasks
//   auto oracle = std::make_shared<OracleBackend>();
//   ChatResult r = oracle->complete(build_replanning_request(lib, in, Variant::Full));
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "t2r/llm/backend.hpp"
#include "t2r/llm/backend_config.hpp"
#include "t2r/llm/oracle_knowledge.hpp"
#include "t2r/llm/prompt_context.hpp"

namespace t2r::llm {

struct OracleOptions {
  // Per planning call. Searches stop at the node limit first, so answers do not depend on the machine's speed; the
  // time limit only guards against a task far larger than the shipped ones.
  std::uint64_t node_limit = 2'000'000;
  double time_limit_seconds = 60;
  std::string tasks_dir;               // "" = default_tasks_dir()
  std::vector<KnowledgeSource> extra;  // tasks known besides the shipped ones (a user's task or suite)
  std::vector<domain::TaskPtr> tasks;  // tasks known in memory (first of all; without a scene)
};

class OracleBackend : public LlmBackend {
 public:
  explicit OracleBackend(OracleOptions options = {}) : m_options(std::move(options)) {}
  ChatResult complete(const ChatRequest& request) override;
  std::string describe() const override { return "oracle (symbolic: A* with LM-cut writing the requested format)"; }
  CacheScope cache_scope() const override { return CacheScope{"oracle", ""}; }

  // The answer text for a chat (what complete() returns as content); E712 when the knowledge cannot load.
  domain::Expected<std::string> answer(const std::vector<ChatMessage>& messages);

 private:
  const OracleKnowledge* knowledge();  // null when it does not load (m_load_error says why)

  OracleOptions m_options;
  std::once_flag m_loaded;
  std::shared_ptr<const OracleKnowledge> m_knowledge;
  std::string m_load_error;
};

// The answer for a belief (PromptContext); E712 for a context without a task.
domain::Expected<std::string> oracle_answer(const PromptContext& context, const OracleOptions& options);

// The maker make_backend is given for `--llm oracle` (the default): an OracleBackend that knows the tasks of
// BackendConfig::oracle_tasks besides the shipped ones.
domain::Expected<std::shared_ptr<LlmBackend>> make_oracle_backend(const BackendConfig& config);

}  // namespace t2r::llm
