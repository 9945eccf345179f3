#pragma once
// The light sensor a robot without a camera senses a room's light with: a
// photocell on the analog input, looking forward through a lens with a
// cosine-shaped field of view. It sees a room's lamp when the robot stands
// in that room with the light on; facing away it reads the dark level, so a
// robot must turn to sample (DetectLight does). Read into the SIP's analog byte.

#include <cstdint>

#include "geometry/geometry.hpp"
#include "sim/diff_drive.hpp"
#include "sim/world.hpp"

namespace tino::sim {

struct PhotocellModel {
  double dark = 20;      // the analog reading with no lamp in view (0-255)
  double lamp = 215;     // added when facing a lit lamp squarely
};

std::uint8_t photocell_reading(const World& world, const geometry::Pose& robot, const PhotocellModel& model = {});

}  // namespace tino::sim
