#pragma once
// Unit factors and geometry per robot subclass, as ARIA's params/<subclass>.p
// give them (tests/pioneer/test_aria_params.cpp checks every value against
// those files). The server encodes with the factors of the subclass it
// announces; the client decodes with the factors of the subclass it was told:
// both ends must agree with ARIA's clients and simulators, not only with each other.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tino::pioneer {

struct SonarPose {
  double x_mm = 0, y_mm = 0, heading_deg = 0;
};

struct RobotParams {
  std::string subclass;         // "pion1m", "pion1x", "p3dx-sh"
  double angle_conv_rad = 0;    // radians per angle unit
  double dist_conv_mm = 0;      // mm per distance unit
  double vel_conv_mm_s = 0;     // mm/s per velocity unit
  double range_conv_mm = 0;     // mm per sonar range unit
  // ARIA's DiffConvFactor: rot_vel (rad/s) = (right - left) / 2 * diff_conv,
  // with wheel velocities in mm/s. An "effective" base of 2 / diff_conv mm,
  // not the wheels' physical distance (600 mm for a Pioneer 1).
  double diff_conv = 0;
  int vel2_divisor = 1;
  double max_vel_mm_s = 0;
  double max_rot_vel_deg_s = 0;
  double radius_mm = 0;         // ARIA's RobotRadius; the simulator's collision circle
  double max_sonar_range_mm = 0;
  std::vector<SonarPose> sonars;

  // Raw counts to physical and back.
  double angle_units_per_rev() const;
  // The base that turns wheel speeds into rotation as ARIA does: 2 / diff_conv.
  double effective_wheel_base_mm() const { return 2 / diff_conv; }
};

std::optional<RobotParams> find_robot_params(std::string_view subclass);
std::vector<std::string> known_subclasses();

}  // namespace tino::pioneer
