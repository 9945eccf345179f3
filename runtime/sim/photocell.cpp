#include "sim/photocell.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/geometry.hpp"

namespace tino::sim {

std::uint8_t photocell_reading(const World& world, const geometry::Pose& robot, const PhotocellModel& model) {
  double level = model.dark;
  if (const auto lamp = world.lit_lamp_seen_from({robot.x_mm, robot.y_mm})) {
    const double bearing = std::atan2(lamp->y - robot.y_mm, lamp->x - robot.x_mm) - robot.th_rad;
    level += model.lamp * std::max(0.0, std::cos(bearing));
  }
  return static_cast<std::uint8_t>(std::clamp(std::lround(level), 0L, 255L));
}

}  // namespace tino::sim
