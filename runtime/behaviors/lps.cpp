#include "behaviors/lps.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/geometry.hpp"

namespace tino::behaviors {

double Local::distance() const { return std::hypot(x, y); }
double Local::bearing_rad() const { return std::atan2(y, x); }

Local SonarEcho::hit() const {
  return {sensor.x + range_mm * std::cos(heading_rad), sensor.y + range_mm * std::sin(heading_rad)};
}

Lps::Lps(const map::Map& map, RobotBody body, geometry::Pose start, LpsOptions options)
    : map_(map), body_(std::move(body)), anchor_(start), options_(options), pose_(start) {}

void Lps::update(const RobotState& state) {
  // Odometry is a frame fixed at the anchor: rotate it into the map.
  odometry_ = state.odometry;
  const double c = std::cos(anchor_.th_rad), s = std::sin(anchor_.th_rad);
  pose_.x_mm = anchor_.x_mm + c * odometry_.x_mm - s * odometry_.y_mm;
  pose_.y_mm = anchor_.y_mm + s * odometry_.x_mm + c * odometry_.y_mm;
  pose_.th_rad = geometry::normalise_angle(anchor_.th_rad + odometry_.th_rad);
  cycle_ = state.cycle;
  vel_mm_s_ = state.vel_mm_s;
  stalled_cycles_ = state.stalled ? stalled_cycles_ + 1 : 0;
  light_level_ = state.light_level;
  gripper_ = state.gripper;

  sonars_.clear();
  sonars_.reserve(state.sonars.size());
  for (const auto& sonar : state.sonars) {
    SonarEcho echo;
    echo.range_mm = sonar.range_mm;
    echo.heading_rad = sonar.mount.heading_rad;
    echo.sensor = {sonar.mount.x_mm, sonar.mount.y_mm};
    echo.echo = sonar.ever_read && sonar.range_mm > 0 && sonar.range_mm < body_.max_sonar_range_mm - 1;
    echo.fresh = sonar.fresh;
    sonars_.push_back(echo);
    if (echo.echo && echo.fresh) points_.push_back({to_map(echo.hit()), cycle_});
  }
  std::erase_if(points_, [this](const ObstaclePoint& p) {
    return p.seen_at + options_.keep_cycles < cycle_ || distance_to(p.where) > options_.keep_radius_mm;
  });
}

void Lps::relocate(const geometry::Pose& pose) {
  // Each kept echo keeps its place in the robot's frame.
  for (auto& point : points_) {
    const Local local = to_robot(point.where);
    const double c = std::cos(pose.th_rad), s = std::sin(pose.th_rad);
    point.where = {pose.x_mm + c * local.x - s * local.y, pose.y_mm + s * local.x + c * local.y};
  }
  anchor_.th_rad = geometry::normalise_angle(pose.th_rad - odometry_.th_rad);
  const double c = std::cos(anchor_.th_rad), s = std::sin(anchor_.th_rad);
  anchor_.x_mm = pose.x_mm - (c * odometry_.x_mm - s * odometry_.y_mm);
  anchor_.y_mm = pose.y_mm - (s * odometry_.x_mm + c * odometry_.y_mm);
  pose_ = {pose.x_mm, pose.y_mm, geometry::normalise_angle(pose.th_rad)};
}

Local Lps::to_robot(map::Point p) const {
  const double dx = p.x - pose_.x_mm, dy = p.y - pose_.y_mm;
  const double c = std::cos(pose_.th_rad), s = std::sin(pose_.th_rad);
  return {c * dx + s * dy, -s * dx + c * dy};
}

map::Point Lps::to_map(Local p) const {
  const double c = std::cos(pose_.th_rad), s = std::sin(pose_.th_rad);
  return {pose_.x_mm + c * p.x - s * p.y, pose_.y_mm + s * p.x + c * p.y};
}

double Lps::distance_to(map::Point p) const { return to_robot(p).distance(); }
double Lps::bearing_to(map::Point p) const { return to_robot(p).bearing_rad(); }

double Lps::clearance(double from_rad, double to_rad) const {
  double nearest = body_.max_sonar_range_mm;
  for (const auto& point : points_) {
    const Local local = to_robot(point.where);
    const double bearing = local.bearing_rad();
    if (bearing < from_rad - 1e-9 || bearing > to_rad + 1e-9) continue;
    nearest = std::min(nearest, local.distance());
  }
  return nearest;
}

const SonarEcho* Lps::sonar_toward(double bearing_rad, double tolerance_rad) const {
  const SonarEcho* best = nullptr;
  double best_error = tolerance_rad;
  for (const auto& sonar : sonars_) {
    const double error = std::abs(geometry::normalise_angle(sonar.heading_rad - bearing_rad));
    if (error <= best_error) {
      best_error = error;
      best = &sonar;
    }
  }
  return best;
}

}  // namespace tino::behaviors
