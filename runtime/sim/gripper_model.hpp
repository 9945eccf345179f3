#pragma once
// The simulated Pioneer gripper: two paddles and a lift driven by GRIPPER
// commands (pioneer/gripper.hpp), each taking a while to travel, and the
// switches a real gripper reports (limits, paddle contacts, break beams).
// Closing the lowered paddles in a room with a package grasps it; opening
// them lets it go where the robot stands. The thesis simulated PickUp and
// PutDown the same way: the package is within reach anywhere in its room.

#include <optional>
#include <string>

#include "geometry/geometry.hpp"
#include "pioneer/gripper.hpp"
#include "sim/diff_drive.hpp"
#include "sim/world.hpp"

namespace tino::sim {

class GripperModel {
 public:
  static constexpr double kPaddleTravelS = 1.0;  // fully open to fully closed
  static constexpr double kLiftTravelS = 1.5;    // top to bottom
  static constexpr double kGraspAt = 0.7;        // paddle position where they close on a package

  // GRIPPER's argument; unknown values are ignored (as the firmware does).
  void command(int value);
  void step(double dt, World& world, const geometry::Pose& robot);
  pioneer::GripperSwitches switches(const World& world, const geometry::Pose& robot) const;
  const std::optional<std::string>& held() const { return held_; }

 private:
  double paddles_ = 1;     // 0 open, 1 closed (stored at power-on)
  double lift_ = 0;        // 0 top, 1 bottom
  double paddle_target_ = 1, lift_target_ = 0;
  std::optional<std::string> held_;
};

}  // namespace tino::sim
