#pragma once
// The one place where a Pioneer meets the hardware-neutral runtime: its
// parameters and decoded SIPs become the behaviors' RobotBody and
// RobotState, and a cycle's motion and gripper commands become Pioneer
// commands. The controller, the LPS, the behaviors and the localiser never
// see a pioneer:: type.

#include <vector>

#include "behaviors/fuzzy_blender.hpp"
#include "behaviors/robot_state.hpp"
#include "pioneer/gripper.hpp"
#include "pioneer/link.hpp"
#include "pioneer/robot_params.hpp"
#include "pioneer/robot_state.hpp"

namespace tino::robot {

behaviors::RobotBody body_of(const pioneer::RobotParams& params);
behaviors::RobotState state_of(const pioneer::RobotState& state);
behaviors::GripperSwitches switches_of(const pioneer::GripperSwitches& switches);

pioneer::GripperCommand to_pioneer(behaviors::GripperCommand command);

// One cycle's commands over the link: the velocities, then the gripper's.
void send(pioneer::Link& link, const behaviors::MotionCommand& motion,
          const std::vector<behaviors::GripperCommand>& gripper);

}  // namespace tino::robot
