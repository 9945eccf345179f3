#pragma once
// PickUp() and PutDown() with the Pioneer gripper (kb/mail.kb), and the
// channel their GRIPPER commands leave the controller by. The robot stands
// still; each step sends one command and waits until the gripper's switches
// (limit switches, paddle contacts, break beams) show it done:
//   PickUp:  deploy (paddles open, lift down); the inner break beam must be
//            broken, something is between the paddles; close the paddles
//            until they touch it; raise the lift. Holding: beam still broken.
//   PutDown: the beam must be broken (it holds something); lower the lift,
//            open the paddles, raise the empty gripper; the beam clears.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "behaviors/lps.hpp"
#include "behaviors/robot_state.hpp"
#include "executor/behavior_catalogue.hpp"

namespace tino::behaviors {

// The gripper commands the behaviors asked for this cycle, for the caller
// (link runner, lock-step test) to send to the robot.
class GripperChannel {
 public:
  void send(GripperCommand command) { pending_.push_back(command); }
  std::vector<GripperCommand> take() { return std::exchange(pending_, {}); }

 private:
  std::vector<GripperCommand> pending_;
};

struct GripperTuning {
  int settle_cycles = 3;    // a command shows in the switches only a SIP or two later
  int max_cycles = 150;     // 15 s for the whole sequence
};

// A sequence of gripper steps, each a command and the switches it waits for.
class GripperSequence : public executor::RunningBehavior {
 public:
  void stop() noexcept override;

 protected:
  GripperSequence(const Lps& lps, GripperChannel& gripper, std::string name, GripperTuning tuning);
  // Sends `command` once, then waits until `done(switches)`; true when it is.
  bool command_until(GripperCommand command, bool (*done)(const GripperSwitches&));
  // A failure when the robot has no gripper or the sequence takes too long.
  std::optional<executor::Tick> trouble();
  const GripperSwitches& switches() const { return *lps_.gripper(); }
  executor::Tick fail(const std::string& why);

  const Lps& lps_;
  GripperChannel& gripper_;
  std::string name_;
  GripperTuning tuning_;
  int phase_ = 0;

 private:
  int steps_ = 0, sent_at_ = -1;
};

class PickUp final : public GripperSequence {
 public:
  PickUp(const Lps& lps, GripperChannel& gripper, GripperTuning tuning = {});
  executor::Tick step() override;
};

class PutDown final : public GripperSequence {
 public:
  PutDown(const Lps& lps, GripperChannel& gripper, GripperTuning tuning = {});
  executor::Tick step() override;
};

}  // namespace tino::behaviors
