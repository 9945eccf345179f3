#pragma once
// The KB's place concepts as regions of the map: which concepts of "where
// the robot is" the localised pose makes true (docs/replanning.md). The table
// is derived from the KB's bindings (runtime/replan), so that nothing is
// guessed from a concept's name beyond its being an artifact's.

#include <string>
#include <vector>

#include "map/map.hpp"

namespace tino::knowledge {

struct PlaceConcept {
  enum class Kind {
    area,       // the concept is named like a room or corridor of the map: the pose is in it
    near_door,  // an action bound to FollowCorridor(corridor, door) or GoTo(door) gives it: close to the door
  };
  std::string name;      // the KB's concept, "CloseToDoor4"
  Kind kind = Kind::area;
  std::string artifact;  // the room, corridor or door
  std::string corridor;  // near_door: the corridor the robot approaches the door along (may be empty)
};

// How far the robot may be from where a place concept holds and still be
// taken to be there when the plan expects it (a junction, a doorway).
struct PlaceTolerance {
  double near_door_mm = 600;   // from the door's approach point
  double area_margin_mm = 400; // outside a room's rectangle or a corridor's width
};

// Distance (mm) from `p` to where `place` holds: 0 inside an area, else how far out.
double distance_to(const map::Map& map, const PlaceConcept& place, map::Point p, const PlaceTolerance& tolerance = {});

// The place concepts that hold at `p`, strictly (areas without margin), in table order.
std::vector<std::string> places_at(const map::Map& map, const std::vector<PlaceConcept>& places, map::Point p,
                                   const PlaceTolerance& tolerance = {});

}  // namespace tino::knowledge
