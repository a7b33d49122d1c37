#include "llm_method.hpp"

#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "t2r/llm/prior_methods.hpp"

namespace t2r::llm::detail {

using engine::EpisodeView;
using engine::Event;
using engine::EventKind;
using engine::GroundedTask;
using engine::Proposal;

namespace {

// CAPE: one step per call, re-prompted with a causal error sentence after a precondition failure.
class Cape : public LlmMethod {
 public:
  using LlmMethod::LlmMethod;

  Proposal react(const EpisodeView& view, const Event& event) override {
    const GroundedTask& g = view.task;
    std::string error;
    switch (event.kind) {
      case EventKind::Change: return {};  // CAPE reacts to failures, not to observed changes
      case EventKind::StepFailed: {
        std::vector<std::string> text;
        std::vector<domain::GroundLiteral> lits;
        engine::unsatisfied_preconditions(g, event.step, view.state, text, lits);
        error = lits.empty() && !event.failure_reason.empty()
                    ? fmt::format("I cannot do {}: {}.", engine::call_name(g, event.step), event.failure_reason)
                    : cape_error(*m_lib, g, event.step, lits);
        m_errors[view.history.size() - 1] = error;
        break;
      }
      case EventKind::PlanExhausted:
        if (m_said_done) {
          Proposal p;
          p.status = Proposal::Status::GiveUp;
          p.note = "the model said the task is done, but the goal does not hold";
          return p;
        }
        break;
      default: break;
    }
    // The transcript keeps each failed step with its error sentence, as CAPE's growing prompt does.
    std::vector<engine::ExecutedStep> history = view.history;
    for (std::size_t i = 0; i < history.size(); ++i) {
      if (auto it = m_errors.find(i); it != m_errors.end()) history[i].reason = it->second;
    }
    return ask_next_action(
        view, "next step", [&] { return build_cape_request(*m_lib, g, history, error); },
        [&](const std::string&, const std::string& problem) { error = problem; }, m_said_done);
  }

 private:
  bool m_said_done = false;
  std::map<std::size_t, std::string> m_errors;  // history index -> the error sentence of that failed step
};

}  // namespace

MethodPtr make_cape(std::string name, std::shared_ptr<LlmBackend> b, LlmMethodOptions o, LibraryPtr lib) {
  return std::make_unique<Cape>(std::move(name), std::move(b), std::move(o), std::move(lib));
}

}  // namespace t2r::llm::detail
