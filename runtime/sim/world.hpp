#pragma once
// The simulated environment: the map's walls, the doors' current states (a
// closed door is a wall across its gap), the obstacles placed for this run,
// the rooms' lights and where each package lies. Geometry queries here are
// all a sensor needs: sonar and photocell today, a camera later.

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "map/map.hpp"
#include "map/segment_grid.hpp"

namespace tino::sim {

using map::Point;
using map::Segment;

struct Obstacle {
  Point min, max;  // an axis-aligned box the map does not know
};
// A thin flat panel the map does not know, standing at any angle: a glass
// partition, a smooth board. Its face is smooth: unlike a wall (whose
// roughness and corners return a few echoes at any angle) it is a mirror to
// sonar beyond the specular incidence, so that at a slant the sonars do not
// see it at all (SonarModel); the stereo head sees it at any incidence.
struct Panel {
  Segment surface;
};

struct RayHit {
  double distance_mm = 0;
  double incidence_rad = 0;  // 0 = the ray meets the surface head-on
  Point where;
  bool smooth = false;       // a panel's face: a mirror to sonar (SonarModel)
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
  void add_panel(Panel panel);
  const std::vector<Panel>& panels() const { return panels_; }

  // A room's light. A room the map gives no TinoLight gets a lamp at its
  // centre when first switched. Throws std::invalid_argument for a room the
  // map does not have.
  void set_light_on(std::string_view room, bool on);
  bool light_on(std::string_view room) const;
  // The lit room whose lamp a point sees: the room containing it, if its light is on.
  std::optional<Point> lit_lamp_seen_from(Point p) const;
  const std::map<std::string, bool, std::less<>>& lights() const { return light_on_; }
  const std::map<std::string, Point, std::less<>>& lamps() const { return lamps_; }  // by room

  // Packages: where each lies (map frame), or held by the robot (nullopt).
  // Throws std::invalid_argument for an unknown package or room.
  void put_package_in_room(std::string_view package, std::string_view room);
  void take_package(std::string_view package);
  void drop_package(std::string_view package, Point where);
  // The first package lying in the same room as `p`, if any.
  std::optional<std::string> package_within_reach(Point p) const;
  // "held", or the room or corridor the package lies in ("" outside every place).
  std::string package_place(std::string_view package) const;
  const std::map<std::string, std::optional<Point>, std::less<>>& packages() const { return packages_; }

  // Every segment that blocks motion and reflects sonar right now.
  const std::vector<Segment>& walls() const { return walls_; }
  std::optional<RayHit> cast_ray(Point origin, double heading_rad, double max_range_mm) const;
  // Distance from p to the nearest wall.
  double clearance(Point p) const;

 private:
  void rebuild();
  map::Map map_;
  std::map<std::string, bool, std::less<>> door_open_;
  std::map<std::string, bool, std::less<>> light_on_;       // by room
  std::map<std::string, Point, std::less<>> lamps_;         // by room
  std::map<std::string, std::optional<Point>, std::less<>> packages_;
  std::vector<Obstacle> obstacles_;
  std::vector<Panel> panels_;
  std::vector<Segment> walls_;
  std::size_t first_panel_ = 0;  // walls_[first_panel_...] are the panels' faces
  map::SegmentGrid grid_;  // walls_, for the queries above
};

double distance_to_segment(Point p, const Segment& s);

}  // namespace tino::sim
