#include "t2r/tools/motion_flags.hpp"

#include <filesystem>
#include <iostream>

#include "t2r/tools/output.hpp"
#include "t2r/translators/load.hpp"
#include "t2r/translators/scene_json.hpp"

namespace t2r::tools {

std::optional<MotionChoice> motion_choice(const Args& args, const ParsedFlags& f, std::ostream& usage) {
  MotionChoice c;
  c.off = f.has("--no-motion");
  if (c.off) return c;
  auto budget = number_flag(args, f, "--motion-budget-ms", 50, 0.01, 600000, usage);
  if (!budget) return std::nullopt;
  c.budget_ms = *budget;
  c.scene = f.get("--scene");
  return c;
}

int setup_motion(const MotionChoice& choice, const std::string& domain_path, const engine::GroundedTask& task,
                 MotionSetup& out, domain::Diagnostics& ds) {
  if (choice.off) return exit_ok;
  std::string path = choice.scene;
  if (path.empty() && !domain_path.empty()) {
    namespace fs = std::filesystem;
    fs::path guess = fs::path(domain_path).parent_path().parent_path() / "scenes" / (task.domain().name() + ".json");
    std::error_code ec;
    if (fs::exists(guess, ec)) path = guess.string();
  }
  if (path.empty()) return exit_ok;
  auto src = translators::read_source(path);
  ds.append(src.diagnostics());
  if (!src) return exit_usage;
  auto scene = translators::read_scene(src.value());
  ds.append(scene.diagnostics());
  if (!scene) return exit_usage;
  auto fit = translators::check_scene(scene.value(), task.task(), src.value());
  ds.append(fit);
  if (fit.has_errors()) return exit_usage;
  engine::MotionOptions opt;
  opt.budget_ms = choice.budget_ms;
  out.scene_path = path;
  out.scene = std::move(scene.value());
  out.checker = engine::make_motion_checker(*out.scene, task, opt);
  return exit_ok;
}

int setup_motion(const Args& args, const ParsedFlags& f, const std::string& domain_path,
                 const engine::GroundedTask& task, MotionSetup& out, domain::Diagnostics& ds, std::ostream& usage) {
  auto choice = motion_choice(args, f, usage);
  if (!choice) return exit_usage;
  return setup_motion(*choice, domain_path, task, out, ds);
}

engine::StepCheck motion_step_check(const MotionSetup& motion, const engine::GroundedTask& task) {
  if (!motion.checker) return {};
  return engine::make_step_check(*motion.checker, task, false);
}

}  // namespace t2r::tools
