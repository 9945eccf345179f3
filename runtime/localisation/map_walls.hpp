#pragma once
// The map's walls as the localiser matches them: every LINES segment and
// every door's gap (a closed door is a wall across its gap, on the same line
// as the jambs), each with its line in Hessian normal form. Collinear walls
// (the two sides of a door, a room's wall continuing a corridor's) share a
// line id, so that they count as one landmark, not as rival ones.

#include <vector>

#include "map/map.hpp"
#include "map/segment_grid.hpp"

namespace tino::localisation {

// The line x cos(alpha) + y sin(alpha) = r, r >= 0 (map frame, mm, rad).
struct Line {
  double alpha_rad = 0;
  double r_mm = 0;
};

// The line through a and b (a != b).
Line line_through(map::Point a, map::Point b);

struct MapWall {
  map::Segment segment;
  Line line;
  int line_id = 0;  // equal for collinear walls
  bool door = false;  // a door's gap: a wall only while the door is closed
};

class WallMap {
 public:
  explicit WallMap(const map::Map& map);

  const std::vector<MapWall>& walls() const { return walls_; }
  // The walls with a point within `radius_mm` of `p`, in the order of walls().
  std::vector<const MapWall*> near(map::Point p, double radius_mm) const;

 private:
  std::vector<MapWall> walls_;
  map::SegmentGrid grid_;  // walls_' segments: near() looks at those around p only
};

}  // namespace tino::localisation
