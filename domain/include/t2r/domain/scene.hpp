// The geometry of a task family: a 2-D floor plan, the robot, and how it is tied to the symbolic model.
//
// Overview: a Scene is plain data (read by translators/scene_json.hpp, checked by engine/motion/feasibility.hpp,
// drawn by translators/scene_svg.hpp). It has no behaviour beyond the arm's forward kinematics, which the checker and
// the renderer must agree on. Units are metres and radians; polygons are open rings (the last point is not repeated).
//
// How symbolic meets geometric (SceneBindings):
//   - `robot_at` names a unary predicate (`near(x)`): where it holds, the robot's base stands at x's interaction pose;
//     where none holds it stands at its start pose.
//   - `placed_in` optionally names a binary predicate (`in(x, r)`): while it holds, x is at r's position (at its own
//     position when r is a surface such as a table).
//   - each door names the ground literal that says it is open (`open(Door1)` or `not closed(Door1)`); a door that is
//   not open is an obstacle.
//   - `navigation` operations (`GoTo`, argument 0 is the destination) get a base path, `arm` operations (`Pick`,
//     argument 0 is the target) an arm path; every other operation needs no motion.
//
//   Scene s = translators::read_scene(source).value();
//   auto checker = engine::make_motion_checker(s, grounded, {});
#pragma once

#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace t2r::domain {

struct Point2 {
  double x = 0, y = 0;
  friend bool operator==(const Point2&, const Point2&) = default;
};

struct Pose2 {
  double x = 0, y = 0, theta = 0;
  Point2 point() const { return {x, y}; }
  friend bool operator==(const Pose2&, const Pose2&) = default;
};

using Polygon2 = std::vector<Point2>;

// `where` fields hold the element's JSON pointer (`/doors/0`) so that later checks can name it.
struct SceneRoom {
  std::string name;
  Polygon2 polygon;
  std::string where;
};

struct SceneObstacle {
  std::string name;
  Polygon2 polygon;
  bool blocks_base = true;  // furniture stops the base ...
  bool blocks_arm = false;  // ... but the arm usually reaches over it; walls set both
  std::string where;
};

struct SceneDoor {
  std::string name;
  Polygon2 polygon;                    // the doorway leaf; an obstacle while the door is not open
  std::string open_predicate;          // `open` of `open(Door1)`
  std::vector<std::string> open_args;  // `Door1`
  bool open_negated = false;           // `not closed(Door1)`: the door is open while the atom is false
  std::string where;
};

struct SceneObject {
  std::string name;  // a task object or a domain constant
  Point2 position;
  bool has_interaction = false;
  Pose2 interaction;     // where the base stands to act on it (mobile robots)
  bool surface = false;  // a table: what is placed on it keeps its own position
  std::string where;
};

struct ArmModel {
  Point2 mount;                                   // shoulder, in the base frame
  std::vector<double> links;                      // link lengths, shoulder first
  std::vector<std::pair<double, double>> limits;  // joint limits (relative angles), one per link
  std::vector<double> rest;                       // rest configuration, inside the limits
  double link_width = 0.04;
};

struct RobotModel {
  enum class Kind { Mobile, Fixed };
  enum class Shape { Circle, Polygon };
  Kind kind = Kind::Mobile;
  Shape shape = Shape::Circle;
  double radius = 0.3;  // Circle
  Polygon2 footprint;   // Polygon, in the base frame
  Pose2 start;
  bool has_arm = false;
  ArmModel arm;
  std::string where;
};

struct OperationBinding {
  std::string operation;
  std::size_t argument = 0;  // which argument is the destination (navigation) or the target (arm)
  std::string where;
};

struct SceneBindings {
  std::string robot_at;   // unary predicate, may be empty (fixed robots)
  std::string placed_in;  // binary predicate, may be empty
  std::vector<OperationBinding> navigation, arm;
  std::string where;
};

struct Scene {
  std::string name;
  std::string file;  // where it was read from, for messages ("" when built in code)
  std::vector<SceneRoom> rooms;
  std::vector<SceneObstacle> obstacles;
  std::vector<SceneDoor> doors;
  std::vector<SceneObject> objects;
  RobotModel robot;
  SceneBindings bindings;
};

// Joint positions of a planar arm: the shoulder first, the end effector last. Link i's absolute angle is the base's
// heading plus the sum of the relative joint angles q[0..i].
inline std::vector<Point2> arm_points(const ArmModel& arm, const Pose2& base, const std::vector<double>& q) {
  const double c = std::cos(base.theta), s = std::sin(base.theta);
  Point2 p{base.x + c * arm.mount.x - s * arm.mount.y, base.y + s * arm.mount.x + c * arm.mount.y};
  std::vector<Point2> out{p};
  double angle = base.theta;
  for (std::size_t i = 0; i < arm.links.size() && i < q.size(); ++i) {
    angle += q[i];
    p = {p.x + arm.links[i] * std::cos(angle), p.y + arm.links[i] * std::sin(angle)};
    out.push_back(p);
  }
  return out;
}

}  // namespace t2r::domain
