// The geometry of a scene, judged with Boost.Geometry: each polygon on its own while the scene is read, then the whole
// scene (names, objects inside rooms, the robot's start). The one file of the reader that includes Boost.Geometry.
#include <cmath>
#include <set>

#include <fmt/format.h>
// Boost.Geometry's envelope and buffer code trips GCC's -Wmaybe-uninitialized inside the library when inlined here.
#pragma GCC diagnostic push
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <boost/geometry.hpp>
#pragma GCC diagnostic pop

#include "scene_reading.hpp"
#include "t2r/domain/names.hpp"

namespace t2r::translators::scene_reading {

namespace {

using domain::Polygon2;
using domain::Pose2;
using domain::RobotModel;
using domain::Scene;

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint>;
using BMulti = bg::model::multi_polygon<BPolygon>;
using BSegment = bg::model::segment<BPoint>;

BPolygon to_bpolygon(const Polygon2& ring) {
  BPolygon p;
  for (const auto& q : ring) bg::append(p.outer(), BPoint(q.x, q.y));
  if (!ring.empty()) bg::append(p.outer(), BPoint(ring.front().x, ring.front().y));
  bg::correct(p);
  return p;
}

// Boost.Geometry throws when it cannot compute with some input (an overflow in its integer rescaling, a turn it
// cannot classify). Numbers in range should never get there; if one does, it is the scene's problem, told as such.
void geometry_failed(Context& cx, const std::string& pointer, const std::string& what, const std::exception& e) {
  cx.error("E612", pointer, fmt::format("Boost.Geometry cannot compute with {}: {}", what, e.what()))
      .note("simplify the shape, or move it closer to the origin");
}

void check_simple(const Polygon2& polygon, const std::string& p, const std::string& what, Context& cx) {
  BPolygon poly = to_bpolygon(polygon);
  bg::validity_failure_type failure;
  if (bg::intersects(poly)) {
    cx.error("E602", p, fmt::format("the polygon of {} intersects itself", what))
        .note("list the corners in order around the outline, without crossing edges");
  } else if (!bg::is_valid(poly, failure)) {
    std::string why = failure == bg::failure_self_intersections ? "intersects itself"
                      : failure == bg::failure_spikes           ? "has a spike (an edge that turns back on itself)"
                      : failure == bg::failure_few_points       ? "has too few distinct points"
                                                                : "is not a simple polygon";
    cx.error("E602", p, fmt::format("the polygon of {} {}", what, why))
        .note("list the corners in order around the outline, without crossing edges");
  } else if (bg::area(poly) <= 1e-12) {
    cx.error("E602", p, fmt::format("the polygon of {} has no area", what));
  }
}

// The rooms and doors united into the space the robot may be in, and their names checked on the way (E608); none
// when a polygon is not valid (reported already).
std::optional<BMulti> workspace_of(const Scene& s, Context& cx) {
  std::set<std::string> names;
  auto unique = [&](const std::string& n, const std::string& where, const char* what) {
    if (n.empty()) return;
    if (!names.insert(std::string(what) + ":" + domain::to_lower(n)).second)
      cx.error("E608", where, fmt::format("a second {} named '{}'", what, n));
  };
  BMulti workspace;
  bool polygons_ok = true;
  auto add = [&](const Polygon2& poly) {
    BPolygon bp = to_bpolygon(poly);
    if (poly.size() < 3 || !bg::is_valid(bp)) {
      polygons_ok = false;
      return;
    }
    BMulti out;
    bg::union_(workspace, bp, out);
    workspace = out;
  };
  for (const auto& r : s.rooms) {
    unique(r.name, r.where, "room");
    add(r.polygon);
  }
  for (const auto& d : s.doors) {
    unique(d.name, d.where, "door");
    add(d.polygon);
  }
  for (const auto& o : s.obstacles) unique(o.name, o.where, "obstacle");
  for (const auto& o : s.objects) unique(o.name, o.where, "object");
  if (!polygons_ok || workspace.empty()) return std::nullopt;
  return workspace;
}

// Each object, its interaction poses and reach points inside some room or door (E603).
void check_objects_inside(const Scene& s, const BMulti& workspace, Context& cx) {
  auto room_list = [&] {
    std::string out;
    for (std::size_t i = 0; i < s.rooms.size() && i < 4; ++i) out += (i ? ", " : "") + s.rooms[i].name;
    return out;
  };
  for (const auto& o : s.objects) {
    if (!bg::covered_by(BPoint(o.position.x, o.position.y), workspace))
      cx.error("E603", o.where + "/position",
               fmt::format("object '{}' at ({:g}, {:g}) is outside every room ({})", o.name, o.position.x, o.position.y,
                           room_list()));
    for (const auto& ip : o.interactions) {
      if (!bg::covered_by(BPoint(ip.pose.x, ip.pose.y), workspace))
        cx.error("E603", ip.where,
                 fmt::format("the interaction pose of '{}' at ({:g}, {:g}) is outside every room", o.name, ip.pose.x,
                             ip.pose.y));
      // A reach point comes with an entry {"pose": ..., "reach": ...}, whose pose `where` names.
      const std::string entry = ip.where.substr(0, ip.where.rfind('/'));
      if (ip.reach && !bg::covered_by(BPoint(ip.reach->x, ip.reach->y), workspace))
        cx.error("E603", entry + "/reach",
                 fmt::format("the reach point of '{}' at ({:g}, {:g}) is outside every room", o.name, ip.reach->x,
                             ip.reach->y));
    }
  }
}

// A circular base at `start` inside the workspace, and clear of its walls and holes by its radius.
bool circle_inside(const BPoint& centre, double radius, const BMulti& workspace) {
  if (!bg::covered_by(centre, workspace)) return false;
  bool inside = true;
  for (const auto& poly : workspace) {
    bg::model::linestring<BPoint> edge(poly.outer().begin(), poly.outer().end());
    if (bg::covered_by(centre, poly) && bg::distance(centre, edge) < radius) inside = false;
    for (const auto& inner : poly.inners()) {
      bg::model::linestring<BPoint> hole(inner.begin(), inner.end());
      if (bg::distance(centre, hole) < radius) inside = false;
    }
  }
  return inside;
}

// A mobile robot's base at its start pose: inside the walls and clear of every obstacle that blocks the base (E606).
void check_base_start(const Scene& s, const BMulti& workspace, Context& cx) {
  const RobotModel& robot = s.robot;
  const Pose2 start = robot.start;
  const BPoint centre(start.x, start.y);
  const bool circle = robot.shape == RobotModel::Shape::Circle;
  BPolygon footprint;
  if (!circle) {
    const double c = std::cos(start.theta), sn = std::sin(start.theta);
    Polygon2 moved;
    for (const auto& q : robot.footprint) moved.push_back({start.x + c * q.x - sn * q.y, start.y + sn * q.x + c * q.y});
    footprint = to_bpolygon(moved);
  }
  auto hits = [&](const BPolygon& shape) {
    if (circle) return bg::distance(centre, shape) < robot.radius;
    return bg::intersects(footprint, shape) && !bg::touches(footprint, shape);
  };
  const bool inside = circle ? circle_inside(centre, robot.radius, workspace) : bg::covered_by(footprint, workspace);
  if (!inside)
    cx.error("E606", robot.where + "/start",
             fmt::format("the robot starts in collision: its footprint at ({:g}, {:g}) overlaps the walls", start.x,
                         start.y));
  for (const auto& o : s.obstacles) {
    if (o.blocks_base && o.polygon.size() >= 3 && hits(to_bpolygon(o.polygon)))
      cx.error("E606", robot.where + "/start", fmt::format("the robot starts in collision with obstacle '{}'", o.name))
          .note(fmt::format("the obstacle is {}", o.where));
  }
}

// The arm at rest clear of every obstacle that blocks the arm (E606, the first link that hits each).
void check_arm_rest(const Scene& s, Context& cx) {
  const RobotModel& robot = s.robot;
  auto pts = domain::arm_points(robot.arm, robot.start, robot.arm.rest);
  for (const auto& o : s.obstacles) {
    if (!o.blocks_arm || o.polygon.size() < 3) continue;
    BPolygon poly = to_bpolygon(o.polygon);
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      if (bg::distance(BSegment(BPoint(pts[i].x, pts[i].y), BPoint(pts[i + 1].x, pts[i + 1].y)), poly) <
          robot.arm.link_width / 2) {
        cx.error(
            "E606", robot.where + "/arm/rest",
            fmt::format("the robot starts in collision: link {} of the arm at rest hits obstacle '{}'", i, o.name));
        break;
      }
    }
  }
}

void check_geometry_of(const Scene& s, Context& cx) {
  const std::optional<BMulti> workspace = workspace_of(s, cx);
  if (!workspace) return;
  check_objects_inside(s, *workspace, cx);
  if (s.robot.kind == RobotModel::Kind::Mobile) check_base_start(s, *workspace, cx);
  if (s.robot.has_arm && s.robot.arm.rest.size() == s.robot.arm.links.size()) check_arm_rest(s, cx);
}

}  // namespace

void check_polygon(const Polygon2& polygon, const std::string& pointer, const std::string& what, Context& cx) {
  try {
    check_simple(polygon, pointer, what, cx);
  } catch (const bg::exception& e) {
    geometry_failed(cx, pointer, fmt::format("the polygon of {}", what), e);
  } catch (const boost::numeric::bad_numeric_cast& e) {
    geometry_failed(cx, pointer, fmt::format("the polygon of {}", what), e);
  }
}

void check_geometry(const Scene& s, Context& cx) {
  try {
    check_geometry_of(s, cx);
  } catch (const bg::exception& e) {
    geometry_failed(cx, "", "the scene's geometry", e);
  } catch (const boost::numeric::bad_numeric_cast& e) {
    geometry_failed(cx, "", "the scene's geometry", e);
  }
}

}  // namespace t2r::translators::scene_reading
