#pragma once
// The simulated environment: the map's walls, the doors' current states (a
// closed door is a wall across its gap) and the obstacles placed for this run.
// Geometry queries here are all a sensor needs: sonar today, a camera later.

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "map/map.hpp"

namespace tino::sim {

using map::Point;
using map::Segment;

struct Obstacle {
  Point min, max;  // an axis-aligned box the map does not know
};

struct RayHit {
  double distance_mm = 0;
  double incidence_rad = 0;  // 0 = the ray meets the surface head-on
  Point where;
};

class World {
 public:
  explicit World(map::Map map);

  const map::Map& map() const { return map_; }
  // Throws std::invalid_argument for a door the map does not have.
  void set_door_open(std::string_view door, bool open);
  bool door_open(std::string_view door) const;
  void add_obstacle(Obstacle obstacle);
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }

  // Every segment that blocks motion and reflects sonar right now.
  const std::vector<Segment>& walls() const { return walls_; }
  std::optional<RayHit> cast_ray(Point origin, double heading_rad, double max_range_mm) const;
  // Distance from p to the nearest wall.
  double clearance(Point p) const;

 private:
  void rebuild();
  map::Map map_;
  std::map<std::string, bool, std::less<>> door_open_;
  std::vector<Obstacle> obstacles_;
  std::vector<Segment> walls_;
};

double distance_to_segment(Point p, const Segment& s);

}  // namespace tino::sim
