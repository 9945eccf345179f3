#pragma once
// Shared by the simulated-camera tests: the office, a simulation in it, and
// the truth a range sample is checked against.
#include <cmath>
#include <optional>

#include "map/map.hpp"
#include "pioneer/robot_params.hpp"
#include "sim/simulation.hpp"
#include "sim/stereo_camera.hpp"
#include "stereo/types.hpp"

namespace tino::test {

inline const map::Map& office() {
  static const map::Map map = map::load_map(TINO_SOURCE_DIR "/kb/office.map");
  return map;
}

inline sim::Simulation office_at(geometry::Pose start, sim::Scenario scenario = {}) {
  sim::SimulationOptions options;
  options.start = start;
  return sim::Simulation(sim::World(office()), *pioneer::find_robot_params("pion1m"), std::move(scenario), options);
}

// The world's distance from the left eye to the first surface through a
// sample's point (mm), and the sample's own distance from that eye: what the
// stereo range should equal.
struct RangeTruth {
  double measured_mm = 0, true_mm = 0;
};
inline std::optional<RangeTruth> truth_of(const stereo::RangeSample& s, const sim::World& world, const geometry::Pose& robot,
                                          const sim::StereoHeadGeometry& head) {
  const double c = std::cos(robot.th_rad), n = std::sin(robot.th_rad);
  const double eye_x = head.forward_m * 1000, eye_y = head.baseline_m / 2 * 1000;  // robot frame, mm
  const map::Point eye{robot.x_mm + c * eye_x - n * eye_y, robot.y_mm + n * eye_x + c * eye_y};
  const map::Point point{robot.x_mm + c * s.x * 1000 - n * s.y * 1000, robot.y_mm + n * s.x * 1000 + c * s.y * 1000};
  const double heading = std::atan2(point.y - eye.y, point.x - eye.x);
  const auto hit = world.cast_ray(eye, heading, 20000);
  if (!hit) return std::nullopt;
  return RangeTruth{std::hypot(point.x - eye.x, point.y - eye.y), hit->distance_mm};
}

}  // namespace tino::test
