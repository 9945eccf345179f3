#include "localisation/beam_model.hpp"

#include <algorithm>
#include <cmath>

namespace tino::localisation {

namespace {
double cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }
}  // namespace

std::optional<BeamReturn> expected_return(map::Point sensor, double axis_rad, double half_width_rad,
                                          const map::Segment& wall) {
  // The wall as a + t (b - a), t in [0, 1], relative to the sensor; the part
  // of it between the beam's two edges is an interval of t, because each
  // edge's side test is linear in t.
  const double ax = wall.a.x - sensor.x, ay = wall.a.y - sensor.y;
  const double dx = wall.b.x - wall.a.x, dy = wall.b.y - wall.a.y;
  double lo = 0, hi = 1;
  auto keep_left_of = [&](double ex, double ey) {  // cross(e, p(t)) >= 0
    const double at0 = cross(ex, ey, ax, ay), slope = cross(ex, ey, dx, dy);
    if (slope == 0) {
      if (at0 < 0) hi = -1;
      return;
    }
    const double t = -at0 / slope;
    if (slope > 0) lo = std::max(lo, t);
    else hi = std::min(hi, t);
  };
  const double right = axis_rad - half_width_rad, left = axis_rad + half_width_rad;
  keep_left_of(std::cos(right), std::sin(right));
  keep_left_of(-std::cos(left), -std::sin(left));  // right of the left edge
  if (lo > hi) return std::nullopt;
  // The nearest point of that part: the sensor's foot on the wall, clamped.
  const double length2 = dx * dx + dy * dy;
  if (length2 == 0) return std::nullopt;
  const double t = std::clamp(-(ax * dx + ay * dy) / length2, lo, hi);
  const double px = ax + t * dx, py = ay + t * dy;
  // Behind the sensor: a beam narrower than a half turn sees nothing there.
  if (px * std::cos(axis_rad) + py * std::sin(axis_rad) <= 0) return std::nullopt;
  const double range = std::hypot(px, py);
  if (range == 0) return std::nullopt;
  const double normal_component = std::abs(cross(dx, dy, px, py)) / std::sqrt(length2);
  return BeamReturn{range, std::acos(std::clamp(normal_component / range, 0.0, 1.0)), {sensor.x + px, sensor.y + py},
                    std::min(t, 1 - t) * std::sqrt(length2)};
}

}  // namespace tino::localisation
