#pragma once
// Generated maps for `tinoc --from-map` (issue 9, section 3): the thesis's
// office (Fig. 8.1) grown into a ring of corridors. A top and a bottom row
// of corridor segments, one segment per column, joined at both ends by
// vertical corridors; per column a room above the top row, a room below
// the bottom row and a room between the rows, each behind one door, but
// for the far room, between the rows of the last column, which has a door
// onto each row (as Room12 has Door4 and Door8). Every object follows the
// map format of runtime/map/map.hpp, walls included, so tino-sim can load
// the map too.

#include <string>

namespace tino::bench {

struct RingBuilding {
  std::string map_text;
  int corridors = 0;
  int doors = 0;
  std::string start_corridor;  // the first top segment (the robot's home)
  std::string far_room;        // the two-door room of the last column
};

// `rooms` rooms (at least 1), three per column, the last column holding
// what is left (its two-door room first).
RingBuilding ring_building_map(int rooms);

}  // namespace tino::bench
