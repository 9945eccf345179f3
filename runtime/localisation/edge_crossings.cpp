#include "localisation/edge_crossings.hpp"

#include <cmath>

namespace tino::localisation {

namespace {

double cross(geometry::Point u, geometry::Point v) { return u.x * v.y - u.y * v.x; }

geometry::Pose to_geometry(const geometry::Pose& pose) { return {pose.x_mm, pose.y_mm, pose.th_rad}; }

// One edge of the lobe and the end, with the robot at `robot`.
struct EdgeView {
  double outside_mm = 0;   // positive: the end lies outside the lobe, beyond the edge ray
  double range_mm = 0;     // sensor to end
  double across_mm = 0;    // sensor to the wall's line
  double along_sin = 0;    // sine of the edge ray's incidence on the wall
  double inward_inside = 0;  // positive when the wall runs from the end away from the lobe
};

EdgeView view(const geometry::Pose& robot, geometry::Point sensor, double axis_rad, int side, double half_width_rad,
              const WallEnd& end) {
  const double c = std::cos(robot.th_rad), s = std::sin(robot.th_rad);
  const geometry::Point at{robot.x_mm + c * sensor.x - s * sensor.y, robot.y_mm + s * sensor.x + c * sensor.y};
  const double edge = robot.th_rad + axis_rad + side * half_width_rad;
  const geometry::Point ray{std::cos(edge), std::sin(edge)};
  const geometry::Point to_end{end.at.x - at.x, end.at.y - at.y};
  const geometry::Point to_inner{to_end.x + 200 * end.inward.x, to_end.y + 200 * end.inward.y};
  return {side * cross(ray, to_end), std::hypot(to_end.x, to_end.y), std::abs(cross(end.inward, to_end)),
          std::abs(ray.x * end.inward.x + ray.y * end.inward.y), side * cross(ray, to_inner)};
}

}  // namespace

std::vector<EdgeCrossing> EdgeTracker::update(const behaviors::Lps& lps, const EdgeOptions& options) {
  std::vector<EdgeCrossing> crossings;
  const auto& sonars = lps.sonars();
  if (history_.size() != sonars.size()) history_.assign(sonars.size(), {});
  const geometry::Pose odometry = to_geometry(lps.odometry());
  for (std::size_t i = 0; i < sonars.size(); ++i) {
    const auto& sonar = sonars[i];
    if (!sonar.fresh) continue;
    auto& history = history_[i];
    history.push_back({sonar.range_mm, sonar.echo, odometry});
    if (history.size() > 3) history.pop_front();
    if (history.size() < 3) continue;
    const Reading &a = history[0], &b = history[1], &c = history[2];
    auto beyond = [&](const Reading& wall, const Reading& other) {
      return !other.echo || other.range_mm > wall.range_mm + options.jump_mm;
    };
    std::optional<EdgeCrossing> crossing;
    if (a.echo && beyond(a, b) && beyond(a, c)) {
      crossing = EdgeCrossing{{sonar.sensor.x, sonar.sensor.y}, sonar.heading_rad, a.range_mm, true, a.odometry, b.odometry};
    } else if (b.echo && c.echo && std::abs(c.range_mm - b.range_mm) < options.settle_mm && beyond(b, a)) {
      crossing = EdgeCrossing{{sonar.sensor.x, sonar.sensor.y}, sonar.heading_rad, b.range_mm, false, a.odometry, b.odometry};
    }
    if (crossing) crossings.push_back(*crossing);
  }
  return crossings;
}

geometry::Pose pose_at(const geometry::Pose& now, const geometry::Pose& odometry_now, const geometry::Pose& odometry_then,
                       double distance_scale, double turn_scale) {
  // odometry_then in the frame of odometry_now, scaled as the filter learnt.
  const double dx = odometry_then.x_mm - odometry_now.x_mm, dy = odometry_then.y_mm - odometry_now.y_mm;
  const double c0 = std::cos(odometry_now.th_rad), s0 = std::sin(odometry_now.th_rad);
  const double lx = distance_scale * (c0 * dx + s0 * dy), ly = distance_scale * (-s0 * dx + c0 * dy);
  const double turn = turn_scale * geometry::normalise_angle(odometry_then.th_rad - odometry_now.th_rad);
  const double c = std::cos(now.th_rad), s = std::sin(now.th_rad);
  return {now.x_mm + c * lx - s * ly, now.y_mm + s * lx + c * ly, geometry::normalise_angle(now.th_rad + turn)};
}

namespace {

struct CrossingViews {
  EdgeView then, later;
};

// `side` 0: the edge nearer the end, seen from midway.
CrossingViews views(const geometry::Pose& now, const geometry::Pose& odometry_now, double distance_scale, double turn_scale,
                    const EdgeCrossing& crossing, const WallEnd& end, double half_width_rad, int side) {
  const geometry::Pose before = pose_at(now, odometry_now, crossing.before, distance_scale, turn_scale);
  const geometry::Pose after = pose_at(now, odometry_now, crossing.after, distance_scale, turn_scale);
  if (side == 0) {
    const geometry::Pose mid{(before.x_mm + after.x_mm) / 2, (before.y_mm + after.y_mm) / 2,
                             before.th_rad + geometry::normalise_angle(after.th_rad - before.th_rad) / 2};
    const double c = std::cos(mid.th_rad), s = std::sin(mid.th_rad);
    const double sx = mid.x_mm + c * crossing.sensor.x - s * crossing.sensor.y;
    const double sy = mid.y_mm + s * crossing.sensor.x + c * crossing.sensor.y;
    const double bearing = geometry::normalise_angle(std::atan2(end.at.y - sy, end.at.x - sx) - mid.th_rad - crossing.axis_rad);
    side = bearing >= 0 ? 1 : -1;
  }
  return {view(before, crossing.sensor, crossing.axis_rad, side, half_width_rad, end),
          view(after, crossing.sensor, crossing.axis_rad, side, half_width_rad, end)};
}

}  // namespace

double outside_mm(const geometry::Pose& now, const geometry::Pose& odometry_now, double distance_scale, double turn_scale,
                  const EdgeCrossing& crossing, const WallEnd& end, double half_width_rad, int side) {
  const auto [then, later] = views(now, odometry_now, distance_scale, turn_scale, crossing, end, half_width_rad, side);
  return (then.outside_mm + later.outside_mm) / 2;
}

std::optional<CrossingFit> crossing_fit(const geometry::Pose& now, const geometry::Pose& odometry_now, double distance_scale,
                                        double turn_scale, const EdgeCrossing& crossing, const WallEnd& end,
                                        const EdgeOptions& options) {
  const auto [then, later] = views(now, odometry_now, distance_scale, turn_scale, crossing, end, options.beam_half_width_rad, 0);
  // The motion must carry the end out of the lobe for an opening, into it for a closing.
  const double step = later.outside_mm - then.outside_mm;
  if (crossing.opened ? step <= 0 : step >= 0) return std::nullopt;
  // The wall runs from the end away from the lobe (the lobe leaves it, or
  // meets it, through that edge), and is met squarely enough to echo the edge ray.
  const EdgeView& wall_side = crossing.opened ? then : later;
  if (wall_side.inward_inside <= 0) return std::nullopt;
  if (wall_side.along_sin > std::sin(options.max_incidence_rad)) return std::nullopt;
  // On the wall's side, the end is the only part of the wall in the lobe: the reading is its range.
  const double tolerance = options.range_tolerance_mm + options.range_tolerance_fraction * crossing.wall_range_mm;
  if (std::abs(crossing.wall_range_mm - wall_side.range_mm) > tolerance) return std::nullopt;
  const double range = (then.range_mm + later.range_mm) / 2;
  const double edge = range * options.edge_sigma_rad;
  return CrossingFit{(then.outside_mm + later.outside_mm) / 2,
                     step * step / 12 + edge * edge + options.floor_sigma_mm * options.floor_sigma_mm};
}

}  // namespace tino::localisation
