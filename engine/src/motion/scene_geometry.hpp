// Private to engine/src/motion: the scene's collision geometry, in Boost.Geometry polygons and without OMPL. The
// planner (ompl_planner.cpp) asks it whether a base pose or an arm pose is free, what it hits, and whether start and
// goal lie in separate parts of the free space; it builds the obstacles of each combination of closed doors once.
// Not thread-safe: the worlds are made on first use.
#pragma once

#include <map>
#include <string>
#include <vector>

// Boost.Geometry's round buffer join trips GCC's -Wmaybe-uninitialized inside the library when inlined here.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/geometry.hpp>
#pragma GCC diagnostic pop

#include "motion_planner.hpp"
#include "t2r/domain/scene.hpp"

namespace t2r::engine::motion_detail {

namespace bg = boost::geometry;

using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint>;
using BMulti = bg::model::multi_polygon<BPolygon>;
using BSegment = bg::model::segment<BPoint>;
using BBox = bg::model::box<BPoint>;

// A named collision shape, to say what a pose hits.
struct Named {
  std::string what;  // "Table", "door Door1 (closed)", "the walls"
  BMulti shape;
};

// The obstacles for one combination of closed doors.
struct World {
  BMulti base_blocked;  // everything outside the rooms and doorways, base obstacles, closed doors
  BMulti arm_blocked;   // arm obstacles and closed doors
  std::vector<Named> base_parts, arm_parts;
  bool free_ready = false;
  BMulti free_space;  // for the inscribed disc; computed on first need
};

// "(1.00, 2.50)": a point as the reasons print it.
std::string fmt_point(domain::Point2 p);

class SceneGeometry {
 public:
  // Checks the scene's numbers and builds its shapes. When either fails, error() says why and the geometry must not
  // be asked anything else.
  explicit SceneGeometry(const domain::Scene& s);

  const domain::Scene& scene() const { return m_scene; }
  // Why the scene's geometry cannot be used (a number beyond the scene range, or Boost.Geometry gave up on it);
  // empty when it can.
  const std::string& error() const { return m_error; }
  // The workspace's envelope, grown so the footprint fits at its edges.
  const BBox& bounds() const { return m_bounds; }
  // The radius of the disc the footprint contains, around the base origin (0 when it contains none).
  double inscribed() const { return m_inscribed; }
  double footprint_radius() const;

  World& world(DoorMask closed);
  // The free space of the inscribed disc's centre: the bounds without the base obstacles grown by its radius.
  const BMulti& free_space(World& w);
  // Which connected part of the free space holds p; -1 for none.
  int component(const BMulti& free, domain::Point2 p) const;
  // Which closed doors separate start from goal: the smallest single door whose opening connects them, else all.
  std::string door_cause(const domain::Pose2& start, const domain::Pose2& goal, DoorMask closed);

  bool base_valid(const domain::Pose2& pose, const World& w) const;
  std::string base_collision(const domain::Pose2& pose, const World& w) const;
  bool arm_hits(const std::vector<domain::Point2>& pts, const BMulti& shape) const;
  std::string arm_collision(const std::vector<domain::Point2>& pts, const World& w) const;
  // The room (or doorway) that holds `p`; its coordinates when none does.
  std::string place_name(domain::Point2 p) const;

 private:
  void build();
  BPolygon footprint_at(const domain::Pose2& pose) const;
  bool base_hits(const domain::Pose2& pose, const BMulti& shape) const;

  domain::Scene m_scene;
  BMulti m_workspace;  // rooms and doorways
  BBox m_bounds;
  BPolygon m_bounds_polygon;
  std::vector<BPolygon> m_room_polygons, m_door_polygons;
  double m_inscribed = 0;
  double m_extent = 1;
  std::map<DoorMask, World> m_worlds;
  std::string m_error;
};

}  // namespace t2r::engine::motion_detail
