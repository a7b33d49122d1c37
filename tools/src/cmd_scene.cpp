// `t2r scene check|render`: look at a scene before reading a trace.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "t2r/domain/diagnostic.hpp"
#include "t2r/engine/grounding.hpp"
#include "t2r/engine/motion/feasibility.hpp"
#include "t2r/tools/command.hpp"
#include "t2r/tools/flags.hpp"
#include "t2r/tools/output.hpp"
#include "t2r/tools/task_domain.hpp"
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
    "        robot as SVG, scaled to about 1000 px wide, with a title, a legend and a scale bar; with --plan, also\n"
    "        the base and arm paths found for each step, numbered, a step without a path (infeasible, unknown) as\n"
    "        a dashed line in its own colour with the reason, the doors the plan opens or closes marked with the\n"
    "        step, and the list of steps with their verdicts. Prints one line per step. An existing OUT is kept\n"
    "        unless --force.\n"
    "\n"
    "DOMAIN defaults to ../domains/NAME.t2r next to the task, NAME being the task's `domain` line.\n"
    "Exit codes: 0 ok (render: every step of the plan is motion-feasible or needs no motion), 1 render: a step\n"
    "is motion-infeasible, or not applicable in the symbolic state (drawing stops there); the picture is written\n"
    "all the same, 2 usage, a file does not read or the scene is malformed (messages name the element).\n";

int usage_error(const Args& args, const std::string& message) {
  std::cerr << args.program << ": " << message << "\n" << k_usage;
  return exit_usage;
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
    auto guess = domain_of_task(task);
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

// A verdict checked from each interaction pose of a place (the state does not say at which one the base stands): the
// one from the pose nearest to where the drawn base path ended, so that the picture follows the robot.
const engine::MotionVerdict& from_where_it_stands(const engine::MotionVerdict& v,
                                                  const std::optional<domain::Point2>& at) {
  if (v.from_each.empty() || !at) return v;
  const engine::MotionVerdict* best = &v;
  double best_d = std::numeric_limits<double>::max();
  for (const auto& each : v.from_each) {
    if (!each.path) continue;
    const domain::Point2 start = each.path->base.point();  // where the base stood, for base and arm paths alike
    const double d = std::hypot(start.x - at->x, start.y - at->y);
    if (d < best_d) {
      best_d = d;
      best = &each;
    }
  }
  return *best;
}

// Where a step without a path was going: the destination's interaction pose nearest to the robot (navigation), or the
// object the arm reaches for. nullopt when the scene does not place it.
std::optional<domain::Point2> goal_of(const domain::Scene& scene, const std::string& action, domain::Point2 from) {
  const auto open = action.find('(');
  if (open == std::string::npos) return std::nullopt;
  const std::string op = action.substr(0, open);
  std::vector<std::string> args;
  std::istringstream in(action.substr(open + 1, action.size() - open - 2));
  for (std::string a; std::getline(in, a, ',');) args.push_back(a.substr(a.find_first_not_of(' ')));
  auto object = [&](std::size_t i) -> const domain::SceneObject* {
    if (i >= args.size()) return nullptr;
    for (const auto& o : scene.objects)
      if (o.name == args[i]) return &o;
    return nullptr;
  };
  for (const auto& b : scene.bindings.navigation) {
    const auto* o = b.operation == op ? object(b.argument) : nullptr;
    if (!o || o->interactions.empty()) continue;
    const domain::InteractionPose* best = &o->interactions.front();
    for (const auto& ip : o->interactions)
      if (std::hypot(ip.pose.x - from.x, ip.pose.y - from.y) < std::hypot(best->pose.x - from.x, best->pose.y - from.y))
        best = &ip;
    return best->pose.point();
  }
  for (const auto& b : scene.bindings.arm)
    if (const auto* o = b.operation == op ? object(b.argument) : nullptr) return o->position;
  return std::nullopt;
}

// What the checker found for step `d` (action `a`), drawn from where the robot stands (`at`, where the last drawn
// base path ended, which a base path moves on): its base path or arm poses, its reason, and when it found no path,
// where the robot tried to go. Prints the step's line.
void draw_motion(const domain::Scene& scene, const engine::GroundedTask& g, engine::ActionId a,
                 const engine::MotionVerdict& v, std::optional<domain::Point2>& at, translators::SceneDrawingStep& d) {
  const engine::MotionVerdict& shown = from_where_it_stands(v, at);
  d.status = engine::to_string(v.status);
  if (shown.path && shown.path->kind == engine::MotionPath::Kind::Base) {
    for (const auto& w : shown.path->waypoints) d.base_path.push_back({w[0], w[1]});
    if (!d.base_path.empty()) at = d.base_path.back();
  } else if (shown.path && shown.path->kind == engine::MotionPath::Kind::Arm) {
    for (const auto& w : shown.path->waypoints)
      d.arm_poses.push_back(domain::arm_points(scene.robot.arm, shown.path->base, w));
  }
  std::string reason = v.reason;
  if (&shown != &v) reason = shown.reason + v.reason.substr(v.from_each.front().reason.size());
  std::cout << fmt::format("step {}: {} {}: {}\n", d.number, g.action_name(a), engine::to_string(v.status), reason);
  d.reason = reason;
  if (d.base_path.empty() && d.arm_poses.empty()) {
    d.tried_from = at.value_or(scene.robot.start.point());
    d.tried_to = goal_of(scene, d.label, *d.tried_from);
    if (!d.tried_to) d.tried_from.reset();
  }
}

// The plan's steps from the initial state into `drawing`, each with what the motion checker found, and the doors each
// step opens or closes. Drawing stops at a step that is not applicable. exit_no when a step is not applicable or its
// motion is infeasible.
int draw_plan(const domain::Scene& scene, const domain::Task& task, const engine::GroundedTask& g,
              const translators::Plan& plan, const engine::MotionOptions& options, translators::SceneDrawing& drawing) {
  int code = exit_ok;
  engine::State s = g.initial_state();
  auto checker = engine::make_motion_checker(scene, g, options);
  std::optional<domain::Point2> at;  // where the last drawn base path ended
  std::vector<bool> open_before = drawing.door_open;
  drawing.door_changes.assign(scene.doors.size(), {});
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const auto& step = plan.steps[i];
    engine::ActionId a = g.find_action(step.schema, step.args, s);
    translators::SceneDrawingStep d;
    d.number = i + 1;
    d.label = a.valid() ? g.action_name(a) : task.domain().schema(step.schema).name;
    if (!a.valid() || !g.is_applicable(a, s)) {
      std::cout << fmt::format("step {}: not applicable in the symbolic state; drawing stops here\n", i + 1);
      d.status = "not applicable";
      d.reason = "its precondition does not hold in the symbolic state; drawing stops here";
      drawing.steps.push_back(std::move(d));
      return exit_no;
    }
    auto v = checker->check(g, s, a);
    d.status = "no motion";
    if (v.motion) {
      draw_motion(scene, g, a, v, at, d);
      if (v.status == engine::MotionStatus::Infeasible) code = exit_no;
    }
    drawing.steps.push_back(std::move(d));
    s = g.successor(s, a);
    std::vector<bool> open_after = doors_open(scene, g, s);
    for (std::size_t k = 0; k < open_after.size(); ++k)
      if (open_after[k] != open_before[k]) drawing.door_changes[k].push_back({i + 1, open_after[k]});
    open_before = std::move(open_after);
  }
  return code;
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
  drawing.title = "Scene " + loaded->scene.name;
  int code = exit_ok;
  if (loaded->problem) {
    const auto& task = loaded->problem->task;
    drawing.title += " \u00b7 task " + task->name();
    if (f.has("--plan")) drawing.title += " \u00b7 plan " + std::filesystem::path(f.get("--plan")).filename().string();
    if (!task->directive().empty()) drawing.subtitle = "\u201c" + task->directive() + "\u201d";
    engine::GroundingOptions go;
    go.may_change = task->interference_atoms();
    auto g = engine::ground(task, go);
    if (report(g.diagnostics())) return exit_usage;
    drawing.door_open = doors_open(loaded->scene, g.value(), g->initial_state());
    if (f.has("--plan")) {
      auto plan = translators::load_plan(f.get("--plan"), *task);
      if (report(plan.diagnostics())) return exit_usage;
      code = draw_plan(loaded->scene, *task, g.value(), plan.value(), options, drawing);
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
  return usage_error(args, domain::unknown_choice("subcommand", f.positional[0], {"check", "render"}));
}

const Registration reg{{"scene", "check a scene (geometry, motion) or draw it as SVG", run_scene}};

}  // namespace
}  // namespace t2r::tools
