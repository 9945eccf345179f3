#pragma once
// Differential-drive kinematics with the Pioneer's command model: translation
// (VEL or MOVE) and rotation (RVEL, HEAD, DHEAD) are controlled independently,
// VEL2 drives the wheels directly; accelerations are limited; a step that
// would bring the body into a wall is refused and reported as a stall.

#include <cstdint>

#include "geometry/geometry.hpp"
#include "pioneer/robot_params.hpp"
#include "sim/world.hpp"

namespace tino::sim {

struct DriveLimits {
  double max_vel_mm_s = 400, max_rot_vel_rad_s = 1.745;
  double accel_mm_s2 = 300, decel_mm_s2 = 300;
  double rot_accel_rad_s2 = 1.745, rot_decel_rad_s2 = 1.745;
};

struct DriveState {
  geometry::Pose pose;             // ground truth, map frame
  double vel_mm_s = 0, rot_vel_rad_s = 0;
  double left_mm_s = 0, right_mm_s = 0;
  bool left_stall = false, right_stall = false;
  std::uint8_t front_bumpers = 0, rear_bumpers = 0;
  bool motors_enabled = true;
};

class DiffDrive {
 public:
  DiffDrive(const pioneer::RobotParams& params, geometry::Pose start);

  void set_vel(double mm_s);
  void set_rot_vel(double rad_s);
  void set_wheels(double left_mm_s, double right_mm_s);
  void set_heading(double rad);          // absolute, in the frame of the pose given
  void add_heading(double rad);
  void move(double mm);
  void stop();                           // all targets to zero, decelerating
  void set_motors_enabled(bool on);
  void set_pose(geometry::Pose pose);
  DriveLimits& limits() { return limits_; }
  const DriveLimits& limits() const { return limits_; }

  void step(double dt_s, const World& world);
  const DriveState& state() const { return state_; }
  // Whether the last step moved toward something it was stopped by.
  bool blocked() const { return state_.left_stall || state_.right_stall; }

 private:
  enum class Trans { velocity, position };
  enum class Rot { velocity, heading };
  double desired_vel() const;
  double desired_rot_vel() const;

  pioneer::RobotParams params_;
  DriveLimits limits_;
  DriveState state_;
  Trans trans_ = Trans::velocity;
  Rot rot_ = Rot::velocity;
  bool wheels_ = false;
  double vel_target_ = 0, rot_target_ = 0, heading_target_ = 0;
  double left_target_ = 0, right_target_ = 0;
  double move_remaining_ = 0;
};

}  // namespace tino::sim
