#pragma once
// The ends of the map's walls where a sonar's beam can run off the wall: a
// door's jambs, the corner of a side opening, a corridor's end at a
// junction. Along a corridor whose walls are parallel these are the only
// places where the robot's position along it can be observed (the walls
// themselves only say how far across it is): a side sonar's reading jumps
// from the wall to the room beyond when its beam's edge passes the end
// (edge_crossings.hpp).

#include <vector>

#include "geometry/geometry.hpp"
#include "localisation/map_walls.hpp"

namespace tino::localisation {

struct WallEnd {
  geometry::Point at;
  geometry::Point inward;  // unit vector from the end along its wall
  int line_id = 0;
};

class WallEnds {
 public:
  // Ends of walls (not door gaps) that no collinear wall continues: there a
  // beam leaves the wall's line for whatever lies beyond (an open door, a
  // room, a side corridor).
  explicit WallEnds(const WallMap& walls);

  const std::vector<WallEnd>& ends() const { return ends_; }
  // The ends within `radius_mm` of `p`.
  std::vector<const WallEnd*> near(geometry::Point p, double radius_mm) const;

 private:
  std::vector<WallEnd> ends_;
};

}  // namespace tino::localisation
