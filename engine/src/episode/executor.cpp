#include "t2r/engine/episode/executor.hpp"

#include <chrono>

#include <fmt/format.h>

namespace t2r::engine {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

class Episode {
 public:
  Episode(const GroundedTask& task, Method& method, const EpisodeOptions& options)
      : m_task(task),
        m_method(method),
        m_options(options),
        m_state(task.initial_state()),
        m_fired(task.task().interferences().size(), false) {}

  EpisodeResult run() {
    auto t0 = Clock::now();
    react(Event{EventKind::Start, {}, {}, {}, {}, {}}, "start");
    while (!m_done) {
      fire_interferences();
      if (m_done) break;
      bool goal = m_task.is_goal(m_state);
      if (goal && (m_options.stop_when_goal_reached || m_memory.empty())) {
        finish("goal reached");
        break;
      }
      if (m_memory.empty()) {
        react(Event{EventKind::PlanExhausted, {}, {}, {}, {}, {}}, "plan exhausted");
        if (m_done) break;
        if (m_memory.empty()) {
          finish(goal ? "goal reached" : "plan exhausted");
          break;
        }
      }
      if (m_result.actions >= m_options.step_limit) {
        finish("step limit");
        break;
      }
      execute_next();
    }
    m_result.success = m_task.is_goal(m_state);
    m_result.final_state = m_state;
    m_result.plans = m_memory.versions();
    m_result.seconds = seconds_since(t0);
    return std::move(m_result);
  }

 private:
  void finish(std::string reason) {
    m_done = true;
    m_result.end_reason = reason;
    TraceEntry e;
    e.kind = TraceEntry::Kind::End;
    e.executed = m_result.actions;
    e.text = std::move(reason);
    m_result.trace.push_back(std::move(e));
  }

  void react(const Event& event, const std::string& reason) {
    if (m_done) return;
    if (m_result.reactions >= m_options.reaction_limit) {
      finish("reaction limit");
      return;
    }
    ++m_result.reactions;
    EpisodeView view{m_task, m_state, m_history, m_memory};
    Proposal p = m_method.react(view, event);
    m_result.counters += p.counters;
    if (p.malformed) not_executable();
    switch (p.status) {
      case Proposal::Status::KeepPlan:
        if (!p.exchanges.empty()) {  // a call that kept the plan is still part of the trace
          TraceEntry e;
          e.kind = TraceEntry::Kind::Plan;
          e.executed = m_result.actions;
          e.text = reason + " (plan kept)";
          e.plan = m_memory.plan();
          e.exchanges = std::move(p.exchanges);
          m_result.trace.push_back(std::move(e));
        }
        break;
      case Proposal::Status::NewPlan: {
        TraceEntry e;
        e.kind = TraceEntry::Kind::Plan;
        e.executed = m_result.actions;
        e.text = reason;
        e.plan = p.plan;
        e.intermediate = p.intermediate;
        e.exchanges = std::move(p.exchanges);
        if (!p.note.empty()) e.details.push_back(p.note);
        if (p.judged) {
          std::string why = judge(p.plan);
          if (!why.empty()) {
            not_executable();
            e.details.push_back("not executable when generated: " + why);
          }
        }
        m_result.trace.push_back(std::move(e));
        m_memory.store(m_result.actions, reason, std::move(p.plan), std::move(p.intermediate));
        break;
      }
      case Proposal::Status::GiveUp: finish("gave up: " + p.note); break;
      case Proposal::Status::Rejected: {
        // No rejected plan is executed: the episode ends, counted as a failure and as not executable.
        TraceEntry e;
        e.kind = TraceEntry::Kind::Plan;
        e.executed = m_result.actions;
        e.text = reason + " (rejected)";
        e.plan = p.plan;
        e.details.push_back(p.note);
        e.exchanges = std::move(p.exchanges);
        m_result.trace.push_back(std::move(e));
        m_result.executable = false;
        finish("rejected: " + p.note);
        break;
      }
      case Proposal::Status::ExternalError:
        // The method never produced a plan that ran to its end; counting the episode executable would report a
        // perfect executability rate for a run whose endpoint was down.
        m_result.external_error = true;
        m_result.executable = false;
        finish("external error: " + p.note);
        break;
    }
  }

  void not_executable() {
    m_result.executable = false;
    ++m_result.inexecutable_plans;
  }

  // Why a generated plan is not executable from the state it is generated in ("" when it is): a step that fails in
  // simulation (symbolic, then the step check), or no step at all while the goal does not hold.
  std::string judge(const std::vector<ActionCall>& plan) const {
    if (plan.empty()) return m_task.is_goal(m_state) ? "" : "the plan is empty but the goal does not hold";
    ValidationOptions vo;
    vo.check = m_options.check;
    ValidationResult r = validate_plan(m_task, m_state, plan, vo);
    if (r.verdict != PlanVerdict::StepFailed) return "";
    const StepFailure& f = r.failure;
    return fmt::format("step {}, {}: {}", f.step + 1, f.action,
                       f.unsatisfied.empty() ? f.check_reason : unsatisfied_text(f.unsatisfied));
  }

  void fire_interferences() {
    const auto& all = m_task.task().interferences();
    std::vector<std::size_t> firing;
    for (std::size_t i = 0; i < all.size(); ++i) {
      if (!m_fired[i] && trigger_fires(m_task, all[i], m_result.actions, m_state)) firing.push_back(i);
    }
    if (firing.empty()) return;
    if (m_options.one_change_at_a_time) {
      for (std::size_t i : firing) deliver({i});
    } else {
      deliver(firing);
    }
  }

  void deliver(const std::vector<std::size_t>& group) {
    const auto& all = m_task.task().interferences();
    Event ev;
    ev.kind = EventKind::Change;
    std::string names;
    for (std::size_t i : group) {
      m_fired[i] = true;
      const auto& inter = all[i];
      State before = m_state;
      TraceEntry e;
      e.kind = TraceEntry::Kind::Change;
      e.executed = m_result.actions;
      e.text = describe_change(m_task, inter);
      for (const auto& ed : inter.edits) e.details.push_back(m_task.task().to_string(ed));
      for (const auto& unknown : apply_interference(m_task, inter, m_state))
        e.details.push_back("not in the model, ignored: " + m_task.task().to_string(unknown));
      ChangeRecord rec;
      rec.name = inter.name;
      rec.sentence = e.text;
      rec.at_step = m_result.actions;
      rec.suite_label = inter.label;
      rec.unseen = inter.unseen;
      rec.engine = classify_change(m_task, before, m_state, m_memory.plan(), m_options.cost_to_go);
      m_result.changes.push_back(std::move(rec));
      if (!ev.change_text.empty()) ev.change_text += " ";
      ev.change_text += e.text;
      ev.changes.push_back(&inter);
      names += names.empty() ? inter.name : ", " + inter.name;
      m_result.trace.push_back(std::move(e));
    }
    react(ev, "change: " + names);
  }

  void execute_next() {
    ActionCall call = m_memory.next();
    m_memory.pop_front();
    ++m_result.actions;
    TraceEntry e;
    e.kind = TraceEntry::Kind::Step;
    e.executed = m_result.actions - 1;
    e.text = call_name(m_task, call);
    ActionId id = m_task.find_action(call.schema, call.args, m_state);
    std::vector<std::string> unsatisfied;
    std::string reason;
    bool ok = id.valid() && m_task.is_applicable(id, m_state);
    if (!ok) {
      std::vector<GroundLiteral> ignored;
      unsatisfied_preconditions(m_task, call, m_state, unsatisfied, ignored);
    } else if (m_options.check) {
      auto t0 = Clock::now();
      StepCheckResult c = m_options.check(m_state, id);
      m_result.check_seconds += seconds_since(t0);
      if (c.status == StepCheckResult::Status::Failed) {
        ok = false;
        reason = c.reason;
      }
    }
    if (ok) {
      m_task.apply(m_task.action(id), m_state, m_state);
      m_result.cost += m_task.action(id).cost;
    } else {
      ++m_result.failed_actions;
      e.details = unsatisfied;
      if (!reason.empty()) e.details.push_back(reason);
    }
    e.ok = ok;
    m_result.trace.push_back(std::move(e));
    std::string why = ok ? std::string() : !unsatisfied.empty() ? unsatisfied_text(unsatisfied) : reason;
    if (!ok && why.empty()) why = "it is not an action of the task";
    m_history.push_back({call, ok, why});
    if (!ok && m_result.failed_actions >= m_options.failure_limit) {
      finish("too many failed actions");
      return;
    }
    Event ev;
    ev.kind = ok ? EventKind::StepDone : EventKind::StepFailed;
    ev.step = call;
    ev.unsatisfied = std::move(unsatisfied);
    ev.failure_reason = std::move(reason);
    react(ev, ok ? "step done" : "step failed");
  }

  const GroundedTask& m_task;
  Method& m_method;
  const EpisodeOptions& m_options;
  State m_state;
  std::vector<bool> m_fired;
  std::vector<ExecutedStep> m_history;
  Memory m_memory;
  EpisodeResult m_result;
  bool m_done = false;
};

}  // namespace

EpisodeResult run_episode(const GroundedTask& task, Method& method, const EpisodeOptions& options) {
  return Episode(task, method, options).run();
}

}  // namespace t2r::engine
