#include "llm_method.hpp"

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "t2r/domain/names.hpp"
#include "t2r/llm/prior_methods.hpp"
#include "t2r/llm/program_run.hpp"
#include "t2r/translators/program_reader.hpp"

namespace t2r::llm::detail {

using engine::ActionCall;
using engine::EpisodeView;
using engine::Event;
using engine::EventKind;
using engine::Proposal;

namespace {

// ProgPrompt: one plan program at the start, its asserts checked before the action they guard.
class ProgPrompt : public LlmMethod {
 public:
  using LlmMethod::LlmMethod;

  Proposal react(const EpisodeView& view, const Event& event) override {
    Proposal p;
    if (event.kind == EventKind::Start) {
      ChatResult r = call(build_progprompt_request(*m_lib, view.task), "plan program", p);
      if (!r.ok()) {
        set_external_error(p, r);
        return p;
      }
      auto t0 = Clock::now();
      auto prog = translators::parse_program(domain::make_source("program", r.content), view.task.task());
      p.counters.verification_seconds += since(t0);
      if (!prog) {
        p.status = Proposal::Status::GiveUp;
        p.malformed = true;
        p.note = plain(prog.diagnostics());
        return p;
      }
      // Lines naming what does not exist were skipped, as ProgPrompt does: the program is not executable as written.
      for (const auto& d : prog.diagnostics()) p.malformed = p.malformed || d.code == "W320";
      m_program = std::move(prog.value());
      m_pc = 0;
    } else if (event.kind == EventKind::StepDone || event.kind == EventKind::StepFailed) {
      if (m_recovering) {
        m_recovering = false;  // the else: line ran; the program continues with the guarded action
      } else if (m_next_action) {
        m_pc = *m_next_action + 1;
        m_guards_checked = false;
      }
    } else if (event.kind == EventKind::Change) {
      // The asserts guard the next action when it is about to run: a change just before it is checked again.
      if (!m_recovering) m_guards_checked = false;
    } else if (event.kind == EventKind::PlanExhausted) {
      return p;
    }
    materialise(view, p);
    p.judged = event.kind == EventKind::Start;  // the program is generated once; later plans are its continuation
    return p;
  }

 private:
  // The rest of the program as a plan: the asserts guarding the next action are checked now (by the simulator or an
  // LLM call, next_stretch), later ones cannot be known yet.
  void materialise(const EpisodeView& view, Proposal& p) {
    AssertHolds holds;
    if (!m_guards_checked) {
      holds = [&](const translators::ProgramStatement& st) {
        if (!m_opt.llm_asserts)
          return std::all_of(st.condition.begin(), st.condition.end(),
                             [&](const auto& l) { return view.task.holds(l, view.state); });
        ChatResult r = call(build_assert_request(*m_lib, view.task, view.state, st.text), "assert", p);
        return r.ok() && domain::to_lower(r.content).find("true") != std::string::npos;
      };
    }
    ProgramStretch stretch = next_stretch(m_program, m_pc, holds);
    m_guards_checked = true;
    std::vector<ActionCall> plan;
    if (stretch.recovery) {
      const auto& st = m_program.statements[*stretch.recovery];
      plan.push_back({st.action.schema, st.action.args});
      m_recovering = true;
    }
    m_next_action.reset();
    if (stretch.action < m_program.statements.size()) m_next_action = stretch.action;
    for (std::size_t k = stretch.action; k < m_program.statements.size(); ++k) {
      if (m_program.statements[k].kind == translators::ProgramStatement::Kind::Action)
        plan.push_back({m_program.statements[k].action.schema, m_program.statements[k].action.args});
    }
    p.status = Proposal::Status::NewPlan;
    p.plan = std::move(plan);
  }

  translators::Program m_program;
  std::size_t m_pc = 0;
  std::optional<std::size_t> m_next_action;
  bool m_recovering = false;
  bool m_guards_checked = false;
};

}  // namespace

MethodPtr make_progprompt(std::string name, std::shared_ptr<LlmBackend> b, LlmMethodOptions o, LibraryPtr lib) {
  return std::make_unique<ProgPrompt>(std::move(name), std::move(b), std::move(o), std::move(lib));
}

}  // namespace t2r::llm::detail
