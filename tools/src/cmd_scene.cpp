// `t2r scene check|render`: look at a scene before reading a trace.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "t2r/engine/grounding.hpp"
#include "t2r/engine/motion/feasibility.hpp"
#include "t2r/tools/command.hpp"
#include "t2r/tools/flags.hpp"
#include "t2r/tools/output.hpp"
#include "t2r/translators/load.hpp"
#include "t2r/translators/scene_json.hpp"
#include "t2r/translators/scene_svg.hpp"

namespace t2r::tools {
namespace {

constexpr const char* k_usage =
    "usage: t2r scene check SCENE [--task TASK [--domain DOMAIN]] [--motion-budget-ms MS]\n"
    "       t2r scene render SCENE [--task TASK [--domain DOMAIN] [--plan PLAN]] -o OUT.svg [--force]\n"
    "                        [--motion-budget-ms MS]\n"
    "\n"
    "check   read the scene (tasks/scenes/*.json) and check its geometry; with --task, check its names against the\n"
    "        task and print the motion verdict of every navigation and arm action applicable in the initial state.\n"
    "render  draw the floor plan, obstacles, doors (open or closed in the task's initial state), objects and the\n"
    "        robot as SVG; with --plan, also the base and arm paths found for each step, numbered. An existing OUT\n"
    "        is kept unless --force.\n"
    "\n"
    "DOMAIN defaults to ../domains/NAME.t2r next to the task, NAME being the task's `domain` line.\n"
    "Exit codes: 0 ok, 2 a file does not read or the scene is malformed (messages name the element).\n";

int usage_error(const Args& args, const std::string& message) {
  std::cerr << args.program << ": " << message << "\n" << k_usage;
  return exit_usage;
}

// The domain a task file names, found next to it: tasks/realworld/x.task -> tasks/domains/<name>.t2r.
std::optional<std::string> guess_domain(const std::string& task_path) {
  std::ifstream in(task_path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string key, name;
    words >> key >> name;
    if (key == "domain" && !name.empty()) {
      auto dir = std::filesystem::path(task_path).parent_path();
      for (auto candidate : {dir / ".." / "domains" / (name + ".t2r"), dir / (name + ".t2r")}) {
        if (std::filesystem::exists(candidate)) return candidate.lexically_normal().string();
      }
      return std::nullopt;
    }
  }
  return std::nullopt;
}

struct Loaded {
  domain::SourceFilePtr file;
  domain::Scene scene;
  std::optional<translators::LoadedProblem> problem;
};

// Reads the scene (and the task); prints diagnostics. nullopt: exit 2.
std::optional<Loaded> load(const Args& args, const ParsedFlags& f, const std::string& scene_path) {
  auto src = translators::read_source(scene_path);
  if (report(src.diagnostics())) return std::nullopt;
  auto scene = translators::read_scene(src.value());
  if (report(scene.diagnostics())) return std::nullopt;
  Loaded out{src.value(), scene.value(), std::nullopt};
  if (!f.has("--task")) return out;
  std::string task = f.get("--task");
  std::string domain_path = f.get("--domain");
  if (domain_path.empty()) {
    auto guess = guess_domain(task);
    if (!guess) {
      usage_error(args, fmt::format("cannot find the domain of '{}'; give it with --domain", task));
      return std::nullopt;
    }
    domain_path = *guess;
  }
  auto p = translators::load_problem(domain_path, task);
  if (report(p.diagnostics())) return std::nullopt;
  if (report(translators::check_scene(out.scene, *p->task, out.file))) return std::nullopt;
  out.problem = p.value();
  return out;
}

engine::MotionOptions motion_options(const Args& args, const ParsedFlags& f, bool& ok) {
  engine::MotionOptions o;
  auto budget = number_flag(args, f, "--motion-budget-ms", o.budget_ms, 0.001, 600'000, std::cerr);
  ok = budget.has_value();
  if (budget) o.budget_ms = *budget;
  return o;
}

std::vector<bool> doors_open(const domain::Scene& scene, const engine::GroundedTask& g, const engine::State& s) {
  std::vector<bool> open;
  const auto& task = g.task();
  for (const auto& d : scene.doors) {
    domain::GroundAtom atom{task.domain().find_predicate(d.open_predicate), {}};
    for (const auto& a : d.open_args) atom.args.push_back(task.find_object(a));
    bool holds = atom.predicate.valid() && g.holds(atom, s);
    open.push_back(holds != d.open_negated);
  }
  return open;
}

std::string describe(const domain::Scene& s) {
  const auto& r = s.robot;
  std::string arm = r.has_arm ? fmt::format(" with a {}-link arm", r.arm.links.size()) : "";
  return fmt::format("scene '{}': {} room(s), {} obstacle(s), {} door(s), {} object(s), {} robot{}", s.name,
                     s.rooms.size(), s.obstacles.size(), s.doors.size(), s.objects.size(),
                     r.kind == domain::RobotModel::Kind::Mobile ? "mobile" : "fixed", arm);
}

int run_check(const Args& args, const ParsedFlags& f) {
  if (f.positional.size() != 2) return usage_error(args, "check needs exactly one SCENE");
  bool ok = true;
  engine::MotionOptions options = motion_options(args, f, ok);
  if (!ok) return exit_usage;
  auto loaded = load(args, f, f.positional[1]);
  if (!loaded) return exit_usage;
  std::cout << f.positional[1] << ": " << describe(loaded->scene) << "\n";
  if (!loaded->problem) return exit_ok;
  engine::GroundingOptions go;
  go.may_change = loaded->problem->task->interference_atoms();
  auto g = engine::ground(loaded->problem->task, go);
  if (report(g.diagnostics())) return exit_usage;
  auto checker = engine::make_motion_checker(loaded->scene, g.value(), options);
  const engine::State& s0 = g->initial_state();
  std::cout << fmt::format("task '{}', initial state:\n", loaded->problem->task->name());
  std::size_t shown = 0;
  for (engine::ActionId a : g->applicable_actions(s0)) {
    auto v = checker->check(g.value(), s0, a);
    if (!v.motion) continue;
    ++shown;
    std::cout << fmt::format("  {:<28} {:<10} {}\n", g->action_name(a), engine::to_string(v.status), v.reason);
  }
  if (shown == 0) std::cout << "  no applicable action needs motion\n";
  return exit_ok;
}

int run_render(const Args& args, const ParsedFlags& f) {
  if (f.positional.size() != 2) return usage_error(args, "render needs exactly one SCENE");
  if (!f.has("-o")) return usage_error(args, "render needs -o OUT.svg");
  if (f.has("--plan") && !f.has("--task")) return usage_error(args, "--plan needs --task");
  bool ok = true;
  engine::MotionOptions options = motion_options(args, f, ok);
  if (!ok) return exit_usage;
  auto loaded = load(args, f, f.positional[1]);
  if (!loaded) return exit_usage;
  translators::SceneDrawing drawing;
  drawing.title = loaded->scene.name;
  int code = exit_ok;
  if (loaded->problem) {
    const auto& task = loaded->problem->task;
    drawing.title += " - " + task->name();
    engine::GroundingOptions go;
    go.may_change = task->interference_atoms();
    auto g = engine::ground(task, go);
    if (report(g.diagnostics())) return exit_usage;
    engine::State s = g->initial_state();
    drawing.door_open = doors_open(loaded->scene, g.value(), s);
    if (f.has("--plan")) {
      auto plan = translators::load_plan(f.get("--plan"), *task);
      if (report(plan.diagnostics())) return exit_usage;
      auto checker = engine::make_motion_checker(loaded->scene, g.value(), options);
      for (std::size_t i = 0; i < plan->steps.size(); ++i) {
        const auto& step = plan->steps[i];
        engine::ActionId a = g->find_action(step.schema, step.args);
        if (!a.valid() || !g->is_applicable(a, s)) {
          std::cout << fmt::format("step {}: not applicable in the symbolic state; drawing stops here\n", i + 1);
          code = exit_no;
          break;
        }
        auto v = checker->check(g.value(), s, a);
        if (v.motion) {
          translators::SceneDrawingStep d;
          d.number = i + 1;
          d.label = g->action_name(a);
          d.status = engine::to_string(v.status);
          if (v.path && v.path->kind == engine::MotionPath::Kind::Base) {
            for (const auto& w : v.path->waypoints) d.base_path.push_back({w[0], w[1]});
          } else if (v.path && v.path->kind == engine::MotionPath::Kind::Arm) {
            for (const auto& w : v.path->waypoints)
              d.arm_poses.push_back(domain::arm_points(loaded->scene.robot.arm, v.path->base, w));
          }
          drawing.steps.push_back(std::move(d));
          std::cout << fmt::format("step {}: {} {}: {}\n", i + 1, g->action_name(a), engine::to_string(v.status),
                                   v.reason);
          if (v.status == engine::MotionStatus::Infeasible) code = exit_no;
        }
        s = g->successor(s, a);
      }
    }
  }
  std::string svg = translators::render_scene_svg(loaded->scene, drawing);
  if (!write_output_file(args.program, f.get("-o"), svg, f.has("--force"))) return exit_usage;
  return code;
}

int run_scene(const Args& args) {
  if (wants_help(args)) {
    std::cout << k_usage;
    return exit_ok;
  }
  FlagSpec spec{{"--task", true}, {"--domain", true}, {"--plan", true},
                {"-o", true},     {"--force", false}, {"--motion-budget-ms", true}};
  ParsedFlags f;
  if (!parse_flags(args, spec, f, std::cerr)) return exit_usage;
  if (f.positional.empty()) return usage_error(args, "missing subcommand (check or render)");
  if (f.positional[0] == "check") return run_check(args, f);
  if (f.positional[0] == "render") return run_render(args, f);
  return usage_error(args, fmt::format("unknown subcommand '{}' (check or render)", f.positional[0]));
}

const Registration reg{{"scene", "check a scene (geometry, motion) or draw it as SVG", run_scene}};

}  // namespace
}  // namespace t2r::tools
