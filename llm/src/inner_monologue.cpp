#include "llm_method.hpp"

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

// Inner Monologue: a closed-loop dialogue of actions, their outcomes, scene descriptions and the human's remarks.
class InnerMonologue : public LlmMethod {
 public:
  using LlmMethod::LlmMethod;

  Proposal react(const EpisodeView& view, const Event& event) override {
    const GroundedTask& g = view.task;
    switch (event.kind) {
      case EventKind::Start: m_dialogue = {"Scene: " + describe_scene(g, view.state)}; break;
      case EventKind::StepDone:
        m_dialogue.push_back("Robot: " + engine::call_name(g, event.step));
        m_dialogue.push_back("Success.");
        m_dialogue.push_back("Scene: " + describe_scene(g, view.state));
        break;
      case EventKind::StepFailed:
        m_dialogue.push_back("Robot: " + engine::call_name(g, event.step));
        m_dialogue.push_back(
            fmt::format("Failure: {} could not be done{}.", engine::call_name(g, event.step),
                        event.unsatisfied.empty()
                            ? std::string()
                            : " (" + fmt::format("{}", fmt::join(event.unsatisfied, ", ")) + " did not hold)"));
        break;
      case EventKind::Change:
        m_dialogue.push_back("Human: " + event.change_text);
        m_dialogue.push_back("Scene: " + describe_scene(g, view.state));
        break;
      case EventKind::PlanExhausted:
        if (m_said_done) {
          Proposal p;
          p.status = Proposal::Status::GiveUp;
          p.note = "the model said the task is done, but the goal does not hold";
          return p;
        }
        break;
    }
    if (m_dialogue.size() > m_opt.max_dialogue_lines) {
      m_dialogue.erase(m_dialogue.begin(), m_dialogue.end() - static_cast<std::ptrdiff_t>(m_opt.max_dialogue_lines));
    }
    return ask_next_action(
        view, "next action", [&] { return build_innermono_request(*m_lib, g, m_dialogue); },
        [&](const std::string& reply, const std::string& problem) {
          m_dialogue.push_back("Robot: " + reply);
          m_dialogue.push_back("Failure: " + problem);
        },
        m_said_done);
  }

 private:
  std::vector<std::string> m_dialogue;
  bool m_said_done = false;
};

}  // namespace

MethodPtr make_inner_monologue(std::string name, std::shared_ptr<LlmBackend> b, LlmMethodOptions o, LibraryPtr lib) {
  return std::make_unique<InnerMonologue>(std::move(name), std::move(b), std::move(o), std::move(lib));
}

}  // namespace t2r::llm::detail
