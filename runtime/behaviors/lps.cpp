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
    const std::uint64_t keep = p.source == PointSource::stereo ? options_.range_keep_cycles : options_.keep_cycles;
    return p.seen_at + keep < cycle_ || distance_to(p.where) > options_.keep_radius_mm;
  });
}

void Lps::add_range_points(std::span<const Local> points) {
  std::vector<map::Point> line;
  line.reserve(points.size());
  for (const Local& point : points) line.push_back(to_map(point));
  const bool recent = previous_range_cycle_ + options_.range_confirm_cycles >= cycle_;
  const auto confirmed = [&](map::Point p) {
    return recent && std::ranges::any_of(previous_range_line_, [&](map::Point q) {
      return std::hypot(p.x - q.x, p.y - q.y) <= options_.range_point_confirm_mm;
    });
  };
  const auto supported = [&](std::size_t i) {
    constexpr std::size_t kReach = 8;
    int neighbours = 0;
    for (std::size_t j = i > kReach ? i - kReach : 0; j < std::min(points.size(), i + kReach + 1); ++j)
      if (j != i && std::hypot(line[i].x - line[j].x, line[i].y - line[j].y) <= options_.range_point_confirm_mm) ++neighbours;
    return neighbours >= options_.range_point_support;
  };
  std::optional<Local> last_kept;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Local& point = points[i];
    if (point.distance() > options_.keep_radius_mm) continue;
    if (last_kept && std::hypot(point.x - last_kept->x, point.y - last_kept->y) < options_.range_point_spacing_mm) continue;
    if (!supported(i) || !confirmed(line[i])) continue;
    points_.push_back({line[i], cycle_, PointSource::stereo});
    last_kept = point;
  }
  previous_range_line_ = std::move(line);
  previous_range_cycle_ = cycle_;
}

void Lps::relocate(const geometry::Pose& pose) {
  // Each kept echo and range point keeps its place in the robot's frame.
  const double pc = std::cos(pose.th_rad), ps = std::sin(pose.th_rad);
  const auto move = [&](map::Point& where) {
    const Local local = to_robot(where);
    where = {pose.x_mm + pc * local.x - ps * local.y, pose.y_mm + ps * local.x + pc * local.y};
  };
  for (auto& point : points_) move(point.where);
  for (auto& point : previous_range_line_) move(point);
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
  // to_robot() for every point, with the pose's sine and cosine taken once:
  // with stereo points there are a few hundred of them, six queries a cycle.
  const double c = std::cos(pose_.th_rad), s = std::sin(pose_.th_rad);
  for (const auto& point : points_) {
    const double dx = point.where.x - pose_.x_mm, dy = point.where.y - pose_.y_mm;
    const Local local{c * dx + s * dy, -s * dx + c * dy};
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
