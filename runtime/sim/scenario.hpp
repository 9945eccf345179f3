#pragma once
// What varies per run on a fixed map: door states, door changes at given
// simulated times (the dynamic environment of thesis chapter 8), and static
// obstacles the map does not know.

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

struct Scenario {
  std::vector<DoorSetting> doors;
  std::vector<DoorChange> door_changes;
  std::vector<Obstacle> obstacles;
};

// "Door4=closed" / "Door4=open"
std::optional<DoorSetting> parse_door_setting(std::string_view text, std::string& error);
// "30:Door4=closed" (seconds of simulated time)
std::optional<DoorChange> parse_door_change(std::string_view text, std::string& error);
// "x1,y1,x2,y2" in mm: a box
std::optional<Obstacle> parse_obstacle(std::string_view text, std::string& error);
// Checks door names against the map; throws std::invalid_argument.
void apply_initial(const Scenario& scenario, World& world);

}  // namespace tino::sim
