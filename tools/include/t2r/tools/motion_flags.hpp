// Motion feasibility for subcommands: `--scene FILE`, `--no-motion`, `--motion-budget-ms N`.
//
// Motion checks are on when the task has a scene and off otherwise. A task has a scene when `--scene` names one, or
// when a file `scenes/<domain name>.json` stands beside the domain file's folder (tasks/domains/walkplace.t2r ->
// tasks/scenes/walkplace.json). `--no-motion` turns the checks off.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "t2r/domain/scene.hpp"
#include "t2r/engine/grounded_task.hpp"
#include "t2r/engine/motion/feasibility.hpp"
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

// Loads the scene (if any) and makes the checker. Returns an exit code other than exit_ok after printing the reason.
int setup_motion(const Args& args, const ParsedFlags& f, const std::string& domain_path,
                 const engine::GroundedTask& task, MotionSetup& out);

}  // namespace t2r::tools
