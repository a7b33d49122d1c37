// The base of the LLM planning methods (planners.hpp): calling the backend with counters and a trace, reading and
// verifying a reply's plan, the repair rounds, and the closed-loop methods' next-action step. Each method is one class
// in its own file; planners.cpp holds the table that names and makes them.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/engine/episode/method.hpp"
#include "t2r/engine/validator.hpp"
#include "t2r/llm/backend.hpp"
#include "t2r/llm/chat.hpp"
#include "t2r/llm/planners.hpp"
#include "t2r/llm/prompt_template.hpp"
#include "t2r/llm/replanning_prompt.hpp"

namespace t2r::llm::detail {

using Clock = std::chrono::steady_clock;
inline double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Diagnostics as plain sentences for a model: no byte positions, the notes appended.
std::string plain(const domain::Diagnostics& ds);

// A call that failed after the transport's retries ends the reaction; the episode records why.
void set_external_error(engine::Proposal& p, const ChatResult& r);

// The step check with its time added to `seconds` (empty stays empty).
engine::StepCheck timed(const engine::StepCheck& check, double& seconds);

struct Checked {
  bool parsed = false;                   // a plan was found in the reply
  bool resolved = false;                 // every step of it names an operation and objects that exist
  bool valid = false;                    // every step resolved and the plan verified
  std::vector<engine::ActionCall> plan;  // the steps that resolved
  std::vector<std::vector<engine::ActionCall>> intermediate;
  std::string verdict;
};

// The prompt library is shared by every method of a run and read-only, so methods on several threads may use it.
class LlmMethod : public engine::Method {
 public:
  LlmMethod(std::string name, std::shared_ptr<LlmBackend> backend, LlmMethodOptions options,
            std::shared_ptr<const PromptLibrary> lib)
      : m_name(std::move(name)), m_backend(std::move(backend)), m_opt(std::move(options)), m_lib(std::move(lib)) {}

  std::string name() const override { return m_name; }
  std::string describe() const override { return m_name + " on " + m_backend->describe(); }

 protected:
  ChatResult call(const ChatRequest& req, const std::string& purpose, engine::Proposal& p);
  Checked check_reply(const std::string& reply, const engine::EpisodeView& view, engine::Proposal& p);

  // Ask, parse, verify; send rejected plans back for at most repair_rounds rounds. Still rejected after them, the
  // episode ends (Rejected): no rejected plan is executed. With repair_rounds 0 (the paper's behaviour) the proposal
  // runs as proposed, minus steps naming what does not exist, and says so; with no plan at all, `fallback`.
  engine::Proposal propose_verified(ChatRequest req, const std::string& purpose, const engine::EpisodeView& view,
                                    engine::Proposal::Status fallback);
  // Out of repair rounds with a plan the verifier rejects.
  engine::Proposal unverified(Checked c, engine::Proposal::Status fallback, engine::Proposal p) const;

  // The closed-loop methods' step: ask for the next action (`build()` makes the request) and read it
  // (read_next_action, next_action.hpp); a reply it cannot read goes back as feedback (`feedback(reply, problem)`) for
  // at most repair_rounds more calls. `said_done`: the model says the task is done, or names no action.
  using BuildRequest = std::function<ChatRequest()>;
  using Feedback = std::function<void(const std::string& reply, const std::string& problem)>;
  engine::Proposal ask_next_action(const engine::EpisodeView& view, const char* purpose, const BuildRequest& build,
                                   const Feedback& feedback, bool& said_done);

  std::string m_name;
  std::shared_ptr<LlmBackend> m_backend;
  LlmMethodOptions m_opt;
  std::shared_ptr<const PromptLibrary> m_lib;
};

using MethodPtr = std::unique_ptr<engine::Method>;
using LibraryPtr = std::shared_ptr<const PromptLibrary>;

// One maker per method class (text2reaction.cpp, tree_of_thought.cpp, inner_monologue.cpp, cape.cpp,
// progprompt.cpp); planners.cpp's table calls them.
enum class OfflinePlan { Llm, ErroneousOptimal };
MethodPtr make_text2reaction(std::string name, std::shared_ptr<LlmBackend> b, LlmMethodOptions o, LibraryPtr lib,
                             Variant v, OfflinePlan offline, bool online);
MethodPtr make_tree_of_thought(std::string name, std::shared_ptr<LlmBackend> b, LlmMethodOptions o, LibraryPtr lib);
MethodPtr make_inner_monologue(std::string name, std::shared_ptr<LlmBackend> b, LlmMethodOptions o, LibraryPtr lib);
MethodPtr make_cape(std::string name, std::shared_ptr<LlmBackend> b, LlmMethodOptions o, LibraryPtr lib);
MethodPtr make_progprompt(std::string name, std::shared_ptr<LlmBackend> b, LlmMethodOptions o, LibraryPtr lib);

}  // namespace t2r::llm::detail
