#pragma once
// The runtime's one geometry: a point and a pose on the floor (millimetres,
// radians counter-clockwise from +x), angle normalisation, the unit
// conversions, and the control cycle's length. Every part (the map, the LPS
// and behaviors, localisation, the simulator, the robot loop) says a pose,
// an angle and a cycle this way; wire units (whole degrees, the Pioneer's
// counts) stay in runtime/pioneer, the map file's degrees in runtime/map.

#include <chrono>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace tino::geometry {

struct Point {
  double x = 0, y = 0;  // mm
  friend bool operator==(const Point&, const Point&) = default;
};

struct Pose {
  double x_mm = 0, y_mm = 0, th_rad = 0;  // th counter-clockwise from +x
  Point point() const { return {x_mm, y_mm}; }
};

inline constexpr double kRadPerDeg = std::numbers::pi / 180;
constexpr double deg_to_rad(double deg) { return deg * kRadPerDeg; }
constexpr double rad_to_deg(double rad) { return rad * 180 / std::numbers::pi; }

// Into (-pi, pi].
inline double normalise_angle(double rad) {
  rad = std::remainder(rad, 2 * std::numbers::pi);
  if (rad <= -std::numbers::pi) rad += 2 * std::numbers::pi;
  return rad;
}

// The control cycle: one SIP, 100 ms of robot time. Robot time is counted in
// cycles, so a sped-up simulator runs a mission the same, only faster.
inline constexpr double kCycleS = 0.1;
inline constexpr std::chrono::milliseconds kCycle{100};
inline constexpr double kCyclesPerSecond = 1 / kCycleS;

constexpr double cycles_to_seconds(std::uint64_t cycles) { return static_cast<double>(cycles) * kCycleS; }
// The whole cycles that last at least `seconds`.
inline std::uint64_t seconds_to_cycles(double seconds) {
  return static_cast<std::uint64_t>(std::ceil(seconds * kCyclesPerSecond - 1e-9));
}

}  // namespace tino::geometry
