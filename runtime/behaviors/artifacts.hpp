#pragma once
// The map's objects as the behaviors use them (Saphira's artifacts): a
// corridor's centre line, a door's gap with the points on either side of it,
// the junction of two corridors. Names are the KB's; a name the map does not
// have, or a door that does not join the corridor named with it, is an error
// with a message (std::invalid_argument), raised when the behavior is made.

#include <string_view>

#include "map/map.hpp"

namespace tino::behaviors {

struct DoorPassage {
  const map::Door* door = nullptr;
  map::Point gap_mid;
  map::Point normal;       // unit, from the door's first place to its second
  map::Point outside;      // on the first place's side (a corridor: on its centre line)
  map::Point inside;       // on the second place's side, clear of the gap
};

// The point on the segment nearest to p.
map::Point project(map::Point p, const map::Segment& segment);

const map::Corridor& corridor_named(const map::Map& map, std::string_view name);
const map::Door& door_named(const map::Map& map, std::string_view name);
const map::Room& room_named(const map::Map& map, std::string_view name);

// Where a robot following `corridor` stops for `door`: the gap's middle
// projected on the corridor's centre line. The door must join the corridor.
map::Point door_approach(const map::Map& map, const map::Corridor& corridor, const map::Door& door);

// Where `from` meets `to`: the end points of their centre lines that are
// nearest each other (they touch at a junction in Tino maps); an error when
// they are farther apart than the corridors are wide.
map::Point junction(const map::Corridor& from, const map::Corridor& to);

// The gap, its normal, and a point `depth_mm` beyond the gap on each side.
DoorPassage door_passage(const map::Map& map, const map::Door& door, double depth_mm);

// Where GoTo(place) heads: a room's centre, a corridor's middle, a door's gap.
map::Point place_point(const map::Map& map, std::string_view name);

}  // namespace tino::behaviors
