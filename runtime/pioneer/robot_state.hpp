#pragma once
// The robot's state as the link decodes it from SIPs: physical units, the
// position counters unwrapped, a plausibility filter against the rare
// corrupted packet whose checksum happens to match. Free of I/O.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pioneer/gripper.hpp"
#include "pioneer/robot_params.hpp"
#include "pioneer/sip.hpp"

namespace tino::pioneer {

struct SonarState {
  double range_mm = 0;
  SonarPose pose;                  // on the robot, from the subclass table
  std::uint64_t updated_at_sip = 0;  // 0: never read
};

struct RobotState {
  std::uint64_t sip_count = 0;     // SIPs accepted; a cycle counter for the runtime
  std::chrono::steady_clock::time_point received{};
  double x_mm = 0, y_mm = 0;       // odometry, unwrapped
  double th_rad = 0;               // unwrapped: keeps counting past +-pi
  double heading_rad = 0;          // th_rad in (-pi, pi]
  double left_vel_mm_s = 0, right_vel_mm_s = 0;
  double vel_mm_s = 0, rot_vel_rad_s = 0;
  double battery_v = 0;
  bool left_stall = false, right_stall = false;
  std::uint8_t front_bumpers = 0, rear_bumpers = 0;
  std::uint16_t flags = 0;
  bool motors_on = false, sonar_on = false, estop = false;
  bool moving = false;             // SIP id 0x33
  std::vector<SonarState> sonars;  // by index
  SipTail tail;
  // What the behaviors read of the tail, without its wire details; absent
  // when the robot does not send the bytes. The gripper's switches come from
  // the byte ARIA's ArGripper reads them from (see pioneer/gripper.hpp).
  std::optional<GripperSwitches> gripper;
  std::optional<double> light_level;  // the analog input (a photocell): 0 dark to 1 (255)
};

class SipInterpreter {
 public:
  SipInterpreter(RobotParams params, double max_jump_mm = 600);
  // Returns false (and says why) if the SIP is refused.
  bool apply(const RawSip& sip, RobotState& state, std::string& why);
  // The next SIP may jump (after SETO): accept it as the new origin.
  void expect_jump() { rebase_ = true; }
  const RobotParams& params() const { return params_; }

 private:
  RobotParams params_;
  double max_jump_mm_;
  bool have_first_ = false, rebase_ = false;
  std::uint16_t last_x_ = 0, last_y_ = 0;
  std::int16_t last_th_ = 0;
  std::int64_t x_counts_ = 0, y_counts_ = 0, th_counts_ = 0;
  int refused_in_a_row_ = 0;
};

// A 15-bit counter's change, as a signed step.
std::int64_t wrap_delta15(std::uint16_t now, std::uint16_t before);

}  // namespace tino::pioneer
