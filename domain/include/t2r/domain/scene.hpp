// The geometry of a task family: a 2-D floor plan, the robot, and how it is tied to the symbolic model.
//
// Overview: a Scene is plain data (read by translators/scene_json.hpp, checked by engine/motion/feasibility.hpp,
// drawn by translators/scene_svg.hpp). It has no behaviour beyond the arm's forward kinematics and the point the arm
// reaches for, which the checker and the renderer must agree on. Units are metres and radians; polygons are open rings
// (the last point is not repeated).
//
// How symbolic meets geometric (SceneBindings):
//   - `robot_at` names a unary predicate (`near(x)`): where it holds, the robot's base stands at one of x's
//     interaction poses; where none holds it stands at its start pose. A place may have several interaction poses (a
//     door has one on each side): GoTo(x) goes to whichever one it can reach, and since the state does not say which
//     one that was, an action at x must be feasible from each of them.
//   - `placed_in` optionally names a binary predicate (`in(x, r)`): while it holds, x is where the arm reaches for r
//     (at its own position when r is a surface such as a table).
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
#include <optional>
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

// One place where the base can stand to act on an object.
struct InteractionPose {
  Pose2 pose;
  // Where the arm reaches for the object from here (a door's handle on this side); unset: the object's position.
  std::optional<Point2> reach;
  std::string where;  // JSON pointer of the pose: `/objects/3/interaction/0`, or `.../1/pose` in an object entry
};

struct SceneObject {
  std::string name;  // a task object or a domain constant
  Point2 position;
  std::vector<InteractionPose> interactions;  // where the base may stand to act on it (mobile robots); empty: nowhere
  bool surface = false;                       // a table: what is placed on it keeps its own position
  std::string where;

  bool has_interaction() const { return !interactions.empty(); }
  // Where the arm reaches for this object (or for what is inside it) with the base at interaction pose i.
  Point2 reach_from(std::size_t i) const {
    return i < interactions.size() && interactions[i].reach ? *interactions[i].reach : position;
  }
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

// Every number of a scene lies within ±max_scene_magnitude: coordinates and lengths in metres, angles in radians. The
// reader refuses others (E511), and the motion checker does not compute with a scene made in code beyond it:
// Boost.Geometry overflows on such numbers, and motions in so large a space cannot be checked at centimetres.
inline constexpr double max_scene_magnitude = 1e6;

inline bool in_scene_range(double v) { return std::abs(v) <= max_scene_magnitude; }  // false for NaN and infinities

// Calls f(what, name, value) for every number of the scene; `what` says what holds it ("room", "the robot's arm") and
// `name` names that element ("" for the robot).
template <class F>
void for_each_scene_number(const Scene& s, F&& f) {
  auto polygon = [&](const char* what, const std::string& name, const Polygon2& p) {
    for (const auto& q : p) {
      f(what, name, q.x);
      f(what, name, q.y);
    }
  };
  for (const auto& r : s.rooms) polygon("room", r.name, r.polygon);
  for (const auto& o : s.obstacles) polygon("obstacle", o.name, o.polygon);
  for (const auto& d : s.doors) polygon("door", d.name, d.polygon);
  for (const auto& o : s.objects) {
    f("object", o.name, o.position.x);
    f("object", o.name, o.position.y);
    for (const auto& ip : o.interactions) {
      for (double v : {ip.pose.x, ip.pose.y, ip.pose.theta}) f("object", o.name, v);
      if (ip.reach) {
        f("object", o.name, ip.reach->x);
        f("object", o.name, ip.reach->y);
      }
    }
  }
  const RobotModel& r = s.robot;
  static const std::string none;
  f("the robot", none, r.radius);
  polygon("the robot", none, r.footprint);
  for (double v : {r.start.x, r.start.y, r.start.theta}) f("the robot", none, v);
  if (r.has_arm) {
    const ArmModel& a = r.arm;
    for (double v : {a.mount.x, a.mount.y, a.link_width}) f("the robot's arm", none, v);
    for (double v : a.links) f("the robot's arm", none, v);
    for (const auto& [low, high] : a.limits) {
      f("the robot's arm", none, low);
      f("the robot's arm", none, high);
    }
    for (double v : a.rest) f("the robot's arm", none, v);
  }
}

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
