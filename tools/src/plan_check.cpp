#include "t2r/tools/plan_check.hpp"

#include <iostream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "t2r/engine/grounding.hpp"
#include "t2r/translators/reply_parser.hpp"

namespace t2r::tools {

std::optional<translators::PlanFormat> parse_plan_format(const std::string& name) {
  if (name == "auto") return translators::PlanFormat::Auto;
  if (name == "pddl") return translators::PlanFormat::Pddl;
  if (name == "paper") return translators::PlanFormat::Paper;
  if (name == "json") return translators::PlanFormat::Json;
  return std::nullopt;
}

const std::vector<std::string>& plan_format_names() {
  static const std::vector<std::string> names{"auto", "pddl", "paper", "json"};
  return names;
}

bool prepare_check(const domain::TaskPtr& task, StartFlags flags, const std::string& domain_path,
                   const MotionChooser& choose, bool allow_undeclared, bool trace, Answer& answer, CheckSetup& out,
                   nlohmann::json& doc, const translators::CompactPlan* plan) {
  engine::GroundingOptions gopt;
  gopt.may_change = task->interference_atoms();
  gopt.may_change.insert(gopt.may_change.end(), flags.may_change.begin(), flags.may_change.end());
  if (plan) {
    gopt.only_actions.emplace();
    for (const auto& s : flags.prefix.steps) gopt.only_actions->push_back(engine::ActionKey{s.schema, s.args});
    for (const auto& c : plan->calls) gopt.only_actions->push_back(engine::ActionKey{c.schema, c.args});
  }
  auto grounded = engine::ground(task, gopt);
  if (answer.report(grounded.diagnostics())) return false;
  out.g = std::make_shared<engine::GroundedTask>(std::move(grounded.value()));
  const engine::GroundedTask& g = *out.g;

  auto choice = choose();
  if (!choice) return false;
  domain::Diagnostics motion_ds;
  const int motion_rc = setup_motion(*choice, domain_path, g, *out.motion, motion_ds);
  if (answer.report(motion_ds) || motion_rc != exit_ok) return false;
  const std::string& scene = out.motion->scene_path;
  doc["motion"] = scene.empty() ? nlohmann::json(nullptr) : nlohmann::json(scene);

  out.flags = std::move(flags);
  out.verify.require_declared = !allow_undeclared;
  out.verify.validation.trace = trace;
  out.verify.validation.check = motion_step_check(*out.motion, g);
  domain::Diagnostics start_ds;
  const bool start_ok = make_start(g, out.flags, out.verify.validation.check, out.start, start_ds);
  if (answer.report(start_ds) || !start_ok) return false;
  apply_start(out.start, out.verify.validation);
  return true;
}

engine::Verification check_plan(const CheckSetup& setup, const translators::CompactPlan& plan, Answer& answer) {
  engine::IndexedPlan indexed;
  for (const auto& c : plan.calls) indexed.calls.push_back({c.schema, c.args});
  indexed.steps = plan.steps;
  engine::Verification v = engine::verify_plan(*setup.g, setup.start.state, indexed, setup.verify,
                                               [&](std::size_t i) { return plan.range(i); });
  answer.report(v.diagnostics);
  return v;
}

nlohmann::json validate_json(const CheckSetup& setup, const engine::Verification& v,
                             const translators::CompactPlan& plan) {
  nlohmann::json out = verification_json(*setup.g, v, [&](std::size_t i) { return plan.range(i); });
  const std::string& scene = setup.motion->scene_path;
  out["motion"] = scene.empty() ? nlohmann::json(nullptr) : nlohmann::json(scene);
  out["start"] = start_json(setup.flags, setup.start);
  return out;
}

namespace {

const char* source_id(translators::ReplyPlanSource s) {
  switch (s) {
    case translators::ReplyPlanSource::FinalPlanLine: return "final_plan_line";
    case translators::ReplyPlanSource::Json: return "json";
    case translators::ReplyPlanSource::StepPlanLine: return "step_plan_line";
    case translators::ReplyPlanSource::ActionBlock: return "action_block";
  }
  return "?";
}

nlohmann::json extracted_json(const translators::ReplyPlanText& text) {
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& st : text.plan.steps) {
    nlohmann::json j{{"text", fmt::format("{}({})", st.operation, fmt::join(st.args, ", "))},
                     {"operation", st.operation},
                     {"args", st.args}};
    const auto lc = st.range.valid() ? st.range.file->line_col(st.range.begin) : domain::SourceFile::LineCol{};
    j["line"] = st.range.valid() ? nlohmann::json(lc.line) : nlohmann::json(nullptr);
    j["column"] = st.range.valid() ? nlohmann::json(lc.column) : nlohmann::json(nullptr);
    steps.push_back(std::move(j));
  }
  return {{"source", source_id(text.source)},
          {"source_text", translators::to_string(text.source)},
          {"steps", steps},
          {"intermediate", text.intermediate.size()}};
}

}  // namespace

nlohmann::json parse_document(const std::string& reply_path) {
  nlohmann::json doc = no_verification_json();
  doc["reply"] = reply_path;
  doc["plan"] = nullptr;
  doc["resolved"] = nullptr;
  doc["start"] = nullptr;
  doc["motion"] = nullptr;
  return doc;
}

int judge_reply(const engine::GroundedTask& g, const engine::VerifyOptions& verify, const Start& start,
                const std::string& scene_path, const domain::SourceFilePtr& reply, Answer& answer,
                nlohmann::json& doc) {
  auto text = translators::extract_reply_plan(reply, g.task());
  if (answer.report(text.diagnostics()) || !text) return exit_usage;
  doc["plan"] = extracted_json(text.value());
  auto plan = translators::resolve_plan(text->plan, g.task());
  if (!answer.json()) {
    std::cout << fmt::format("Plan (from the {}, {} step{}):\n", translators::to_string(text->source),
                             text->plan.steps.size(), text->plan.steps.size() == 1 ? "" : "s");
    for (std::size_t i = 0; i < text->plan.steps.size(); ++i) {
      const auto& st = text->plan.steps[i];
      std::cout << fmt::format("  {}. {}({})\n", i + 1, st.operation, fmt::join(st.args, ", "));
    }
  }
  if (answer.report(plan.diagnostics())) {
    if (!answer.json()) std::cout << "Verdict: the plan names operations or objects the task does not have.\n";
    return exit_usage;
  }
  std::vector<engine::ActionCall> calls;
  std::vector<domain::SourceRange> ranges;
  nlohmann::json resolved = nlohmann::json::array();
  for (const auto& st : plan->steps) {
    calls.push_back({st.schema, st.args});
    ranges.push_back(st.range);
    resolved.push_back(engine::call_name(g, calls.back()));
  }
  doc["resolved"] = resolved;
  auto v = engine::verify_plan(g, start.state, calls, verify, &ranges);
  answer.report(v.diagnostics);
  if (!answer.json()) std::cout << verification_text(g, v, calls.size(), start, scene_path, "Verdict: ");
  doc.update(verification_json(g, v, [&](std::size_t i) { return i < ranges.size() ? ranges[i] : domain::SourceRange{}; }));
  return v.valid() ? exit_ok : exit_no;
}

}  // namespace t2r::tools
