// Checking a plan or an LLM reply once the files are read: what `t2r validate`, `t2r llm parse` and the Python module
// share, so that they give one verdict and one JSON document.
//
// Overview: `prepare_check` grounds the task (its interferences and the start's atoms may change), sets up the motion
// checks, executes the prefix and fills the verifier's options; `check_plan` verifies a resolved plan from there and
// `validate_json` is the `t2r validate --json` document of it; `judge_reply` finds the plan in a reply, resolves and
// verifies it (`t2r llm parse`). Everything found goes through `answer` (Answer::report), in the order the commands
// print it.
//
//   CheckSetup setup;
//   if (!prepare_check(task, flags, domain_path, choose, allow_undeclared, answer, setup, doc)) return exit_usage;
//   std::vector<domain::SourceRange> ranges;
//   auto v = check_plan(setup, plan, answer);
//   auto doc = validate_json(setup, v, plan);
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "t2r/domain/task.hpp"
#include "t2r/engine/grounded_task.hpp"
#include "t2r/engine/plan_verifier.hpp"
#include "t2r/tools/motion_flags.hpp"
#include "t2r/tools/start_state.hpp"
#include "t2r/tools/verdict_output.hpp"
#include "t2r/translators/plan.hpp"

namespace t2r::tools {

// `--format auto|pddl|paper|json`: nullopt for another name.
std::optional<translators::PlanFormat> parse_plan_format(const std::string& name);
const std::vector<std::string>& plan_format_names();

// The grounded task and the start a plan is verified from. The motion check refers to `*g` and `*motion`, which
// therefore live behind pointers; a setup may be moved.
struct CheckSetup {
  std::shared_ptr<engine::GroundedTask> g;
  std::unique_ptr<MotionSetup> motion = std::make_unique<MotionSetup>();
  StartFlags flags;
  Start start;
  engine::VerifyOptions verify;
};

// The motion choice, asked for after grounding (where the commands read --motion-budget-ms); nullopt is a usage
// error already printed.
using MotionChooser = std::function<std::optional<MotionChoice>()>;

// Sets doc["motion"] once the scene is known. Returns false (exit_usage) after reporting why. With `plan` (the one
// plan to be checked, `t2r validate`) only its actions and the prefix's are grounded, so a task of a million objects
// validates a short plan in the time it takes to read (engine::GroundingOptions::only_actions).
bool prepare_check(const domain::TaskPtr& task, StartFlags flags, const std::string& domain_path,
                   const MotionChooser& choose, bool allow_undeclared, bool trace, Answer& answer, CheckSetup& out,
                   nlohmann::json& doc, const translators::CompactPlan* plan = nullptr);

// Verifies `plan` from the setup's start and reports the verifier's diagnostics (at the steps' positions).
engine::Verification check_plan(const CheckSetup& setup, const translators::CompactPlan& plan, Answer& answer);

// verification_json plus "motion" and "start" (docs/schemas/validate.schema.json, before Answer::finish).
nlohmann::json validate_json(const CheckSetup& setup, const engine::Verification& v,
                             const translators::CompactPlan& plan);

// The `t2r llm parse --json` keys before a verdict: no plan found yet (docs/schemas/llm-parse.schema.json).
nlohmann::json parse_document(const std::string& reply_path);

// Finds the plan in `reply`, resolves and verifies it from `start` with `verify`; prints it and its verdict unless
// `answer` is in JSON mode, and fills `doc` ("plan", "resolved", the verdict). Returns the exit code.
int judge_reply(const engine::GroundedTask& g, const engine::VerifyOptions& verify, const Start& start,
                const std::string& scene_path, const domain::SourceFilePtr& reply, Answer& answer, nlohmann::json& doc);

}  // namespace t2r::tools
