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

constexpr double deg_to_rad(double deg) { return deg * std::numbers::pi / 180; }
constexpr double rad_to_deg(double rad) { return rad * 180 / std::numbers::pi; }

// The runtime measures in millimetres (the Pioneer's and the map file's unit);
// the stereo head and its calibration in metres (OpenCV's habit).
constexpr double mm_to_m(double mm) { return mm / 1000; }
constexpr double m_to_mm(double m) { return m * 1000; }

// Into (-pi, pi].
inline double normalise_angle(double rad) {
  rad = std::remainder(rad, 2 * std::numbers::pi);
  if (rad <= -std::numbers::pi) rad += 2 * std::numbers::pi;
  return rad;
}

// The control cycle: one SIP, 100 ms of robot time. Robot time is counted in
// cycles, so a sped-up simulator runs a mission the same, only faster.
inline constexpr std::chrono::milliseconds kCycle{100};
inline constexpr double kCycleS = std::chrono::duration<double>(kCycle).count();
inline constexpr double kCyclesPerSecond = 1 / kCycleS;

constexpr double cycles_to_seconds(std::uint64_t cycles) { return static_cast<double>(cycles) * kCycleS; }
// The whole cycles that last at least `seconds` (none for a duration <= 0);
// 1e-9 keeps 0.3 s three cycles despite its binary rounding.
constexpr std::uint64_t seconds_to_cycles(double seconds) {
  const double cycles = seconds * kCyclesPerSecond - 1e-9;
  if (!(cycles > 0)) return 0;
  if (cycles >= 0x1p64) return UINT64_MAX;  // a limit beyond any run
  const auto whole = static_cast<std::uint64_t>(cycles);
  return static_cast<double>(whole) < cycles ? whole + 1 : whole;
}
// The whole cycles that last at least `duration` (none for a duration <= 0).
constexpr std::uint64_t duration_to_cycles(std::chrono::milliseconds duration) {
  return duration.count() <= 0 ? 0 : static_cast<std::uint64_t>((duration + kCycle - std::chrono::milliseconds{1}) / kCycle);
}

}  // namespace tino::geometry
