#include "localisation/map_walls.hpp"

#include <cmath>
#include <numbers>

#include "behaviors/artifacts.hpp"
#include "behaviors/lps.hpp"
#include "geometry/geometry.hpp"

namespace tino::localisation {

namespace {

// Two lines closer than this are one (maps are drawn to the millimetre).
constexpr double kSameLineRad = geometry::deg_to_rad(0.5);
constexpr double kSameLineMm = 20;

bool same_line(const Line& a, const Line& b) {
  const double turn = std::abs(geometry::normalise_angle(a.alpha_rad - b.alpha_rad));
  if (turn < kSameLineRad) return std::abs(a.r_mm - b.r_mm) < kSameLineMm;
  // A line through the origin may come out with the opposite normal.
  if (std::abs(turn - std::numbers::pi) < kSameLineRad) return a.r_mm + b.r_mm < kSameLineMm;
  return false;
}

}  // namespace

Line line_through(map::Point a, map::Point b) {
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  const double nx = -(b.y - a.y) / length, ny = (b.x - a.x) / length;
  const double r = nx * a.x + ny * a.y;
  return r >= 0 ? Line{std::atan2(ny, nx), r} : Line{std::atan2(-ny, -nx), -r};
}

WallMap::WallMap(const map::Map& map) {
  std::vector<std::pair<map::Segment, bool>> segments;
  for (const auto& line : map.lines) segments.push_back({line, false});
  for (const auto& door : map.doors) segments.push_back({door.gap, true});
  std::vector<Line> distinct;
  for (const auto& [segment, door] : segments) {
    if (segment.length() <= 0) continue;
    const Line line = line_through(segment.a, segment.b);
    int id = 0;
    while (id < static_cast<int>(distinct.size()) && !same_line(distinct[id], line)) ++id;
    if (id == static_cast<int>(distinct.size())) distinct.push_back(line);
    walls_.push_back({segment, line, id, door});
  }
  std::vector<map::Segment> segments_only;
  segments_only.reserve(walls_.size());
  for (const MapWall& wall : walls_) segments_only.push_back(wall.segment);
  grid_ = map::SegmentGrid(segments_only);
}

std::vector<const MapWall*> WallMap::near(map::Point p, double radius_mm) const {
  std::vector<const MapWall*> found;
  for (const std::uint32_t i : grid_.candidates(map::box_around(p, p, radius_mm))) {
    const MapWall& wall = walls_[i];
    const map::Point nearest = behaviors::project(p, wall.segment);
    if (std::hypot(nearest.x - p.x, nearest.y - p.y) <= radius_mm) found.push_back(&wall);
  }
  return found;
}

}  // namespace tino::localisation
