#include "localisation/wall_ends.hpp"

#include <cmath>

namespace tino::localisation {

namespace {

// Maps are drawn to the millimetre: ends closer than this meet.
constexpr double kMeetMm = 30;

double distance(geometry::Point a, map::Point b) { return std::hypot(a.x - b.x, a.y - b.y); }

}  // namespace

WallEnds::WallEnds(const WallMap& walls) {
  const auto& all = walls.walls();
  for (const auto& wall : all) {
    if (wall.door) continue;
    const double length = wall.segment.length();
    if (length <= 2 * kMeetMm) continue;
    const geometry::Point a{wall.segment.a.x, wall.segment.a.y}, b{wall.segment.b.x, wall.segment.b.y};
    const geometry::Point along{(b.x - a.x) / length, (b.y - a.y) / length};
    for (const auto& [end, inward] : {std::pair{a, along}, std::pair{b, geometry::Point{-along.x, -along.y}}}) {
      // A collinear wall touching this end continues the surface: no edge there.
      bool continued = false;
      for (const auto& other : all) {
        if (&other == &wall || other.door || other.line_id != wall.line_id) continue;
        if (distance(end, other.segment.a) < kMeetMm || distance(end, other.segment.b) < kMeetMm) continued = true;
      }
      if (!continued) ends_.push_back({end, inward, wall.line_id});
    }
  }
}

std::vector<const WallEnd*> WallEnds::near(geometry::Point p, double radius_mm) const {
  std::vector<const WallEnd*> found;
  for (const auto& end : ends_)
    if (std::hypot(end.at.x - p.x, end.at.y - p.y) <= radius_mm) found.push_back(&end);
  return found;
}

}  // namespace tino::localisation
