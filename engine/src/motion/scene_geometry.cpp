#include "scene_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "t2r/domain/diagnostic.hpp"

namespace t2r::engine::motion_detail {

using domain::Point2;
using domain::Pose2;

namespace {

BPolygon to_bpolygon(const domain::Polygon2& ring) {
  BPolygon p;
  for (const auto& q : ring) bg::append(p.outer(), BPoint(q.x, q.y));
  if (!ring.empty()) bg::append(p.outer(), BPoint(ring.front().x, ring.front().y));
  bg::correct(p);
  return p;
}

BMulti unite(const BMulti& a, const BPolygon& b) {
  BMulti out;
  bg::union_(a, b, out);
  return out;
}

}  // namespace

std::string fmt_point(Point2 p) { return fmt::format("({:.2f}, {:.2f})", p.x, p.y); }

SceneGeometry::SceneGeometry(const domain::Scene& s) : m_scene(s) {
  // A Scene made in code is not held to the reader's range; Boost.Geometry must not see what it would overflow on.
  domain::for_each_scene_number(m_scene, [this](const char* what, const std::string& name, double v) {
    if (m_error.empty() && !domain::in_scene_range(v))
      m_error = fmt::format("{}{} has the number {:g}, outside the ±{:.0f} a scene may hold", what,
                            name.empty() ? "" : " '" + name + "'", v, domain::max_scene_magnitude);
  });
  if (!m_error.empty()) return;
  try {
    build();
  } catch (const bg::exception& e) {
    m_error = fmt::format("Boost.Geometry cannot compute with the scene: {}", e.what());
  } catch (const boost::numeric::bad_numeric_cast& e) {
    m_error = fmt::format("Boost.Geometry cannot compute with the scene: {}", e.what());
  }
}

void SceneGeometry::build() {
  for (const auto& r : m_scene.rooms) {
    m_room_polygons.push_back(to_bpolygon(r.polygon));
    m_workspace = unite(m_workspace, m_room_polygons.back());
  }
  for (const auto& d : m_scene.doors) {
    m_door_polygons.push_back(to_bpolygon(d.polygon));
    m_workspace = unite(m_workspace, m_door_polygons.back());
  }
  const auto& robot = m_scene.robot;
  if (robot.shape == domain::RobotModel::Shape::Circle) {
    m_inscribed = robot.radius;
  } else {
    BPolygon fp = to_bpolygon(robot.footprint);
    double best = std::numeric_limits<double>::max();
    const auto& ring = fp.outer();
    for (std::size_t i = 0; i + 1 < ring.size(); ++i)
      best = std::min(best, bg::distance(BPoint(0, 0), BSegment(ring[i], ring[i + 1])));
    m_inscribed = bg::within(BPoint(0, 0), fp) ? best : 0.0;
  }
  if (m_workspace.empty()) {
    m_bounds = BBox(BPoint(-1, -1), BPoint(1, 1));
  } else {
    bg::envelope(m_workspace, m_bounds);
  }
  double margin = 0.5 + footprint_radius();
  m_bounds = BBox(BPoint(m_bounds.min_corner().x() - margin, m_bounds.min_corner().y() - margin),
                  BPoint(m_bounds.max_corner().x() + margin, m_bounds.max_corner().y() + margin));
  bg::convert(m_bounds, m_bounds_polygon);
  m_extent = std::max(m_bounds.max_corner().x() - m_bounds.min_corner().x(),
                      m_bounds.max_corner().y() - m_bounds.min_corner().y());
}

double SceneGeometry::footprint_radius() const {
  const auto& robot = m_scene.robot;
  if (robot.shape == domain::RobotModel::Shape::Circle) return robot.radius;
  double r = 0;
  for (const auto& p : robot.footprint) r = std::max(r, std::hypot(p.x, p.y));
  return r;
}

World& SceneGeometry::world(DoorMask closed) {
  auto it = m_worlds.find(closed);
  if (it != m_worlds.end()) return it->second;
  World w;
  BMulti outside;
  bg::difference(m_bounds_polygon, m_workspace, outside);
  w.base_blocked = outside;
  w.base_parts.push_back({"the walls", outside});
  // A mobile robot's arm cannot reach through walls either; a fixed arm stands at the edge of its table.
  if (m_scene.robot.kind == domain::RobotModel::Kind::Mobile) {
    w.arm_blocked = outside;
    w.arm_parts.push_back({"the walls", outside});
  }
  for (std::size_t i = 0; i < m_scene.obstacles.size(); ++i) {
    const auto& o = m_scene.obstacles[i];
    BPolygon p = to_bpolygon(o.polygon);
    if (o.blocks_base) {
      w.base_blocked = unite(w.base_blocked, p);
      w.base_parts.push_back({o.name, BMulti{p}});
    }
    if (o.blocks_arm) {
      w.arm_blocked = unite(w.arm_blocked, p);
      w.arm_parts.push_back({o.name, BMulti{p}});
    }
  }
  for (std::size_t i = 0; i < m_scene.doors.size(); ++i) {
    if (((closed >> i) & 1u) == 0) continue;
    const BPolygon& p = m_door_polygons[i];
    std::string what = fmt::format("{} (closed)", m_scene.doors[i].name);
    w.base_blocked = unite(w.base_blocked, p);
    w.arm_blocked = unite(w.arm_blocked, p);
    w.base_parts.push_back({what, BMulti{p}});
    w.arm_parts.push_back({what, BMulti{p}});
  }
  return m_worlds.emplace(closed, std::move(w)).first->second;
}

const BMulti& SceneGeometry::free_space(World& w) {
  if (!w.free_ready) {
    BMulti grown;
    if (m_inscribed > 0 && !w.base_blocked.empty()) {
      bg::strategy::buffer::distance_symmetric<double> dist(m_inscribed);
      bg::strategy::buffer::join_round join(32);
      bg::strategy::buffer::end_round end(32);
      bg::strategy::buffer::point_circle circle(32);
      bg::strategy::buffer::side_straight side;
      bg::buffer(w.base_blocked, grown, dist, side, join, end, circle);
    } else {
      grown = w.base_blocked;
    }
    bg::difference(m_bounds_polygon, grown, w.free_space);
    w.free_ready = true;
  }
  return w.free_space;
}

int SceneGeometry::component(const BMulti& free, Point2 p) const {
  for (std::size_t i = 0; i < free.size(); ++i) {
    if (bg::covered_by(BPoint(p.x, p.y), free[i])) return static_cast<int>(i);
  }
  return -1;
}

BPolygon SceneGeometry::footprint_at(const Pose2& pose) const {
  BPolygon p;
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  for (const auto& q : m_scene.robot.footprint)
    bg::append(p.outer(), BPoint(pose.x + c * q.x - s * q.y, pose.y + s * q.x + c * q.y));
  if (!m_scene.robot.footprint.empty()) bg::append(p.outer(), p.outer().front());
  bg::correct(p);
  return p;
}

bool SceneGeometry::base_hits(const Pose2& pose, const BMulti& shape) const {
  if (m_scene.robot.shape == domain::RobotModel::Shape::Circle)
    return shape.empty() ? false : bg::distance(BPoint(pose.x, pose.y), shape) <= m_scene.robot.radius;
  return bg::intersects(footprint_at(pose), shape);
}

bool SceneGeometry::base_valid(const Pose2& pose, const World& w) const {
  if (pose.x < m_bounds.min_corner().x() || pose.x > m_bounds.max_corner().x() || pose.y < m_bounds.min_corner().y() ||
      pose.y > m_bounds.max_corner().y())
    return false;
  return !base_hits(pose, w.base_blocked);
}

std::string SceneGeometry::base_collision(const Pose2& pose, const World& w) const {
  std::vector<std::string> hit;
  for (const auto& part : w.base_parts) {
    if (base_hits(pose, part.shape)) hit.push_back(part.what);
  }
  return hit.empty() ? "the scene's bounds" : domain::spoken_list(hit, " and ");
}

bool SceneGeometry::arm_hits(const std::vector<Point2>& pts, const BMulti& shape) const {
  if (shape.empty()) return false;
  const double half = m_scene.robot.arm.link_width / 2;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    BSegment seg(BPoint(pts[i].x, pts[i].y), BPoint(pts[i + 1].x, pts[i + 1].y));
    if (bg::distance(seg, shape) <= half) return true;
  }
  return false;
}

std::string SceneGeometry::arm_collision(const std::vector<Point2>& pts, const World& w) const {
  std::vector<std::string> hit;
  for (const auto& part : w.arm_parts) {
    if (arm_hits(pts, part.shape)) hit.push_back(part.what);
  }
  return domain::spoken_list(hit, " and ");
}

std::string SceneGeometry::place_name(Point2 p) const {
  for (std::size_t i = 0; i < m_room_polygons.size(); ++i) {
    if (bg::covered_by(BPoint(p.x, p.y), m_room_polygons[i])) return m_scene.rooms[i].name;
  }
  for (std::size_t i = 0; i < m_door_polygons.size(); ++i) {
    if (bg::covered_by(BPoint(p.x, p.y), m_door_polygons[i])) return "the doorway of " + m_scene.doors[i].name;
  }
  return fmt_point(p);
}

std::string SceneGeometry::door_cause(const Pose2& start, const Pose2& goal, DoorMask closed) {
  std::vector<std::string> single;
  for (std::size_t i = 0; i < m_scene.doors.size(); ++i) {
    if (((closed >> i) & 1u) == 0) continue;
    World& w = world(closed & ~(DoorMask{1} << i));
    const BMulti& free = free_space(w);
    int a = component(free, start.point()), b = component(free, goal.point());
    if (a >= 0 && a == b) single.push_back(m_scene.doors[i].name);
  }
  if (!single.empty())
    return single.size() == 1
               ? single[0] + " is closed"
               : fmt::format("{} are closed (opening any one would do)", domain::spoken_list(single, " and "));
  if (closed != 0) {
    World& w = world(0);
    const BMulti& free = free_space(w);
    int a = component(free, start.point()), b = component(free, goal.point());
    if (a >= 0 && a == b) {
      std::vector<std::string> names;
      for (std::size_t i = 0; i < m_scene.doors.size(); ++i) {
        if (((closed >> i) & 1u) != 0) names.push_back(m_scene.doors[i].name);
      }
      return fmt::format("{} are closed", domain::spoken_list(names, " and "));
    }
  }
  return "walls and furniture leave no passage wide enough for the robot";
}

}  // namespace t2r::engine::motion_detail
