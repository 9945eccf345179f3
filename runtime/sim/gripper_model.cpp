#include "sim/gripper_model.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/geometry.hpp"

namespace tino::sim {

using pioneer::GripperCommand;

void GripperModel::command(int value) {
  switch (static_cast<GripperCommand>(value)) {
    case GripperCommand::grip_open: paddle_target_ = 0; break;
    case GripperCommand::grip_close: paddle_target_ = 1; break;
    case GripperCommand::grip_stop: paddle_target_ = paddles_; break;
    case GripperCommand::lift_up: lift_target_ = 0; break;
    case GripperCommand::lift_down: lift_target_ = 1; break;
    case GripperCommand::lift_stop: lift_target_ = lift_; break;
    case GripperCommand::store: paddle_target_ = 1; lift_target_ = 0; break;
    case GripperCommand::deploy: paddle_target_ = 0; lift_target_ = 1; break;
    case GripperCommand::halt: paddle_target_ = paddles_; lift_target_ = lift_; break;
    default: break;  // GRIP_PRESSURE, LIFT_CARRY: timings a simulation does not need
  }
}

void GripperModel::step(double dt, World& world, const geometry::Pose& robot) {
  const auto approach = [dt](double& at, double target, double travel_s) {
    const double step = dt / travel_s;
    at = std::abs(target - at) <= step ? target : at + std::copysign(step, target - at);
  };
  const Point here{robot.x_mm, robot.y_mm};
  if (held_ && paddle_target_ < paddles_) {
    // Opening the paddles lets the package go, lift up or down.
    world.drop_package(*held_, here);
    held_.reset();
  }
  const double closed_limit = held_ ? kGraspAt : 1.0;
  const double before = paddles_;
  approach(paddles_, std::min(paddle_target_, closed_limit), kPaddleTravelS);
  approach(lift_, lift_target_, kLiftTravelS);
  // The paddles close on a package as they pass the grasp point, lift lowered.
  if (!held_ && lift_ == 1 && before < kGraspAt && paddles_ >= kGraspAt) {
    if (auto package = world.package_within_reach(here)) {
      world.take_package(*package);
      held_ = *package;
      paddles_ = kGraspAt;
    }
  }
}

pioneer::GripperSwitches GripperModel::switches(const World& world, const geometry::Pose& robot) const {
  pioneer::GripperSwitches s;
  s.paddles_open = paddles_ == 0;
  s.lift_at_limit = lift_ == 0 || lift_ == 1;
  // The beams cross between the paddles: broken by a package held, or by one
  // the lowered, open gripper is around.
  const bool around = lift_ == 1 && paddles_ < kGraspAt && world.package_within_reach({robot.x_mm, robot.y_mm});
  s.inner_beam = s.outer_beam = held_.has_value() || around;
  s.left_paddle = s.right_paddle = held_.has_value() || paddles_ == 1;
  s.lift_moving = lift_ != lift_target_;
  s.paddles_moving = paddles_ != (held_ ? std::min(paddle_target_, kGraspAt) : paddle_target_);
  return s;
}

}  // namespace tino::sim
