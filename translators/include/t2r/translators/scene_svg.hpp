// Pictures of scenes: the floor plan, obstacles, doors (open or closed), objects, the robot, and the base and arm
// paths found for each plan step, numbered.
//
// Overview: the renderer knows only domain::Scene and plain point lists, so the caller (t2r scene render) turns the
// motion checker's paths into SceneDrawing steps (arm waypoints into joint positions with domain::arm_points).
//
//   SceneDrawing drawing;
//   drawing.door_open = {true};
//   drawing.steps.push_back({1, "GoTo(Microwave)", "feasible", base_points, {}});
//   std::string svg = render_scene_svg(scene, drawing);
#pragma once

#include <string>
#include <vector>

#include "t2r/domain/scene.hpp"

namespace t2r::translators {

struct SceneDrawingStep {
  std::size_t number = 0;                              // 1-based plan step
  std::string label;                                   // "GoTo(Microwave)"
  std::string status;                                  // "feasible", "infeasible", "unknown"
  std::vector<domain::Point2> base_path;               // the base's waypoints
  std::vector<std::vector<domain::Point2>> arm_poses;  // joint positions (shoulder .. end effector) per waypoint
};

struct SceneDrawing {
  std::vector<bool> door_open;  // per scene door; missing entries are drawn closed
  std::vector<SceneDrawingStep> steps;
  std::string title;  // defaults to the scene's name
};

// A standalone SVG document (1 unit = 1 cm on screen at 100 px per metre).
std::string render_scene_svg(const domain::Scene& scene, const SceneDrawing& drawing);

}  // namespace t2r::translators
