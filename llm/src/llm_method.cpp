#include "llm_method.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "t2r/engine/plan_verifier.hpp"
#include "t2r/llm/next_action.hpp"
#include "t2r/translators/reply_parser.hpp"

namespace t2r::llm::detail {

using engine::ActionCall;
using engine::EpisodeView;
using engine::Proposal;
using engine::State;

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

void set_external_error(Proposal& p, const ChatResult& r) {
  p.status = Proposal::Status::ExternalError;
  p.note = fmt::format("{} [{}]: {}", to_string(r.status), r.code, r.error);
}

engine::StepCheck timed(const engine::StepCheck& check, double& seconds) {
  if (!check) return {};
  return [&check, &seconds](const State& s, engine::ActionId a) {
    auto t0 = Clock::now();
    auto r = check(s, a);
    seconds += since(t0);
    return r;
  };
}

ChatResult LlmMethod::call(const ChatRequest& req, const std::string& purpose, Proposal& p) {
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

Checked LlmMethod::check_reply(const std::string& reply, const EpisodeView& view, Proposal& p) {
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

Proposal LlmMethod::propose_verified(ChatRequest req, const std::string& purpose, const EpisodeView& view,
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
      req = build_repair_request(*m_lib, req, r.content, c.verdict);
      continue;
    }
    return unverified(std::move(c), fallback, std::move(p));
  }
}

Proposal LlmMethod::unverified(Checked c, Proposal::Status fallback, Proposal p) const {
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

Proposal LlmMethod::ask_next_action(const EpisodeView& view, const char* purpose, const BuildRequest& build,
                                    const Feedback& feedback, bool& said_done) {
  Proposal p;
  for (std::size_t round = 0;; ++round) {
    ChatResult r = call(build(), purpose, p);
    if (!r.ok()) {
      set_external_error(p, r);
      return p;
    }
    NextActionReply n = read_next_action(r.content, view.task.task());
    if (n.kind != NextActionReply::Kind::Unreadable) {
      said_done = n.done();
      p.status = Proposal::Status::NewPlan;
      if (!n.done()) p.plan = {n.action};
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

}  // namespace t2r::llm::detail
