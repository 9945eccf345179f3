#include "sim/diff_drive.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/geometry.hpp"

namespace tino::sim {

namespace {

// Toward the target with the acceleration limit when speeding up and the
// deceleration limit when slowing down or reversing.
double ramp(double current, double target, double accel, double decel, double dt) {
  const bool speeding_up = std::abs(target) > std::abs(current) && (target * current >= 0);
  const double limit = (speeding_up ? accel : decel) * dt;
  return current + std::clamp(target - current, -limit, limit);
}
// The fastest speed from which we can still stop within `remaining`.
double braking_speed(double remaining, double decel, double max) {
  return std::copysign(std::min(max, std::sqrt(2 * decel * std::abs(remaining))), remaining);
}
}  // namespace

DiffDrive::DiffDrive(const pioneer::RobotParams& params, geometry::Pose start) : params_(params) {
  limits_.max_vel_mm_s = params.max_vel_mm_s;
  limits_.max_rot_vel_rad_s = geometry::deg_to_rad(params.max_rot_vel_deg_s);
  state_.pose = start;
}

void DiffDrive::set_vel(double v) { wheels_ = false; trans_ = Trans::velocity; vel_target_ = v; }
void DiffDrive::set_rot_vel(double w) { wheels_ = false; rot_ = Rot::velocity; rot_target_ = w; }
void DiffDrive::set_wheels(double l, double r) { wheels_ = true; left_target_ = l; right_target_ = r; }
void DiffDrive::set_heading(double th) { wheels_ = false; rot_ = Rot::heading; heading_target_ = geometry::normalise_angle(th); }
void DiffDrive::add_heading(double d) {
  const double base = rot_ == Rot::heading && !wheels_ ? heading_target_ : state_.pose.th_rad;
  set_heading(base + d);
}
void DiffDrive::move(double mm) { wheels_ = false; trans_ = Trans::position; move_remaining_ = mm; }
void DiffDrive::stop() {
  wheels_ = false;
  trans_ = Trans::velocity;
  rot_ = Rot::velocity;
  vel_target_ = rot_target_ = 0;
}
void DiffDrive::set_motors_enabled(bool on) {
  state_.motors_enabled = on;
  if (!on) {
    stop();
    state_.vel_mm_s = state_.rot_vel_rad_s = 0;
  }
}
void DiffDrive::set_pose(geometry::Pose pose) { state_.pose = pose; }

double DiffDrive::desired_vel() const {
  if (trans_ == Trans::position)
    return braking_speed(move_remaining_, limits_.decel_mm_s2, limits_.max_vel_mm_s);
  return std::clamp(vel_target_, -limits_.max_vel_mm_s, limits_.max_vel_mm_s);
}

double DiffDrive::desired_rot_vel() const {
  if (rot_ == Rot::heading) {
    const double err = geometry::normalise_angle(heading_target_ - state_.pose.th_rad);
    if (std::abs(err) < geometry::deg_to_rad(0.2)) return 0;
    return braking_speed(err, limits_.rot_decel_rad_s2, limits_.max_rot_vel_rad_s);
  }
  return std::clamp(rot_target_, -limits_.max_rot_vel_rad_s, limits_.max_rot_vel_rad_s);
}

void DiffDrive::step(double dt, const World& world) {
  auto& s = state_;
  double v_des = 0, w_des = 0;
  if (s.motors_enabled) {
    if (wheels_) {
      const double vmax = limits_.max_vel_mm_s;
      const double l = std::clamp(left_target_, -vmax, vmax), r = std::clamp(right_target_, -vmax, vmax);
      v_des = (l + r) / 2;
      w_des = (r - l) / params_.effective_wheel_base_mm();
    } else {
      v_des = desired_vel();
      w_des = desired_rot_vel();
    }
  }
  s.vel_mm_s = ramp(s.vel_mm_s, v_des, limits_.accel_mm_s2, limits_.decel_mm_s2, dt);
  s.rot_vel_rad_s = ramp(s.rot_vel_rad_s, w_des, limits_.rot_accel_rad_s2, limits_.rot_decel_rad_s2, dt);
  if (!s.motors_enabled) s.vel_mm_s = s.rot_vel_rad_s = 0;
  // Near a heading or distance target, snap to it rather than dither.
  if (!wheels_ && rot_ == Rot::heading && w_des == 0 && std::abs(s.rot_vel_rad_s) < limits_.rot_decel_rad_s2 * dt) {
    s.rot_vel_rad_s = 0;
    s.pose.th_rad = heading_target_;
  }

  const double th_mid = s.pose.th_rad + s.rot_vel_rad_s * dt / 2;
  const Point from{s.pose.x_mm, s.pose.y_mm};
  const Point to{from.x + s.vel_mm_s * dt * std::cos(th_mid), from.y + s.vel_mm_s * dt * std::sin(th_mid)};
  s.pose.th_rad = geometry::normalise_angle(s.pose.th_rad + s.rot_vel_rad_s * dt);

  const bool trying = std::abs(v_des) > 0 || std::abs(s.vel_mm_s) > 0;
  const double before = world.clearance(from), after = world.clearance(to);
  const bool blocked = trying && after < params_.radius_mm && after < before - 1e-9;
  if (blocked) {
    const bool forward = (v_des != 0 ? v_des : s.vel_mm_s) > 0;
    s.vel_mm_s = 0;
    s.left_stall = s.right_stall = true;
    // Only robots with bumper rings report bumpers; a Pioneer 1 has none.
    const std::uint8_t ring = params_.subclass == "p3dx-sh" ? 0x1F : 0;
    s.front_bumpers = forward ? ring : 0;
    s.rear_bumpers = forward ? 0 : ring;
  } else {
    if (trans_ == Trans::position && !wheels_) {
      move_remaining_ -= s.vel_mm_s * dt;
      if (std::abs(move_remaining_) < 0.5) { move_remaining_ = 0; }
    }
    s.pose.x_mm = to.x;
    s.pose.y_mm = to.y;
    s.left_stall = s.right_stall = false;
    s.front_bumpers = s.rear_bumpers = 0;
  }
  s.left_mm_s = s.vel_mm_s - s.rot_vel_rad_s * params_.effective_wheel_base_mm() / 2;
  s.right_mm_s = s.vel_mm_s + s.rot_vel_rad_s * params_.effective_wheel_base_mm() / 2;
}

}  // namespace tino::sim
