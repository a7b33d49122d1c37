#include "t2r/llm/oracle_backend.hpp"

#include <algorithm>
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "t2r/domain/names.hpp"
#include "t2r/engine/motion/feasibility.hpp"
#include "t2r/engine/search/search.hpp"
#include "t2r/engine/validator.hpp"
#include "t2r/llm/backend_config.hpp"
#include "t2r/llm/error_codes.hpp"
#include "t2r/llm/offline_prompt.hpp"
#include "t2r/llm/oracle_reading.hpp"
#include "t2r/llm/replanning_prompt.hpp"

namespace t2r::llm {

using engine::ActionCall;
using engine::GroundedTask;
using engine::State;

namespace {

std::string plan_line(const GroundedTask& g, const std::vector<ActionCall>& p) {
  return p.empty() ? std::string("[]") : render_actions(g, p);
}

struct Planned {
  bool solved = false;
  std::vector<ActionCall> plan;
  std::string message;
};

Planned plan_from(const GroundedTask& g, const State& s, const OracleOptions& o, const engine::StepCheck& world) {
  engine::search::SearchOptions opt;
  opt.action_filter = engine::action_filter_of(world);
  opt.algorithm = engine::search::SearchAlgorithm::AStar;
  opt.heuristic = engine::search::HeuristicKind::LmCut;
  opt.time_limit_seconds = o.time_limit_seconds;
  opt.node_limit = o.node_limit;
  auto r = engine::search::plan_from(g, s, opt);
  Planned out;
  out.solved = r.solved();
  out.message = r.message(opt);
  for (auto a : r.plan) out.plan.push_back({g.action(a).schema, g.action(a).args});
  return out;
}

bool same(const ActionCall& a, const ActionCall& b) { return a.schema == b.schema && a.args == b.args; }

// Calls of `a` not matched one-to-one in `b`.
std::vector<ActionCall> minus(const std::vector<ActionCall>& a, const std::vector<ActionCall>& b) {
  std::vector<bool> used(b.size(), false);
  std::vector<ActionCall> out;
  for (const auto& x : a) {
    bool found = false;
    for (std::size_t i = 0; i < b.size() && !found; ++i) {
      if (!used[i] && same(x, b[i])) used[i] = found = true;
    }
    if (!found) out.push_back(x);
  }
  return out;
}

struct Hop {
  std::string cause, consequence;
  std::vector<ActionCall> plan;
};

struct Analysis {
  std::vector<Hop> steps;
  std::vector<ActionCall> final_plan;
  bool solvable = true;
  std::string no_plan_reason;
};

// Hop 1: the change against the task's goal.
Hop task_hop(const PromptContext& c) {
  const auto& t = c.task->task();
  std::vector<std::string> edits, undone, achieved;
  for (const auto& ch : c.changes) {
    for (const auto& e : ch.edits) {
      edits.push_back(e.negated ? t.to_string(e.atom) + " is now false" : t.to_string(e.atom) + " is now true");
      for (const auto& goal : t.goal()) {
        if (!(goal.atom == e.atom)) continue;
        (goal.negated == e.negated ? achieved : undone).push_back(t.to_string(goal));
      }
    }
  }
  Hop h1;
  h1.plan = c.plan;
  if (c.changes.empty() && c.change_text.empty()) {
    h1.cause = "No environment change is reported; the task is as given.";
    h1.consequence = "The goal stays the same.";
    return h1;
  }
  std::string what = edits.empty() ? std::string("") : fmt::format(" ({})", fmt::join(edits, ", "));
  std::string sentence = c.change_text.empty() ? std::string("The environment changed") : c.change_text;
  if (!sentence.empty() && (sentence.back() == '.' || sentence.back() == '!')) sentence.pop_back();
  h1.cause = fmt::format("{}{}.", sentence, what);
  if (!undone.empty()) {
    h1.cause += fmt::format(" This undoes the goal {} of the task.", fmt::join(undone, ", "));
    h1.consequence = fmt::format("{} must be achieved again before the task is complete.", fmt::join(undone, ", "));
  } else if (!achieved.empty()) {
    h1.cause += fmt::format(" This already achieves the goal {} of the task.", fmt::join(achieved, ", "));
    h1.consequence = fmt::format("Actions needed only for {} may have become unnecessary.", fmt::join(achieved, ", "));
  } else {
    h1.cause += " None of the task's goal literals is affected directly.";
    h1.consequence = "The goal of the task stays the same.";
  }
  return h1;
}

// Whether the failed step of `check` was made redundant by the change: its effects already hold where it failed (the
// fridge is already open).
bool redundant_step(const GroundedTask& g, const std::vector<ActionCall>& pt, const engine::ValidationResult& check) {
  const auto& f = check.failure;
  if (f.step >= pt.size()) return false;
  auto id = g.find_action(pt[f.step].schema, pt[f.step].args);
  if (!id.valid()) return false;
  const auto& a = g.action(id);
  const State& at = check.final_state;
  bool redundant = !a.add.empty() || !a.del.empty();
  for (auto x : a.add) redundant = redundant && at.test(x);
  for (auto x : a.del) redundant = redundant && !at.test(x);
  return redundant;
}

// Hop 2: the remaining plan, simulated from the state the robot observes now against the best plan from there.
// `keep`: the Original Plan works and nothing shorter exists.
Hop plan_hop(const PromptContext& c, const Planned& best, bool& keep) {
  const GroundedTask& g = *c.task;
  const std::vector<ActionCall>& pt = c.plan;
  engine::ValidationOptions vo;
  vo.check = c.world;
  auto check = engine::validate_plan(g, c.state, pt, vo);
  Hop h2;
  h2.plan = pt;
  keep = false;
  if (check.valid()) {
    if (!best.solved || best.plan.size() >= pt.size()) {
      keep = true;
      h2.cause = pt.empty() ? "The goal already holds; nothing is left to do."
                            : fmt::format(
                                  "The Original Plan still executes from the current state and reaches the goal "
                                  "with {} actions; no shorter plan exists.",
                                  pt.size());
      h2.consequence = "The Original Plan can be kept as it is.";
    } else {
      h2.cause = fmt::format(
          "The Original Plan still executes and reaches the goal, but after the change {} actions suffice instead "
          "of {}.",
          best.plan.size(), pt.size());
      h2.consequence = "The actions the change made unnecessary can be dropped.";
    }
  } else if (check.verdict == engine::PlanVerdict::StepFailed) {
    const auto& f = check.failure;
    std::string why =
        f.unsatisfied.empty() ? f.check_reason : fmt::format("{} would not hold", fmt::join(f.unsatisfied, ", "));
    h2.cause =
        fmt::format("Action {} of the Original Plan, {}, is no longer executable: {}.", f.step + 1, f.action, why);
    if (redundant_step(g, pt, check)) {
      h2.consequence = fmt::format("{} is no longer needed: what it would achieve already holds.", f.action);
    } else {
      h2.consequence = f.unsatisfied.empty() ? fmt::format("{} must be replaced.", f.action)
                                             : fmt::format("Actions that make {} hold must come before {}.",
                                                           fmt::join(f.unsatisfied, ", "), f.action);
    }
  } else {
    h2.cause = fmt::format("The Original Plan runs to its end but the goal is not reached: {} would not hold.",
                           fmt::join(check.unmet_goals, ", "));
    h2.consequence = fmt::format("Actions that achieve {} must be added.", fmt::join(check.unmet_goals, ", "));
  }
  return h2;
}

// Hop 3: the adjustment, which also gives the final plan (none when the goal cannot be reached).
Hop adjustment_hop(const GroundedTask& g, const std::vector<ActionCall>& pt, const Planned& best, bool keep,
                   Analysis& an) {
  Hop h3;
  if (keep) {
    h3.cause = "The Original Plan can serve as the final plan.";
    h3.consequence = "No action needs to be added or dropped.";
    h3.plan = pt;
    an.final_plan = pt;
  } else if (!best.solved) {
    an.solvable = false;
    an.no_plan_reason = best.message;
    h3.cause = "No sequence of the robot's operations reaches the goal from the current state.";
    h3.consequence = "The task cannot be completed.";
  } else {
    std::vector<ActionCall> added = minus(best.plan, pt), dropped = minus(pt, best.plan);
    h3.cause = "The Original Plan cannot serve as the final plan without changes.";
    std::vector<std::string> parts;
    if (!added.empty()) parts.push_back("add " + render_actions(g, added));
    if (!dropped.empty()) parts.push_back("drop " + render_actions(g, dropped));
    if (parts.empty()) parts.push_back("reorder the actions");
    std::string s = fmt::format("{}", fmt::join(parts, "; "));
    s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
    h3.consequence = s + ".";
    h3.plan = best.plan;
    an.final_plan = best.plan;
  }
  return h3;
}

// The three-hop reasoning: Step 1 the change against the task's goal, Step 2 against the remaining plan, Step 3 the
// adjustment (the original plan when it still works and nothing shorter exists, an optimal plan otherwise).
Analysis analyse(const PromptContext& c, const OracleOptions& o) {
  Analysis an;
  an.steps.push_back(task_hop(c));
  Planned best = plan_from(*c.task, c.state, o, c.world);
  bool keep = false;
  an.steps.push_back(plan_hop(c, best, keep));
  an.steps.push_back(adjustment_hop(*c.task, c.plan, best, keep, an));
  return an;
}

std::string render_step(const GroundedTask& g, const Hop& h, std::size_t i, ReplyFormat f, bool last) {
  std::string s = fmt::format("Step {}:\n", i);
  if (f != ReplyFormat::NoCauseConsequence) s += "Cause: " + h.cause + "\n";
  if (f != ReplyFormat::NoConsequence && f != ReplyFormat::NoCauseConsequence)
    s += "Consequence: " + h.consequence + "\n";
  if (f != ReplyFormat::NoAdjust || last) s += "Plan: " + plan_line(g, h.plan) + "\n";
  return s;
}

std::string final_line(const GroundedTask& g, const Analysis& an) {
  if (!an.solvable) return "Final Plan: none - the goal cannot be reached from the current state.";
  return "Final Plan: " + plan_line(g, an.final_plan);
}

std::string three_hop_answer(const PromptContext& c, const Analysis& an) {
  const GroundedTask& g = *c.task;
  std::string s;
  switch (c.format) {
    case ReplyFormat::AnswerOnly: return final_line(g, an);
    case ReplyFormat::OneStep: {
      Hop one;
      std::vector<std::string> causes, consequences;
      for (const auto& h : an.steps) {
        causes.push_back(h.cause);
        consequences.push_back(h.consequence);
      }
      one.cause = fmt::format("{}", fmt::join(causes, " "));
      one.consequence = fmt::format("{}", fmt::join(consequences, " "));
      one.plan = an.final_plan;
      s = render_step(g, one, 1, ReplyFormat::ThreeHop, true);
      break;
    }
    default:
      for (std::size_t i = 0; i < an.steps.size(); ++i) {
        s += render_step(g, an.steps[i], i + 1, c.format, i + 1 == an.steps.size());
      }
  }
  return s + final_line(g, an);
}

std::string python_call(const GroundedTask& g, const ActionCall& a) {
  std::vector<std::string> args;
  for (auto o : a.args) args.push_back("'" + g.task().object(o).name + "'");
  return fmt::format("{}({})", domain::to_lower(g.domain().schema(a.schema).name), fmt::join(args, ", "));
}

// A one-action recovery for literal `l`, a precondition of `step`, broken in `before`: an action applicable once `l`
// is false that makes it true and leaves `step` applicable. The first in action order, or none.
std::optional<engine::ActionId> recovery_for(const GroundedTask& g, const State& before, engine::AtomId atom,
                                             bool positive, engine::ActionId step) {
  State broken = before;
  broken.assign(atom, !positive);
  for (std::size_t i = 0; i < g.num_actions(); ++i) {
    engine::ActionId r{static_cast<std::uint32_t>(i)};
    if (r == step || !g.is_applicable(r, broken)) continue;
    State after = g.successor(broken, r);
    if (after.test(atom) == positive && g.is_applicable(step, after)) return r;
  }
  return std::nullopt;
}

// A ProgPrompt-style program. With asserts, as published: before a step, each of its preconditions that people may
// have changed meanwhile (PromptContext::changed_by_people; not one the step itself undoes) and that one action can
// restore is asserted, with that action as the else: recovery.
std::string program(const PromptContext& c, const Planned& p, bool asserts) {
  const GroundedTask& g = *c.task;
  std::string directive = g.task().directive().empty() ? g.task().name() : g.task().directive();
  std::string s = fmt::format("def {}():\n", function_name(directive));
  if (!p.solved) return s + "    # no plan: the goal cannot be reached from the current state\n";
  s += fmt::format("    # {} actions\n", p.plan.size());
  State cur = c.state;
  for (const auto& call : p.plan) {
    engine::ActionId id = g.find_action(call.schema, call.args);
    if (asserts && id.valid()) {
      const auto& act = g.action(id);
      // A precondition the step itself undoes (GoTo's `not near(p)`, Open's `closed(r)`) says the step is not done
      // yet; when it fails the step is unnecessary, which no recovery action fixes.
      auto undone_by_step = [&](engine::AtomId atom, bool positive) {
        const auto& list = positive ? act.del : act.add;
        return std::binary_search(list.begin(), list.end(), atom);
      };
      auto guard = [&](engine::AtomId atom, bool positive) {
        std::size_t pred = g.atom(atom).predicate.index();
        bool people = pred < c.changed_by_people.size() && c.changed_by_people[pred];
        if (!people || undone_by_step(atom, positive)) return;
        auto r = recovery_for(g, cur, atom, positive, id);
        if (!r) return;
        const auto& ra = g.action(*r);
        s += fmt::format("    assert({}{})\n        else: {}\n", positive ? "" : "not ", g.atom_name(atom),
                         python_call(g, ActionCall{ra.schema, ra.args}));
      };
      for (auto atom : act.pre_pos) guard(atom, true);
      for (auto atom : act.pre_neg) guard(atom, false);
    }
    s += "    " + python_call(g, call) + "\n";
    if (id.valid()) cur = g.successor(cur, id);
  }
  return s;
}

// The answer in the format of the prompt's purpose; nullopt for a purpose it does not know.
std::optional<std::string> answer_purpose(const PromptContext& c, const OracleOptions& o) {
  const GroundedTask& g = *c.task;
  switch (c.purpose) {
    case PromptPurpose::OffPlanner: return program(c, plan_from(g, c.state, o, c.world), false);
    case PromptPurpose::Program: return program(c, plan_from(g, c.state, o, c.world), true);
    case PromptPurpose::NextAction: {
      if (g.is_goal(c.state)) return "Done.";
      Planned p = plan_from(g, c.state, o, c.world);
      if (!p.solved) return "I cannot complete the task from here: " + p.message + ".";
      return engine::call_name(g, p.plan.front());
    }
    case PromptPurpose::AssertCheck: {
      bool all = std::all_of(c.question.begin(), c.question.end(), [&](const auto& l) { return g.holds(l, c.state); });
      return all ? "True" : "False";
    }
    case PromptPurpose::OnPlanner: return three_hop_answer(c, analyse(c, o));
    case PromptPurpose::TotPropose: {
      Analysis an = analyse(c, o);
      if (c.depth >= 1 && c.depth <= an.steps.size()) {
        return render_step(g, an.steps[c.depth - 1], c.depth, ReplyFormat::ThreeHop, true);
      }
      // Final candidates differ: the planned answer, the original plan, and the planned answer without its first
      // action — so that the votes have something to decide.
      std::vector<std::vector<ActionCall>> options = {an.final_plan, c.plan};
      if (!an.final_plan.empty()) options.emplace_back(an.final_plan.begin() + 1, an.final_plan.end());
      if (!an.solvable && c.candidate == 0) return final_line(g, an);
      return "Final Plan: " + plan_line(g, options[c.candidate % options.size()]);
    }
    case PromptPurpose::TotVote: {
      std::size_t best = 0, best_len = static_cast<std::size_t>(-1);
      for (std::size_t i = 0; i < c.candidates.size(); ++i) {
        engine::ValidationOptions vo;
        vo.check = c.world;
        auto r = engine::validate_plan(g, c.state, c.candidates[i], vo);
        if (r.valid() && c.candidates[i].size() < best_len) {
          best = i;
          best_len = c.candidates[i].size();
        }
      }
      return fmt::format("Best: {}", best + 1);
    }
  }
  return std::nullopt;
}

}  // namespace

domain::Expected<std::string> oracle_answer(const PromptContext& c, const OracleOptions& o) {
  domain::Diagnostics ds;
  if (!c.task) {
    ds.error(codes::config_error, "the prompt context names no task");
    return ds;
  }
  auto answer = answer_purpose(c, o);
  if (!answer) {
    ds.error(codes::config_error, "unknown prompt purpose");
    return ds;
  }
  return std::move(*answer);
}

const OracleKnowledge* OracleBackend::knowledge() {
  std::call_once(m_loaded, [this] {
    auto k = OracleKnowledge::load(m_options.tasks_dir, m_options.extra, m_options.tasks);
    if (k) {
      m_knowledge = k.value();
    } else {
      m_load_error = domain::render(k.diagnostics());
    }
  });
  return m_knowledge.get();
}

domain::Expected<std::string> OracleBackend::answer(const std::vector<ChatMessage>& messages) {
  const OracleKnowledge* k = knowledge();
  if (!k) {
    domain::Diagnostics ds;
    ds.error(codes::config_error, m_load_error);
    return ds;
  }
  PromptReading reading = read_prompt(messages);
  if (!reading.understood) return std::string("I do not understand the request: it is none of the prompts I know.");
  Understanding u = k->understand(reading);
  if (!u.task) return fmt::format("I cannot plan this: {}.", u.problem);
  // The scene is part of what the oracle knows: it judges motion in the state it believes, as a model that reads
  // "the door was closed" knows it cannot walk through it. Only proofs of infeasibility count (they are geometric,
  // so the answer does not depend on the machine's speed).
  std::unique_ptr<engine::FeasibilityChecker> checker;
  if (u.task->scene) {
    checker = engine::make_motion_checker(*u.task->scene, *u.task->grounded, engine::MotionOptions{});
    // An undecided verdict fails nothing here: the planner's filter passes it and validation only counts it.
    u.context.world = engine::make_step_check(*checker, *u.task->grounded, true);
  }
  return oracle_answer(u.context, m_options);
}

ChatResult OracleBackend::complete(const ChatRequest& request) {
  auto t0 = std::chrono::steady_clock::now();
  auto content = answer(request.messages);
  if (!content) {
    return make_failure(ChatStatus::ConfigError, codes::config_error,
                        "oracle: " + content.diagnostics().items().front().message);
  }
  ChatResult r;
  r.content = std::move(content.value());
  r.finish_reason = "stop";
  r.model = "oracle";
  // Token counts are estimated (4 characters a token) so that reports can compare prompt sizes across methods.
  std::size_t chars = 0;
  for (const auto& m : request.messages) chars += m.content.size();
  r.usage.prompt = static_cast<std::int64_t>((chars + 3) / 4);
  r.usage.completion = static_cast<std::int64_t>((r.content.size() + 3) / 4);
  r.usage.total = r.usage.prompt + r.usage.completion;
  r.attempts = 1;
  r.latency = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - t0);
  return r;
}

domain::Expected<std::shared_ptr<LlmBackend>> make_oracle_backend(const BackendConfig& config) {
  OracleOptions o;
  for (const auto& [d, t] : config.oracle_tasks) o.extra.push_back({d, t});
  return std::shared_ptr<LlmBackend>(std::make_shared<OracleBackend>(std::move(o)));
}

}  // namespace t2r::llm
