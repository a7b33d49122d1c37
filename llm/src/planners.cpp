#include "t2r/llm/planners.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "t2r/domain/names.hpp"
#include "t2r/engine/plan_verifier.hpp"
#include "t2r/engine/search/search.hpp"
#include "t2r/llm/offline_prompt.hpp"
#include "t2r/llm/prior_methods.hpp"
#include "t2r/llm/replanning_prompt.hpp"
#include "t2r/translators/reply_parser.hpp"

namespace t2r::llm {

using engine::ActionCall;
using engine::EpisodeView;
using engine::Event;
using engine::EventKind;
using engine::GroundedTask;
using engine::Proposal;
using engine::State;

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

bool says_done(const std::string& reply) {
  std::string l = domain::to_lower(reply);
  std::size_t b = l.find_first_not_of(" \t\r\n*`>\"'");
  return b != std::string::npos && l.compare(b, 4, "done") == 0;
}

// Diagnostics as plain sentences for a model: no byte positions, the notes appended.
std::string plain(const domain::Diagnostics& ds) {
  std::string s;
  for (const auto& d : ds) {
    if (d.severity != domain::Severity::Error) continue;
    if (!s.empty()) s += "\n";
    s += d.message;
    for (const auto& n : d.notes) s += " (" + n.message + ")";
    s += ".";
  }
  return s;
}

// A call that failed after the transport's retries ends the reaction; the episode records why.
void set_external_error(Proposal& p, const ChatResult& r) {
  p.status = Proposal::Status::ExternalError;
  p.note = fmt::format("{} [{}]: {}", to_string(r.status), r.code, r.error);
}

struct Checked {
  bool parsed = false;           // a plan was found in the reply
  bool resolved = false;         // every step of it names an operation and objects that exist
  bool valid = false;            // every step resolved and the plan verified
  std::vector<ActionCall> plan;  // the steps that resolved
  std::vector<std::vector<ActionCall>> intermediate;
  std::string verdict;
};

// The next action from a reply ("Done" = none), retried with the parser's or verifier's finding as feedback.
struct NextAction {
  bool done = false;
  bool ok = false;
  ActionCall action;
  std::string problem;
};

NextAction read_action(const std::string& reply, const EpisodeView& view) {
  NextAction n;
  if (says_done(reply)) {
    n.done = n.ok = true;
    return n;
  }
  auto parsed = translators::parse_reply(domain::make_source("reply", reply), view.task.task());
  if (!parsed) {
    n.problem = plain(parsed.diagnostics());
    return n;
  }
  if (parsed->plan.steps.empty()) {
    n.done = n.ok = true;
    return n;
  }
  n.ok = true;
  n.action = {parsed->plan.steps.front().schema, parsed->plan.steps.front().args};
  return n;
}

// The step check with its time added to `seconds` (empty stays empty).
engine::StepCheck timed(const engine::StepCheck& check, double& seconds) {
  if (!check) return {};
  return [&check, &seconds](const State& s, engine::ActionId a) {
    auto t0 = Clock::now();
    auto r = check(s, a);
    seconds += since(t0);
    return r;
  };
}

class LlmMethod : public engine::Method {
 public:
  LlmMethod(std::string name, std::shared_ptr<LlmBackend> backend, LlmMethodOptions options, PromptLibrary lib)
      : m_name(std::move(name)), m_backend(std::move(backend)), m_opt(std::move(options)), m_lib(std::move(lib)) {}

  std::string name() const override { return m_name; }
  std::string describe() const override { return m_name + " on " + m_backend->describe(); }

 protected:
  ChatResult call(const ChatRequest& req, const std::string& purpose, Proposal& p) {
    auto t0 = Clock::now();
    ChatResult r = m_backend->complete(req);
    double secs = since(t0);
    ++p.counters.llm_calls;
    p.counters.prompt_tokens += static_cast<std::uint64_t>(std::max<std::int64_t>(0, r.usage.prompt));
    p.counters.completion_tokens += static_cast<std::uint64_t>(std::max<std::int64_t>(0, r.usage.completion));
    p.counters.prompting_seconds += secs;
    engine::Exchange ex;
    ex.purpose = purpose;
    ex.prompt = render_messages(req);
    ex.reply = r.ok() ? r.content : fmt::format("error[{}]: {}", r.code, r.error);
    ex.prompt_tokens = static_cast<std::uint64_t>(std::max<std::int64_t>(0, r.usage.prompt));
    ex.completion_tokens = static_cast<std::uint64_t>(std::max<std::int64_t>(0, r.usage.completion));
    ex.seconds = secs;
    p.exchanges.push_back(std::move(ex));
    return r;
  }

  Checked check_reply(const std::string& reply, const EpisodeView& view, Proposal& p) {
    auto t0 = Clock::now();
    Checked c;
    const auto& task = view.task.task();
    auto file = domain::make_source("reply", reply);
    auto text = translators::extract_reply_plan(file, task);
    if (!text) {
      c.verdict = plain(text.diagnostics());
      p.counters.verification_seconds += since(t0);
      return c;
    }
    c.parsed = true;
    domain::Diagnostics ds;
    translators::Plan plan = translators::resolve_plan_partially(text->plan, task, ds);
    std::vector<domain::SourceRange> ranges;
    for (const auto& st : plan.steps) {
      c.plan.push_back({st.schema, st.args});
      ranges.push_back(st.range);
    }
    for (const auto& inter : text->intermediate) {
      auto r = translators::resolve_plan(inter, task);
      if (!r) continue;
      std::vector<ActionCall> calls;
      for (const auto& st : r->steps) calls.push_back({st.schema, st.args});
      c.intermediate.push_back(std::move(calls));
    }
    c.resolved = plan.steps.size() == text->plan.steps.size();
    // Simulated as it will execute: symbolically and, in a scene, with the motion checks.
    engine::VerifyOptions vo;
    vo.require_declared = m_opt.require_declared;
    double motion = 0;  // counted by the episode's motion time, so not again as verification
    vo.validation.check = timed(m_opt.world_check, motion);
    engine::Verification v = engine::verify_plan(view.task, view.state, c.plan, vo, &ranges);
    c.valid = c.resolved && v.valid();
    std::string names = plain(ds);
    c.verdict = names.empty() ? v.text : names + "\n" + v.text;
    p.counters.verification_seconds += since(t0) - motion;
    return c;
  }

  // Ask, parse, verify; send rejected plans back for at most repair_rounds rounds. Still rejected after them, the
  // episode ends (Rejected): no rejected plan is executed. With repair_rounds 0 (the paper's behaviour) the proposal
  // runs as proposed, minus steps naming what does not exist, and says so; with no plan at all, `fallback`.
  Proposal propose_verified(ChatRequest req, const std::string& purpose, const EpisodeView& view,
                            Proposal::Status fallback) {
    Proposal p;
    for (std::size_t round = 0;; ++round) {
      ChatResult r = call(req, round == 0 ? purpose : fmt::format("repair {}", round), p);
      if (!r.ok()) {
        if (retryable_by_planner(r.status) && round < m_opt.repair_rounds) {
          ++p.counters.repair_rounds;
          continue;
        }
        set_external_error(p, r);
        return p;
      }
      Checked c = check_reply(r.content, view, p);
      if (c.valid) {
        p.status = Proposal::Status::NewPlan;
        p.plan = std::move(c.plan);
        p.intermediate = std::move(c.intermediate);
        return p;
      }
      ++p.counters.rejected_plans;
      if (round < m_opt.repair_rounds) {
        ++p.counters.repair_rounds;
        req = build_repair_request(m_lib, req, r.content, c.verdict);
        continue;
      }
      return unverified(std::move(c), fallback, std::move(p));
    }
  }

  // Out of repair rounds with a plan the verifier rejects.
  Proposal unverified(Checked c, Proposal::Status fallback, Proposal p) const {
    p.malformed = !c.parsed || !c.resolved;
    if (m_opt.repair_rounds > 0) {
      p.status = Proposal::Status::Rejected;
      p.plan = std::move(c.plan);
      p.note = fmt::format("still rejected after {} repair round{}: {}", m_opt.repair_rounds,
                           m_opt.repair_rounds == 1 ? "" : "s", c.verdict);
      return p;
    }
    if (c.parsed) {
      p.status = Proposal::Status::NewPlan;
      p.plan = std::move(c.plan);
      p.intermediate = std::move(c.intermediate);
      p.note = "executed unverified (--repair-rounds 0): " + c.verdict;
    } else {
      p.status = fallback;
      p.note = c.verdict;
    }
    return p;
  }

  // The closed-loop methods' step: ask for the next action; a reply that names none goes back as feedback
  // (`feedback(reply, problem)`) for at most repair_rounds more calls. `said_done`: the model says the task is done.
  template <class Build, class Feedback>
  Proposal ask_next_action(const EpisodeView& view, const char* purpose, Build build, Feedback feedback,
                           bool& said_done) {
    Proposal p;
    for (std::size_t round = 0;; ++round) {
      ChatResult r = call(build(), purpose, p);
      if (!r.ok()) {
        set_external_error(p, r);
        return p;
      }
      NextAction n = read_action(r.content, view);
      if (n.ok) {
        said_done = n.done;
        p.status = Proposal::Status::NewPlan;
        if (!n.done) p.plan = {n.action};
        return p;
      }
      ++p.counters.rejected_plans;
      feedback(r.content, n.problem);
      if (round >= m_opt.repair_rounds) {
        p.status = Proposal::Status::GiveUp;
        p.malformed = true;
        p.note = n.problem;
        return p;
      }
      ++p.counters.repair_rounds;
    }
  }

  std::string m_name;
  std::shared_ptr<LlmBackend> m_backend;
  LlmMethodOptions m_opt;
  PromptLibrary m_lib;
};

// Text2Reaction and its variants: Off-Planner on Start, On-Planner on Change.
class Text2Reaction : public LlmMethod {
 public:
  enum class Offline { Llm, ErroneousOptimal };
  Text2Reaction(std::string name, std::shared_ptr<LlmBackend> b, LlmMethodOptions o, PromptLibrary lib, Variant v,
                Offline offline, bool online)
      : LlmMethod(std::move(name), std::move(b), std::move(o), std::move(lib)),
        m_variant(v),
        m_offline(offline),
        m_online(online) {}

  Proposal react(const EpisodeView& view, const Event& event) override {
    switch (event.kind) {
      case EventKind::Start:
        if (m_offline == Offline::ErroneousOptimal) return erroneous_optimal(view);
        return propose_verified(build_offline_request(m_lib, view.task), "off-planner", view, Proposal::Status::GiveUp);
      case EventKind::Change:
      case EventKind::StepFailed:
      case EventKind::PlanExhausted: {
        if (!m_online) return {};
        return propose_verified(build_replanning_request(m_lib, replanning_input(view, event), m_variant), "on-planner",
                                view, Proposal::Status::KeepPlan);
      }
      default: return {};
    }
  }

  // The On-Planner's feedback: a change, a failed step (in the verifier's words), or a plan that ran out short of
  // the goal.
  // Memory keeps the changes seen so far, so that the Process shows them where they happened.
  ReplanningInput replanning_input(const EpisodeView& view, const Event& event) {
    ReplanningInput in{view.task, view.state, view.history, view.memory.plan(), event.change_text, {}, m_seen_changes};
    if (event.kind == EventKind::Change) m_seen_changes.emplace_back(view.history.size(), event.change_text);
    for (const auto* c : event.changes) in.changes.push_back(*c);
    if (event.kind == EventKind::StepFailed && !view.history.empty())
      in.change_text = failure_feedback(m_lib, view.task, view.history.back());
    if (event.kind == EventKind::PlanExhausted) in.change_text = m_lib.get("plan_finished");
    return in;
  }

  Proposal replan(const EpisodeView& view, const Event& event) { return react(view, event); }

 protected:
  Proposal erroneous_optimal(const EpisodeView& view) {
    Proposal p;
    auto t0 = Clock::now();
    engine::search::SearchOptions opt;
    opt.time_limit_seconds = 30;
    double motion = 0;  // the episode's motion time, not planning
    engine::StepCheck check = timed(m_opt.world_check, motion);
    if (check) {
      opt.action_filter = [&check](const engine::State& s, engine::ActionId a) {
        return check(s, a).status != engine::StepCheckResult::Status::Failed;
      };
    }
    auto r = engine::search::plan_from(view.task, view.state, opt);
    p.counters.planning_seconds += since(t0) - motion;
    if (!r.solved()) {
      p.status = Proposal::Status::GiveUp;
      p.note = "no ground-truth plan: " + r.message(opt);
      return p;
    }
    p.judged = false;  // handed to the method, not generated by it
    for (auto a : r.plan) p.plan.push_back({view.task.action(a).schema, view.task.action(a).args});
    if (!p.plan.empty() && view.task.num_actions() > 1) {
      std::mt19937_64 rng(m_opt.seed);
      std::size_t at = std::uniform_int_distribution<std::size_t>(0, p.plan.size() - 1)(rng);
      for (int tries = 0; tries < 64; ++tries) {
        std::size_t pick = std::uniform_int_distribution<std::size_t>(0, view.task.num_actions() - 1)(rng);
        const auto& a = view.task.action(domain::ActionId{static_cast<std::uint32_t>(pick)});
        if (a.schema == p.plan[at].schema && a.args == p.plan[at].args) continue;
        p.plan[at] = {a.schema, a.args};
        break;
      }
    }
    p.status = Proposal::Status::NewPlan;
    return p;
  }

  Variant m_variant;
  Offline m_offline;
  bool m_online;
  std::vector<std::pair<std::size_t, std::string>> m_seen_changes;
};

// Tree-of-Thought over the three-hop steps: b candidates per step, value votes, the best kept (breadth-first).
class TreeOfThought : public Text2Reaction {
 public:
  TreeOfThought(std::shared_ptr<LlmBackend> b, LlmMethodOptions o, PromptLibrary lib)
      : Text2Reaction("tot", std::move(b), std::move(o), std::move(lib), Variant::Full, Offline::Llm, true) {}

  Proposal react(const EpisodeView& view, const Event& event) override {
    if (event.kind == EventKind::Start || event.kind == EventKind::StepDone) return Text2Reaction::react(view, event);
    ChatRequest base = build_replanning_request(m_lib, replanning_input(view, event), Variant::Full);
    Proposal p;
    std::vector<std::string> thoughts;
    std::string winner;
    for (std::size_t depth = 1; depth <= m_opt.tot_depth + 1; ++depth) {
      bool final_level = depth == m_opt.tot_depth + 1;
      std::vector<std::string> cands;
      for (std::size_t k = 0; k < std::max<std::size_t>(1, m_opt.tot_breadth); ++k) {
        ChatResult r = call(build_tot_propose_request(m_lib, base, thoughts, final_level ? 0 : depth, k),
                            fmt::format("tot propose {}.{}", depth, k + 1), p);
        if (!r.ok()) {
          set_external_error(p, r);
          return p;
        }
        cands.push_back(r.content);
      }
      std::vector<std::size_t> votes(cands.size(), 0);
      for (std::size_t v = 0; v < m_opt.tot_votes; ++v) {
        ChatResult r =
            call(build_tot_vote_request(m_lib, base, thoughts, cands), fmt::format("tot vote {}.{}", depth, v + 1), p);
        if (!r.ok()) continue;
        std::size_t pos = r.content.find_first_of("0123456789");
        if (pos == std::string::npos) continue;
        std::size_t n = static_cast<std::size_t>(std::stoul(r.content.substr(pos, 3)));
        if (n >= 1 && n <= votes.size()) ++votes[n - 1];
      }
      std::size_t best = static_cast<std::size_t>(std::max_element(votes.begin(), votes.end()) - votes.begin());
      if (final_level) {
        winner = cands[best];
      } else {
        thoughts.push_back(cands[best]);
      }
    }
    std::string reply = winner;
    ChatRequest req = base;
    if (!thoughts.empty())
      req.messages.push_back({"assistant", fmt::format("{}\n{}", fmt::join(thoughts, "\n"), winner)});
    for (std::size_t round = 0;; ++round) {
      Checked c = check_reply(reply, view, p);
      if (c.valid) {
        p.status = Proposal::Status::NewPlan;
        p.plan = std::move(c.plan);
        p.intermediate = std::move(c.intermediate);
        return p;
      }
      if (round >= m_opt.repair_rounds) {
        ++p.counters.rejected_plans;
        return unverified(std::move(c), Proposal::Status::KeepPlan, std::move(p));
      }
      ++p.counters.rejected_plans;
      ++p.counters.repair_rounds;
      req = build_repair_request(m_lib, req, reply, c.verdict);
      ChatResult r = call(req, fmt::format("repair {}", round + 1), p);
      if (!r.ok()) {
        set_external_error(p, r);
        return p;
      }
      reply = r.content;
    }
  }
};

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
        view, "next action", [&] { return build_innermono_request(m_lib, g, m_dialogue); },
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
                    : cape_error(m_lib, g, event.step, lits);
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
        view, "next step", [&] { return build_cape_request(m_lib, g, history, error); },
        [&](const std::string&, const std::string& problem) { error = problem; }, m_said_done);
  }

 private:
  bool m_said_done = false;
  std::map<std::size_t, std::string> m_errors;  // history index -> the error sentence of that failed step
};

class ProgPrompt : public LlmMethod {
 public:
  using LlmMethod::LlmMethod;

  Proposal react(const EpisodeView& view, const Event& event) override {
    Proposal p;
    if (event.kind == EventKind::Start) {
      ChatResult r = call(build_progprompt_request(m_lib, view.task), "plan program", p);
      if (!r.ok()) {
        set_external_error(p, r);
        return p;
      }
      auto t0 = Clock::now();
      auto prog = parse_program(domain::make_source("program", r.content), view.task.task());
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
  // LLM call), later ones cannot be known yet.
  void materialise(const EpisodeView& view, Proposal& p) {
    std::vector<ActionCall> plan;
    m_next_action.reset();
    std::size_t i = m_pc;
    std::optional<ActionCall> recovery;
    for (; i < m_program.statements.size(); ++i) {
      const auto& st = m_program.statements[i];
      if (st.kind == ProgramStatement::Kind::Action) break;
      if (m_guards_checked || recovery) continue;
      bool holds = true;
      if (m_opt.llm_asserts) {
        ChatResult r = call(build_assert_request(m_lib, view.task, view.state, st.text), "assert", p);
        holds = r.ok() && domain::to_lower(r.content).find("true") != std::string::npos;
      } else {
        holds = std::all_of(st.condition.begin(), st.condition.end(),
                            [&](const auto& l) { return view.task.holds(l, view.state); });
      }
      if (!holds && st.has_recovery) recovery = st.action;
    }
    m_guards_checked = true;
    if (recovery) {
      plan.push_back(*recovery);
      m_recovering = true;
    }
    if (i < m_program.statements.size()) m_next_action = i;
    for (std::size_t k = i; k < m_program.statements.size(); ++k) {
      if (m_program.statements[k].kind == ProgramStatement::Kind::Action)
        plan.push_back(m_program.statements[k].action);
    }
    p.status = Proposal::Status::NewPlan;
    p.plan = std::move(plan);
  }

  Program m_program;
  std::size_t m_pc = 0;
  std::optional<std::size_t> m_next_action;
  bool m_recovering = false;
  bool m_guards_checked = false;
};

}  // namespace

const std::vector<std::string>& llm_method_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {"text2reaction"};
    for (const auto& v : variant_names()) {
      if (v != "full") n.push_back(v);
    }
    for (const char* m : {"ours-no-online", "ours-err-offline", "innermono", "progprompt", "cape", "tot"}) {
      n.emplace_back(m);
    }
    return n;
  }();
  return names;
}

std::unique_ptr<engine::Method> make_llm_method(const std::string& name, std::shared_ptr<LlmBackend> backend,
                                                const LlmMethodOptions& options, std::string* error) {
  auto fail = [&](std::string why) -> std::unique_ptr<engine::Method> {
    if (error) *error = std::move(why);
    return nullptr;
  };
  if (!backend) return fail("no LLM backend");
  auto known = llm_method_names();
  if (std::find(known.begin(), known.end(), name) == known.end()) {
    return fail(fmt::format("unknown LLM method '{}'{}", name,
                            domain::did_you_mean(domain::suggest(name, known)).empty()
                                ? std::string()
                                : ": " + domain::did_you_mean(domain::suggest(name, known))));
  }
  auto lib = PromptLibrary::load(options.prompts_dir);
  if (!lib) return fail(domain::render(lib.diagnostics()));
  using T = Text2Reaction;
  if (name == "ours-no-online")
    return std::make_unique<T>(name, backend, options, std::move(*lib), Variant::Full, T::Offline::Llm, false);
  if (name == "ours-err-offline")
    return std::make_unique<T>(name, backend, options, std::move(*lib), Variant::Full, T::Offline::ErroneousOptimal,
                               true);
  if (name == "innermono") return std::make_unique<InnerMonologue>(name, backend, options, std::move(*lib));
  if (name == "cape") return std::make_unique<Cape>(name, backend, options, std::move(*lib));
  if (name == "progprompt") return std::make_unique<ProgPrompt>(name, backend, options, std::move(*lib));
  if (name == "tot") return std::make_unique<TreeOfThought>(backend, options, std::move(*lib));
  auto v = parse_variant(name);
  return std::make_unique<T>(name, backend, options, std::move(*lib), v.value_or(Variant::Full), T::Offline::Llm, true);
}

}  // namespace t2r::llm
