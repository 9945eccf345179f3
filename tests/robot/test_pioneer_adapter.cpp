// robot/pioneer_adapter.hpp: the one place where a Pioneer's parameters,
// SIPs and commands meet the hardware-neutral RobotBody, RobotState and
// gripper commands the behaviors use.
#include <doctest/doctest.h>

#include <numbers>
#include <set>

#include "pioneer/gripper.hpp"
#include "pioneer/robot_params.hpp"
#include "pioneer/robot_state.hpp"
#include "robot/pioneer_adapter.hpp"

using namespace tino;

TEST_CASE("pioneer adapter: a Pioneer 1's parameters become its body, in millimetres and radians") {
  const auto params = *pioneer::find_robot_params("pion1m");
  const behaviors::RobotBody body = robot::body_of(params);
  CHECK(body.model == "pion1m");
  CHECK(body.radius_mm == params.radius_mm);
  CHECK(body.max_sonar_range_mm == params.max_sonar_range_mm);
  CHECK(body.max_vel_mm_s == params.max_vel_mm_s);
  CHECK(body.max_rot_vel_rad_s == doctest::Approx(params.max_rot_vel_deg_s * std::numbers::pi / 180));
}

TEST_CASE("pioneer adapter: a decoded SIP becomes the state the behaviors read") {
  const auto params = *pioneer::find_robot_params("pion1m");
  pioneer::RobotState sip;
  sip.sip_count = 42;
  sip.x_mm = 1200;
  sip.y_mm = -300;
  sip.th_rad = 7.0;  // unwrapped: the LPS normalises, the odometry keeps counting
  sip.vel_mm_s = 250;
  sip.rot_vel_rad_s = -0.5;
  sip.right_stall = true;
  sip.front_bumpers = 0b00100;
  sip.battery_v = 12.6;
  sip.motors_on = true;
  sip.sonars.resize(3);
  for (std::size_t i = 0; i < 3; ++i) sip.sonars[i].pose = params.sonars[i];
  sip.sonars[0] = {900, params.sonars[0], 42};  // read in this SIP
  sip.sonars[1] = {1500, params.sonars[1], 41};  // read in the last one
  sip.sonars[2].range_mm = 0;                    // never read
  sip.gripper = pioneer::decode_gripper_switches(0b00001000);  // paddles open, lift at its limit, inner beam broken
  sip.light_level = 0.75;

  const behaviors::RobotState state = robot::state_of(sip);
  CHECK(state.cycle == 42);
  CHECK(state.odometry.x_mm == 1200);
  CHECK(state.odometry.y_mm == -300);
  CHECK(state.odometry.th_rad == 7.0);
  CHECK(state.vel_mm_s == 250);
  CHECK(state.rot_vel_rad_s == -0.5);
  CHECK(state.stalled);  // either wheel
  CHECK(state.front_bumpers == 0b00100);
  CHECK(state.battery_v == doctest::Approx(12.6));
  CHECK(state.motors_on);
  REQUIRE(state.sonars.size() == 3);
  CHECK(state.sonars[0].range_mm == 900);
  CHECK(state.sonars[0].mount.x_mm == params.sonars[0].x_mm);
  CHECK(state.sonars[0].mount.y_mm == params.sonars[0].y_mm);
  CHECK(state.sonars[0].mount.heading_rad == doctest::Approx(params.sonars[0].heading_deg * std::numbers::pi / 180));
  CHECK(state.sonars[0].mount.heading_rad != 0);  // pion1m's first sonar looks to the side
  CHECK(state.sonars[0].ever_read);
  CHECK(state.sonars[0].fresh);
  CHECK(state.sonars[1].ever_read);
  CHECK_FALSE(state.sonars[1].fresh);
  CHECK_FALSE(state.sonars[2].ever_read);
  CHECK_FALSE(state.sonars[2].fresh);
  REQUIRE(state.gripper);
  CHECK(state.gripper->paddles_open);
  CHECK(state.gripper->lift_at_limit);
  CHECK(state.gripper->inner_beam);
  CHECK_FALSE(state.gripper->outer_beam);
  CHECK(state.gripper->paddles_closed());  // both paddle contacts (active low) read touching
  CHECK(state.light_level == 0.75);

  sip.left_stall = sip.right_stall = false;
  sip.gripper.reset();
  sip.light_level.reset();
  const behaviors::RobotState free = robot::state_of(sip);
  CHECK_FALSE(free.stalled);
  CHECK_FALSE(free.gripper);
  CHECK_FALSE(free.light_level);
}

TEST_CASE("pioneer adapter: each gripper command is a distinct ArGripper command") {
  using behaviors::GripperCommand;
  CHECK(robot::to_pioneer(GripperCommand::open) == pioneer::GripperCommand::grip_open);
  CHECK(robot::to_pioneer(GripperCommand::close) == pioneer::GripperCommand::grip_close);
  CHECK(robot::to_pioneer(GripperCommand::lift_up) == pioneer::GripperCommand::lift_up);
  CHECK(robot::to_pioneer(GripperCommand::lift_down) == pioneer::GripperCommand::lift_down);
  CHECK(robot::to_pioneer(GripperCommand::store) == pioneer::GripperCommand::store);
  CHECK(robot::to_pioneer(GripperCommand::deploy) == pioneer::GripperCommand::deploy);
  CHECK(robot::to_pioneer(GripperCommand::halt) == pioneer::GripperCommand::halt);
  std::set<pioneer::GripperCommand> distinct;
  for (const auto c : {GripperCommand::open, GripperCommand::close, GripperCommand::lift_up, GripperCommand::lift_down,
                       GripperCommand::store, GripperCommand::deploy, GripperCommand::halt})
    distinct.insert(robot::to_pioneer(c));
  CHECK(distinct.size() == 7);
}
