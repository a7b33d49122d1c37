// Motion feasibility for subcommands: `--scene FILE`, `--no-motion`, `--motion-budget-ms N`.
//
// Motion checks are on when the task has a scene and off otherwise. A task has a scene when `--scene` names one, or
// when a file `scenes/<domain name>.json` stands beside the domain file's folder (tasks/domains/walkplace.t2r ->
// tasks/scenes/walkplace.json). `--no-motion` turns the checks off.
#pragma once

#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "t2r/domain/scene.hpp"
#include "t2r/engine/grounded_task.hpp"
#include "t2r/engine/motion/feasibility.hpp"
#include "t2r/engine/validator.hpp"
#include "t2r/tools/flags.hpp"

namespace t2r::tools {

inline const FlagSpec& motion_flag_spec() {
  static const FlagSpec spec{{"--scene", true}, {"--no-motion", false}, {"--motion-budget-ms", true}};
  return spec;
}

struct MotionSetup {
  std::string scene_path;  // empty: no motion checks
  std::optional<domain::Scene> scene;
  std::unique_ptr<engine::FeasibilityChecker> checker;
};

// What the motion flags ask for; the Python module fills it from its arguments.
struct MotionChoice {
  bool off = false;       // --no-motion
  std::string scene;      // --scene; empty: scenes/<domain>.json beside the domain's folder, when it exists
  double budget_ms = 50;  // --motion-budget-ms
};

// Reads the motion flags; prints a bad --motion-budget-ms to `usage` and returns nullopt.
std::optional<MotionChoice> motion_choice(const Args& args, const ParsedFlags& f, std::ostream& usage = std::cerr);

// Loads the scene (if any) and makes the checker; `domain_path` "" looks for no default scene. Returns exit_usage
// after putting the reason in `ds` (a scene that does not load).
int setup_motion(const MotionChoice& choice, const std::string& domain_path, const engine::GroundedTask& task,
                 MotionSetup& out, domain::Diagnostics& ds);

// Loads the scene (if any) and makes the checker. Returns an exit code other than exit_ok after putting the reason in
// `ds` (a scene that does not load) or printing it to `usage` (a bad --motion-budget-ms).
int setup_motion(const Args& args, const ParsedFlags& f, const std::string& domain_path,
                 const engine::GroundedTask& task, MotionSetup& out, domain::Diagnostics& ds,
                 std::ostream& usage = std::cerr);

// The checker as the validator's per-step check (empty without one): infeasible fails the step, undecided is
// Unknown. `task` and `motion` must outlive the check.
engine::StepCheck motion_step_check(const MotionSetup& motion, const engine::GroundedTask& task);

}  // namespace t2r::tools
