#pragma once
// The robot as the behaviors see it, free of any robot's wire: its body (what
// does not change while it runs) and its state (what one cycle reports).
// A Pioneer's parameters and SIPs become these in robot/pioneer_adapter.hpp,
// the one place that knows both; the LPS, the behaviors and the localiser
// read nothing else of the robot. Units are the runtime's (mm, radians,
// geometry/geometry.hpp).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "geometry/geometry.hpp"

namespace tino::behaviors {

// A sonar transducer's place on the robot (robot frame: x forward, y to the left).
struct SonarMount {
  double x_mm = 0, y_mm = 0;
  double heading_rad = 0;  // 0 forward, positive to the left
};

struct RobotBody {
  std::string model;               // for messages: "pion1m"
  double radius_mm = 0;            // the body's bounding circle
  double max_sonar_range_mm = 0;   // a range at (or beyond) it saw nothing
  double max_vel_mm_s = 0, max_rot_vel_rad_s = 0;
};

struct SonarReading {
  SonarMount mount;
  double range_mm = 0;     // from the transducer
  bool ever_read = false;  // false until the sonar's first reading
  bool fresh = false;      // read in this cycle (a Pioneer 1 fires its sonars in turn)
};

// The gripper's switches (limit switches, paddle contacts, break beams).
struct GripperSwitches {
  bool paddles_open = false;    // at their open limit
  bool lift_at_limit = false;   // the lift at its top or bottom
  bool outer_beam = false;      // the outer break beam is broken
  bool inner_beam = false;      // something between the paddles
  bool left_paddle = false;     // the left paddle touches something
  bool right_paddle = false;
  bool lift_moving = false;
  bool paddles_moving = false;
  bool paddles_closed() const { return left_paddle && right_paddle; }
  friend bool operator==(const GripperSwitches&, const GripperSwitches&) = default;
};

// What a behavior can ask of the gripper.
enum class GripperCommand {
  open, close,          // the paddles
  lift_up, lift_down,
  store,                // close the paddles and raise the lift
  deploy,               // open the paddles and lower the lift
  halt,                 // stop paddles and lift
};

struct RobotState {
  std::uint64_t cycle = 0;         // cycles the robot reported so far
  geometry::Pose odometry;         // th unwrapped: it keeps counting past +-pi
  double vel_mm_s = 0, rot_vel_rad_s = 0;
  bool stalled = false;            // a wheel pushes against something
  std::uint8_t front_bumpers = 0, rear_bumpers = 0;  // a bit per bumper, set when pressed
  double battery_v = 0;
  bool motors_on = false;
  std::vector<SonarReading> sonars;        // by index
  std::optional<GripperSwitches> gripper;  // absent: the robot reports no gripper
  std::optional<double> light_level;       // the photocell, 0 dark to 1; absent: none
};

}  // namespace tino::behaviors
