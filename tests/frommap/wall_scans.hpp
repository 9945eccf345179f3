#pragma once
// The simulator's and the localiser's wall queries without the segment grid:
// a scan of every wall, as they were before it. What the grid must agree
// with (test_big_maps.cpp), and what benchmarks/maps compares it with.

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "behaviors/artifacts.hpp"
#include "localisation/map_walls.hpp"
#include "sim/world.hpp"

namespace tino::test {

inline std::optional<sim::RayHit> scan_ray(const std::vector<map::Segment>& walls, map::Point o, double heading,
                                           double range) {
  const double rx = std::cos(heading), ry = std::sin(heading);
  std::optional<sim::RayHit> best;
  for (const auto& s : walls) {
    const double sx = s.b.x - s.a.x, sy = s.b.y - s.a.y;
    const double denom = rx * sy - ry * sx;
    if (std::abs(denom) < 1e-12) continue;
    const double qx = s.a.x - o.x, qy = s.a.y - o.y;
    const double t = (qx * sy - qy * sx) / denom, u = (qx * ry - qy * rx) / denom;
    if (t < 0 || t > range || u < 0 || u > 1 || (best && t >= best->distance_mm)) continue;
    best = sim::RayHit{t, 0, {o.x + t * rx, o.y + t * ry}};
  }
  return best;
}

inline double scan_clearance(const std::vector<map::Segment>& walls, map::Point p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& s : walls) best = std::min(best, sim::distance_to_segment(p, s));
  return best;
}

inline std::vector<const localisation::MapWall*> scan_near(const localisation::WallMap& walls, map::Point p,
                                                           double radius_mm) {
  std::vector<const localisation::MapWall*> found;
  for (const auto& wall : walls.walls()) {
    const map::Point q = behaviors::project(p, wall.segment);
    if (std::hypot(q.x - p.x, q.y - p.y) <= radius_mm) found.push_back(&wall);
  }
  return found;
}

}  // namespace tino::test
