// Pictures of scenes: the floor plan, obstacles, doors, objects, the robot, and the base and arm paths found for each
// plan step, numbered, with a title, a legend, a scale bar and the list of steps with their verdicts.
//
// Overview: the renderer knows only domain::Scene and plain point lists, so the caller (t2r scene render) turns the
// motion checker's paths into SceneDrawing steps (arm waypoints into joint positions with domain::arm_points).
// The picture is scaled to the scene (about 1000 px wide whatever its size in metres); labels keep a fixed size and
// are placed so that none covers another (the first free place around their anchor, with a leader line when it had
// to move). An infeasible step has no path: it is drawn as a dashed line in its own colour from where it was tried to
// where it was going, with its step number and the verdict's reason. A door is drawn in its initial state and,
// when the plan opens or closes it, annotated with the steps that do ("Door1: closed, opened at step 4").
//
//   SceneDrawing drawing;
//   drawing.door_open = {false};
//   drawing.door_changes = {{{4, true}}};  // Door1 opens with step 4
//   drawing.steps.push_back({1, "GoTo(Microwave)", "feasible", base_points, {}});
//   std::string svg = render_scene_svg(scene, drawing);
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "t2r/domain/scene.hpp"

namespace t2r::translators {

struct SceneDrawingStep {
  std::size_t number = 0;                              // 1-based plan step
  std::string label;                                   // "GoTo(Microwave)"
  std::string status;                                  // "feasible", "infeasible", "unknown", "no motion",
                                                       // "not applicable" (symbolically)
  std::vector<domain::Point2> base_path;               // the base's waypoints
  std::vector<std::vector<domain::Point2>> arm_poses;  // joint positions (shoulder .. end effector) per waypoint
  std::string reason = {};                             // the verdict's reason: shown for steps that are not feasible
  // A step without a path (infeasible, unknown): from where it was tried to where it was going.
  std::optional<domain::Point2> tried_from = {}, tried_to = {};
};

struct DoorChange {
  std::size_t step = 0;  // the step after which the door is ...
  bool open = false;     // ... open (or closed)
};

struct SceneDrawing {
  std::vector<bool> door_open;  // per scene door, before the first step; missing entries are drawn closed
  std::vector<SceneDrawingStep> steps;
  std::string title;                                  // defaults to the scene's name
  std::vector<std::vector<DoorChange>> door_changes;  // per scene door, in step order
  std::string subtitle;                               // a line under the title (the task's directive)
};

// A standalone SVG document, 1 px = 1 / scale metres with the scale chosen for the scene.
std::string render_scene_svg(const domain::Scene& scene, const SceneDrawing& drawing);

}  // namespace t2r::translators
