#include "pioneer/robot_state.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace tino::pioneer {

std::int64_t wrap_delta15(std::uint16_t now, std::uint16_t before) {
  std::int64_t d = static_cast<std::int64_t>(now & 0x7FFF) - static_cast<std::int64_t>(before & 0x7FFF);
  if (d > 0x3FFF) d -= 0x8000;
  if (d < -0x4000) d += 0x8000;
  return d;
}

SipInterpreter::SipInterpreter(RobotParams params, double max_jump_mm)
    : params_(std::move(params)), max_jump_mm_(max_jump_mm) {}

bool SipInterpreter::apply(const RawSip& sip, RobotState& state, std::string& why) {
  const long per_rev = std::lround(params_.angle_units_per_rev());
  if (sip.theta < -per_rev / 2 - 1 || sip.theta > per_rev / 2) {
    why = fmt::format("heading {} outside the subclass's +-{} angle units", sip.theta, per_rev / 2);
    return false;
  }
  if (!have_first_ || rebase_) {
    x_counts_ = sip.x & 0x7FFF;
    y_counts_ = sip.y & 0x7FFF;
    // A 15-bit counter above half its range is a small negative position.
    if (x_counts_ > 0x3FFF) x_counts_ -= 0x8000;
    if (y_counts_ > 0x3FFF) y_counts_ -= 0x8000;
    th_counts_ = sip.theta;
    have_first_ = true;
    rebase_ = false;
  } else {
    const auto dx = wrap_delta15(sip.x, last_x_), dy = wrap_delta15(sip.y, last_y_);
    std::int64_t dth = sip.theta - last_th_;
    if (dth > per_rev / 2) dth -= per_rev;
    if (dth < -per_rev / 2) dth += per_rev;
    const double jump = std::hypot(static_cast<double>(dx), static_cast<double>(dy)) * params_.dist_conv_mm;
    if (jump > max_jump_mm_) {
      // Several refusals in a row that agree with each other are the robot
      // being somewhere else (another client reset it), not noise.
      if (++refused_in_a_row_ < 5) {
        why = fmt::format("position jumped {:.0f} mm in one SIP", jump);
        return false;
      }
      refused_in_a_row_ = 0;
      rebase_ = true;
      return apply(sip, state, why);
    }
    x_counts_ += dx;
    y_counts_ += dy;
    th_counts_ += dth;
  }
  refused_in_a_row_ = 0;
  last_x_ = sip.x;
  last_y_ = sip.y;
  last_th_ = sip.theta;

  ++state.sip_count;
  state.received = std::chrono::steady_clock::now();
  state.x_mm = x_counts_ * params_.dist_conv_mm;
  state.y_mm = y_counts_ * params_.dist_conv_mm;
  state.th_rad = th_counts_ * params_.angle_conv_rad;
  state.heading_rad = std::remainder(state.th_rad, 2 * std::numbers::pi);
  state.left_vel_mm_s = sip.left_vel * params_.vel_conv_mm_s;
  state.right_vel_mm_s = sip.right_vel * params_.vel_conv_mm_s;
  state.vel_mm_s = (state.left_vel_mm_s + state.right_vel_mm_s) / 2;
  if (sip.tail.rot_vel_x10)
    state.rot_vel_rad_s = *sip.tail.rot_vel_x10 / 10.0 * std::numbers::pi / 180;
  else
    state.rot_vel_rad_s = (state.right_vel_mm_s - state.left_vel_mm_s) / 2 * params_.diff_conv;  // as ARIA
  state.gripper = sip.tail.analog_port ? std::optional(decode_gripper_switches(*sip.tail.analog_port)) : std::nullopt;
  state.light_level = sip.tail.analog ? std::optional(*sip.tail.analog / 255.0) : std::nullopt;
  state.battery_v = sip.tail.battery_x10 ? *sip.tail.battery_x10 / 10.0 : sip.battery_dv / 10.0;
  state.left_stall = left_stall(sip.stall_bumpers);
  state.right_stall = right_stall(sip.stall_bumpers);
  state.front_bumpers = front_bumpers(sip.stall_bumpers);
  state.rear_bumpers = rear_bumpers(sip.stall_bumpers);
  state.flags = sip.flags;
  state.motors_on = sip.flags & kFlagMotorsOn;
  state.sonar_on = sip.flags & kFlagSonarArrays;
  state.estop = sip.flags & kFlagEstop;
  state.moving = sip.id == kSipMoving;
  if (state.sonars.size() != params_.sonars.size()) {
    state.sonars.assign(params_.sonars.size(), {});
    for (std::size_t i = 0; i < params_.sonars.size(); ++i) state.sonars[i].pose = params_.sonars[i];
  }
  for (const auto& r : sip.sonars) {
    // A robot with more transducers than the table knows: keep what we can place.
    if (r.index >= state.sonars.size()) continue;
    auto& s = state.sonars[r.index];
    s.range_mm = r.range * params_.range_conv_mm;
    s.updated_at_sip = state.sip_count;
  }
  state.tail = sip.tail;
  return true;
}

}  // namespace tino::pioneer
