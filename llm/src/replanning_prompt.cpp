#include "t2r/llm/replanning_prompt.hpp"

#include <string>
#include <vector>

#include <fmt/format.h>

#include "prompt_text.hpp"

namespace t2r::llm {

using detail::constraint_text;
using detail::lines_of;
using detail::starts;
using detail::trim_end;
using engine::ActionCall;
using engine::GroundedTask;

namespace {

struct VariantName {
  Variant v;
  const char* name;
};
constexpr VariantName variant_table[] = {
    {Variant::Full, "full"},
    {Variant::NoProblem, "no-problem"},
    {Variant::NoConstraint, "no-constraint"},
    {Variant::NoDemos, "no-demos"},
    {Variant::OneStep, "one-step"},
    {Variant::AnswerOnly, "answer-only"},
    {Variant::NoConsequence, "no-consequence"},
    {Variant::NoAdjust, "no-adjust"},
    {Variant::NoCauseConsequence, "no-cause-consequence"},
};

const char* format_template(ReplyFormat f) {
  switch (f) {
    case ReplyFormat::OneStep: return "output_one_step";
    case ReplyFormat::AnswerOnly: return "output_answer_only";
    case ReplyFormat::NoConsequence: return "output_no_consequence";
    case ReplyFormat::NoAdjust: return "output_no_adjust";
    case ReplyFormat::NoCauseConsequence: return "output_no_cause_consequence";
    default: return "output_three_hop";
  }
}

}  // namespace

std::optional<Variant> parse_variant(std::string_view name) {
  if (name == "text2reaction" || name == "ours") return Variant::Full;
  for (const auto& v : variant_table) {
    if (name == v.name) return v.v;
  }
  return std::nullopt;
}

const char* to_string(Variant v) {
  for (const auto& e : variant_table) {
    if (e.v == v) return e.name;
  }
  return "?";
}

const std::vector<std::string>& variant_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& v : variant_table) n.emplace_back(v.name);
    return n;
  }();
  return names;
}

ReplyFormat reply_format(Variant v) {
  switch (v) {
    case Variant::OneStep: return ReplyFormat::OneStep;
    case Variant::AnswerOnly: return ReplyFormat::AnswerOnly;
    case Variant::NoConsequence: return ReplyFormat::NoConsequence;
    case Variant::NoAdjust: return ReplyFormat::NoAdjust;
    case Variant::NoCauseConsequence: return ReplyFormat::NoCauseConsequence;
    default: return ReplyFormat::ThreeHop;
  }
}

std::string render_actions(const GroundedTask& task, const std::vector<ActionCall>& calls) {
  if (calls.empty()) return "(none)";
  std::string s;
  for (std::size_t i = 0; i < calls.size(); ++i) {
    if (i) s += ", ";
    s += engine::call_name(task, calls[i]);
  }
  return s;
}

std::string render_process(const GroundedTask& task, const std::vector<engine::ExecutedStep>& steps,
                           const std::vector<std::pair<std::size_t, std::string>>& changes) {
  std::vector<std::string> items;
  std::size_t c = 0;
  auto changes_before = [&](std::size_t i) {
    for (; c < changes.size() && changes[c].first <= i; ++c) items.push_back("[change: " + changes[c].second + "]");
  };
  for (std::size_t i = 0; i < steps.size(); ++i) {
    changes_before(i);
    std::string s = engine::call_name(task, steps[i].call);
    if (!steps[i].succeeded) s += steps[i].reason.empty() ? " (failed)" : " (failed: " + steps[i].reason + ")";
    items.push_back(std::move(s));
  }
  changes_before(steps.size());
  return items.empty() ? "(none)" : fmt::format("{}", fmt::join(items, ", "));
}

std::string failure_feedback(const PromptLibrary& lib, const GroundedTask& task, const engine::ExecutedStep& step) {
  return fill(lib.get("step_failed"), {{"action", engine::call_name(task, step.call)}, {"reason", step.reason}});
}

std::string render_demonstration(std::string_view demo, ReplyFormat format) {
  std::vector<std::string> lines = lines_of(demo);
  std::vector<std::string> out;
  std::size_t last_step = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (starts(lines[i], "Step ")) last_step = i;
  }
  std::vector<std::string> causes, consequences;
  std::string final_line;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    bool step = starts(l, "Step "), cause = starts(l, "Cause:"), cons = starts(l, "Consequence:"),
         plan = starts(l, "Plan:"), fin = starts(l, "Final Plan:");
    bool reasoning = step || cause || cons || plan;
    switch (format) {
      case ReplyFormat::NoConsequence:
        if (!cons) out.push_back(l);
        break;
      case ReplyFormat::NoCauseConsequence:
        if (!cause && !cons) out.push_back(l);
        break;
      case ReplyFormat::NoAdjust:
        if (!(plan && i < last_step)) out.push_back(l);
        break;
      case ReplyFormat::AnswerOnly:
        if (!reasoning) out.push_back(l);
        break;
      case ReplyFormat::OneStep:
        if (cause) causes.push_back(l.substr(7));
        if (cons) consequences.push_back(l.substr(13));
        if (fin) final_line = l;
        if (!reasoning && !fin) out.push_back(l);
        break;
      default: out.push_back(l); break;
    }
  }
  if (format == ReplyFormat::OneStep) {
    out.push_back("Step 1:");
    out.push_back("Cause: " + fmt::format("{}", fmt::join(causes, " ")));
    out.push_back("Consequence: " + fmt::format("{}", fmt::join(consequences, " ")));
    if (!final_line.empty()) {
      out.push_back("Plan: " + final_line.substr(12));
      out.push_back(final_line);
    }
  }
  return fmt::format("{}", fmt::join(out, "\n"));
}

ChatRequest build_replanning_request(const PromptLibrary& lib, const ReplanningInput& in, Variant variant) {
  ReplyFormat format = reply_format(variant);
  std::string system;
  if (variant != Variant::NoProblem) system = lib.get("problem_statement") + "\n\n";
  // Without C the format must not point the model at a Constraint Statement it does not get.
  std::string rule = variant == Variant::NoConstraint ? "" : lib.get("constraint_rule") + " ";
  system += fill(lib.get(format_template(format)), {{"constraint_rule", rule}});
  std::string user;
  if (variant != Variant::NoConstraint) {
    user += fill(lib.get("constraint_header"), {{"constraint_statement", trim_end(constraint_text(in.task))}});
    user += "\n\n";
  }
  if (variant != Variant::NoDemos && !lib.demos().empty()) {
    std::string demos;
    for (std::size_t i = 0; i < lib.demos().size(); ++i) {
      demos += fmt::format("\nExample {}:\n{}\n", i + 1, render_demonstration(lib.demos()[i].text, format));
    }
    user += fill(lib.get("demos_header"), {{"demonstrations", demos}});
    user += "\n\n";
  }
  user += fill(lib.get("replanning_query"), {{"task", in.task.task().directive()},
                                             {"process", render_process(in.task, in.history, in.earlier_changes)},
                                             {"change", in.change_text.empty() ? "(none)" : in.change_text},
                                             {"plan", render_actions(in.task, in.plan)}});
  ChatRequest req;
  req.messages = {{"system", std::move(system)}, {"user", std::move(user)}};
  return req;
}

ChatRequest build_repair_request(const PromptLibrary& lib, const ChatRequest& previous, const std::string& reply,
                                 const std::string& verdict) {
  ChatRequest req = previous;
  req.messages.push_back({"assistant", reply});
  req.messages.push_back({"user", fill(lib.get("repair"), {{"verdict", verdict}})});
  return req;
}

std::string render_messages(const ChatRequest& request) {
  std::string s;
  for (std::size_t i = 0; i < request.messages.size(); ++i) {
    if (i) s += "\n\n";
    s += "[" + request.messages[i].role + "]\n" + request.messages[i].content;
  }
  return s;
}

}  // namespace t2r::llm
