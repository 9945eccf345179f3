#pragma once
// What a sonar should read from one wall: the nearest point of the wall inside
// the beam (a Polaroid transducer reports the first echo anywhere in its lobe).
// When the wall's normal lies inside the beam that is the perpendicular
// distance; when it does not, the ray at the beam's edge nearest the normal
// meets the wall farther away and at a slant. That slant makes the range
// depend on the robot's heading, which is what lets a robot turning on the
// spot, or standing still, correct its heading from the walls around it.

#include <optional>

#include "map/map.hpp"

namespace tino::localisation {

struct BeamReturn {
  double range_mm = 0;
  double incidence_rad = 0;  // 0: the wall is met square on
  map::Point where;          // the point of the wall that echoes
  double from_end_mm = 0;    // how far that point is from the wall's nearer end
};

// `sensor` and `axis_rad` in the wall's frame (the map's); nothing when no
// part of the wall lies inside the beam or in front of the sensor.
std::optional<BeamReturn> expected_return(map::Point sensor, double axis_rad, double half_width_rad,
                                          const map::Segment& wall);

}  // namespace tino::localisation
