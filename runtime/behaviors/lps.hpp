#pragma once
// The local perceptual space (thesis, section 3.2.3, Saphira's LPS): where the
// robot is, what its sonars and its stereo head see, and the map's artifacts
// placed around it.
// The map pose is an anchor composed with the odometry the robot reports;
// localisation (runtime/localisation) moves the anchor with relocate() when
// the sonars' walls say where the robot really is.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "geometry/geometry.hpp"
#include "behaviors/robot_state.hpp"
#include "map/map.hpp"

namespace tino::behaviors {

// A point in the robot's frame: x forward, y to the left (mm).
struct Local {
  double x = 0, y = 0;
  double distance() const;
  double bearing_rad() const;  // (-pi, pi], 0 straight ahead, positive to the left
};

struct SonarEcho {
  double range_mm = 0;         // from the transducer
  double heading_rad = 0;      // on the robot, 0 forward
  Local sensor;                // the transducer's place on the robot
  bool echo = false;           // false at (or beyond) the maximum range: nothing seen
  bool fresh = false;          // read in this cycle (a Pioneer 1 fires its sonars in turn)
  Local hit() const;           // where the echo came from, robot frame
};

enum class PointSource { sonar, stereo };

// A sonar echo or a stereo range point kept in the LPS (map frame) for a
// while: a Polaroid sonar misses surfaces seen at a slant (specular
// reflection), so the last few seconds of echoes describe the surroundings
// better than the last ping; the stereo head sees such surfaces at any
// incidence, but only inside its field of view, so its points are kept as
// long, for when the robot has turned away from them.
struct ObstaclePoint {
  map::Point where;
  std::uint64_t seen_at = 0;  // cycle
  PointSource source = PointSource::sonar;
};

struct LpsOptions {
  std::uint64_t keep_cycles = 30;  // 3 s of robot time
  // The head sees only ahead (67 degrees): what it saw must outlast the turn
  // the avoidance makes to go round it, until the robot is past.
  std::uint64_t range_keep_cycles = 100;
  double keep_radius_mm = 3000;    // points farther away are dropped
  // Of a range line's points (one per image column, about 4 mm apart on a
  // surface 1 m away) one is kept every this many mm along the line: the
  // avoidance needs the surface, not every column, and the clearance queries
  // stay cheap.
  double range_point_spacing_mm = 100;
  // A range point is kept only when the previous range line had one this
  // close (map frame), taken at most `range_confirm_cycles` before: a
  // mismatch of the block matcher is a phantom in one frame, a surface is
  // there in the next one too.
  double range_point_confirm_mm = 150;
  std::uint64_t range_confirm_cycles = 2;
  // ... and when this many of its neighbouring columns (up to 8 on each
  // side) lie within range_point_confirm_mm of it: a surface spans many
  // columns (a 0.1 m post 3 m away, 8), a mismatch only a few.
  int range_point_support = 5;
};

class Lps {
 public:
  // `start` is where the robot stood (map frame) when its odometry read (0, 0, 0).
  Lps(const map::Map& map, RobotBody body, geometry::Pose start, LpsOptions options = {});

  void update(const RobotState& state);
  // The surfaces of a range line taken in this cycle (robot frame, mm), kept
  // beside the sonar echoes so that the avoidance sees what the sonars miss;
  // only those the previous line confirms (LpsOptions).
  void add_range_points(std::span<const Local> points);

  const map::Map& map() const { return map_; }
  const RobotBody& body() const { return body_; }
  const geometry::Pose& pose() const { return pose_; }
  // The odometry of the last state, in the odometry's own frame.
  const geometry::Pose& odometry() const { return odometry_; }
  // From now on the robot is at `pose`: the odometry is re-anchored there and
  // the kept echoes move with the robot, so that they stay where they were
  // seen relative to it.
  void relocate(const geometry::Pose& pose);
  std::uint64_t cycle() const { return cycle_; }
  const std::vector<SonarEcho>& sonars() const { return sonars_; }
  // Cycles in a row with a wheel stalled (0 when moving freely).
  int stalled_cycles() const { return stalled_cycles_; }
  double vel_mm_s() const { return vel_mm_s_; }
  // The photocell (0 dark to 1) and the gripper, when the robot reports them.
  std::optional<double> light_level() const { return light_level_; }
  const std::optional<GripperSwitches>& gripper() const { return gripper_; }

  Local to_robot(map::Point p) const;
  map::Point to_map(Local p) const;
  double distance_to(map::Point p) const;
  double bearing_to(map::Point p) const;

  // Distance (mm, from the robot's centre) to the nearest kept point (sonar
  // echo or stereo range point) whose bearing lies in [from, to] (radians,
  // robot frame); the sonars' maximum range when there is none.
  double clearance(double from_rad, double to_rad) const;
  const std::vector<ObstaclePoint>& obstacle_points() const { return points_; }
  // The sonar pointing closest to `bearing_rad`, if one is within `tolerance_rad`.
  const SonarEcho* sonar_toward(double bearing_rad, double tolerance_rad) const;

 private:
  const map::Map& map_;
  RobotBody body_;
  geometry::Pose anchor_;  // the map pose where the odometry would read (0, 0, 0)
  LpsOptions options_;
  geometry::Pose odometry_;
  geometry::Pose pose_;
  std::vector<ObstaclePoint> points_;
  std::vector<map::Point> previous_range_line_;  // map frame, every point
  std::uint64_t previous_range_cycle_ = 0;
  std::uint64_t cycle_ = 0;
  std::vector<SonarEcho> sonars_;
  int stalled_cycles_ = 0;
  double vel_mm_s_ = 0;
  std::optional<double> light_level_;
  std::optional<GripperSwitches> gripper_;
};

}  // namespace tino::behaviors
