#include "t2r/tools/motion_flags.hpp"

#include <filesystem>
#include <iostream>

#include "t2r/tools/output.hpp"
#include "t2r/translators/load.hpp"
#include "t2r/translators/scene_json.hpp"

namespace t2r::tools {

int setup_motion(const Args& args, const ParsedFlags& f, const std::string& domain_path,
                 const engine::GroundedTask& task, MotionSetup& out) {
  if (f.has("--no-motion")) return exit_ok;
  auto budget = number_flag(args, f, "--motion-budget-ms", 50, 0.01, 600000, std::cerr);
  if (!budget) return exit_usage;
  std::string path = f.get("--scene");
  if (path.empty()) {
    namespace fs = std::filesystem;
    fs::path guess = fs::path(domain_path).parent_path().parent_path() / "scenes" / (task.domain().name() + ".json");
    std::error_code ec;
    if (fs::exists(guess, ec)) path = guess.string();
  }
  if (path.empty()) return exit_ok;
  auto src = translators::read_source(path);
  if (report(src.diagnostics())) return exit_usage;
  auto scene = translators::read_scene(src.value());
  if (report(scene.diagnostics())) return exit_usage;
  if (report(translators::check_scene(scene.value(), task.task(), src.value()))) return exit_usage;
  engine::MotionOptions opt;
  opt.budget_ms = *budget;
  out.scene_path = path;
  out.scene = std::move(scene.value());
  out.checker = engine::make_motion_checker(*out.scene, task, opt);
  return exit_ok;
}

}  // namespace t2r::tools
