#pragma once
// What varies per run on a fixed map: door and light states, their changes
// at given simulated times (the dynamic environment of thesis chapter 8),
// packages placed in rooms, and static obstacles the map does not know.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/world.hpp"

namespace tino::sim {

struct DoorSetting {
  std::string door;
  bool open = true;
};
struct DoorChange {
  double at_s = 0;  // simulated time
  DoorSetting setting;
};

struct LightSetting {
  std::string room;
  bool on = false;
};
struct LightChange {
  double at_s = 0;
  LightSetting setting;
};
struct PackagePlacement {
  std::string package, room;
};

struct Scenario {
  std::vector<DoorSetting> doors;
  std::vector<DoorChange> door_changes;
  std::vector<Obstacle> obstacles;
  std::vector<Panel> panels;
  std::vector<LightSetting> lights;
  std::vector<LightChange> light_changes;
  std::vector<PackagePlacement> packages;  // declares a package or moves the map's
};

// "Door4=closed" / "Door4=open"
std::optional<DoorSetting> parse_door_setting(std::string_view text, std::string& error);
// "30:Door4=closed" (seconds of simulated time)
std::optional<DoorChange> parse_door_change(std::string_view text, std::string& error);
// "Room10=on" / "Room10=off"
std::optional<LightSetting> parse_light_setting(std::string_view text, std::string& error);
// "30:Room10=off"
std::optional<LightChange> parse_light_change(std::string_view text, std::string& error);
// "Package1=Room12"
std::optional<PackagePlacement> parse_package_placement(std::string_view text, std::string& error);
// "x1,y1,x2,y2" in mm: a box
std::optional<Obstacle> parse_obstacle(std::string_view text, std::string& error);
// "x1,y1,x2,y2" in mm: a panel between two points
std::optional<Panel> parse_panel(std::string_view text, std::string& error);
// Checks door, room and package names against the map; throws std::invalid_argument.
void apply_initial(const Scenario& scenario, World& world);

}  // namespace tino::sim
