#pragma once
// What --from-map reads off a map with TinoCorridor/TinoRoom/TinoDoor
// objects: the building's topology (which corridors meet at a junction,
// which door joins which corridor to which room) and the points the
// runtime's behaviors drive between, after checking that the map describes
// a building the standard behaviors can move in. Each problem is a located
// diagnostic in the map file.

#include <optional>
#include <string>
#include <vector>

#include "bindings/located_map.hpp"
#include "frontend/diagnostics.hpp"
#include "map/map.hpp"

namespace tino::frommap {

struct Junction {
  std::string a, b;  // the two corridors, in map order
  map::Point at;     // where FollowCorridor(a, b) stops (as runtime/behaviors/artifacts.cpp finds it)
};

struct DoorLink {
  std::string door, corridor, room;
  map::Point gap_mid;
  map::Point approach;  // the gap's middle projected on the corridor's centre line
  map::Point inside;    // where EnterDoor stops, past the gap into the room
};

struct Building {
  const map::Map* map = nullptr;
  std::vector<const map::Corridor*> corridors;  // map order
  std::vector<const map::Room*> rooms;
  std::vector<DoorLink> doors;  // map order
  std::vector<Junction> junctions;

  std::vector<const DoorLink*> doors_of_corridor(const std::string& corridor) const;
  std::vector<const DoorLink*> doors_of_room(const std::string& room) const;
  // Corridors `corridor` meets, each with the junction, in map order.
  std::vector<const Junction*> junctions_of(const std::string& corridor) const;
};

// How far EnterDoor and ExitDoor go past the gap: the runtime's default
// (BehaviorTuning::door_depth_mm in runtime/behaviors/behaviors.hpp).
inline constexpr double door_depth_mm = 1000;
// How far a door's gap may lie off its room's wall or its corridor's side.
inline constexpr double placement_tolerance_mm = 50;

// Nullopt after reporting every problem found (not only the first).
std::optional<Building> read_building(const bindings::LocatedMap& located, const SourceManager& sources,
                                      DiagnosticEngine& diagnostics);

}  // namespace tino::frommap
