#include "robot/pioneer_adapter.hpp"

#include "geometry/geometry.hpp"
#include "pioneer/command.hpp"

namespace tino::robot {

behaviors::RobotBody body_of(const pioneer::RobotParams& params) {
  behaviors::RobotBody body;
  body.model = params.subclass;
  body.radius_mm = params.radius_mm;
  body.max_sonar_range_mm = params.max_sonar_range_mm;
  body.max_vel_mm_s = params.max_vel_mm_s;
  body.max_rot_vel_rad_s = geometry::deg_to_rad(params.max_rot_vel_deg_s);
  return body;
}

behaviors::GripperSwitches switches_of(const pioneer::GripperSwitches& s) {
  return {.paddles_open = s.paddles_open,
          .lift_at_limit = s.lift_at_limit,
          .outer_beam = s.outer_beam,
          .inner_beam = s.inner_beam,
          .left_paddle = s.left_paddle,
          .right_paddle = s.right_paddle,
          .lift_moving = s.lift_moving,
          .paddles_moving = s.paddles_moving};
}

behaviors::RobotState state_of(const pioneer::RobotState& state) {
  behaviors::RobotState out;
  out.cycle = state.sip_count;
  out.odometry = {state.x_mm, state.y_mm, state.th_rad};
  out.vel_mm_s = state.vel_mm_s;
  out.rot_vel_rad_s = state.rot_vel_rad_s;
  out.stalled = state.left_stall || state.right_stall;
  out.front_bumpers = state.front_bumpers;
  out.rear_bumpers = state.rear_bumpers;
  out.battery_v = state.battery_v;
  out.motors_on = state.motors_on;
  out.sonars.reserve(state.sonars.size());
  for (const auto& sonar : state.sonars)
    out.sonars.push_back({.mount = {sonar.pose.x_mm, sonar.pose.y_mm, geometry::deg_to_rad(sonar.pose.heading_deg)},
                          .range_mm = sonar.range_mm,
                          .ever_read = sonar.updated_at_sip > 0,
                          .fresh = sonar.updated_at_sip == state.sip_count});
  if (state.gripper) out.gripper = switches_of(*state.gripper);
  out.light_level = state.light_level;
  return out;
}

pioneer::GripperCommand to_pioneer(behaviors::GripperCommand command) {
  using behaviors::GripperCommand;
  switch (command) {
    case GripperCommand::open: return pioneer::GripperCommand::grip_open;
    case GripperCommand::close: return pioneer::GripperCommand::grip_close;
    case GripperCommand::lift_up: return pioneer::GripperCommand::lift_up;
    case GripperCommand::lift_down: return pioneer::GripperCommand::lift_down;
    case GripperCommand::store: return pioneer::GripperCommand::store;
    case GripperCommand::deploy: return pioneer::GripperCommand::deploy;
    case GripperCommand::halt: return pioneer::GripperCommand::halt;
  }
  return pioneer::GripperCommand::halt;  // not reached: every command is listed
}

void send(pioneer::Link& link, const behaviors::MotionCommand& motion,
          const std::vector<behaviors::GripperCommand>& gripper) {
  link.set_velocity(motion.vel_mm_s);
  link.set_rot_velocity(motion.rot_vel_rad_s);
  for (const auto command : gripper)
    link.send(pioneer::make_command(pioneer::Command::gripper, static_cast<int>(to_pioneer(command))));
}

}  // namespace tino::robot
