#pragma once
// Unit factors and geometry per robot subclass (the doc's table). The server
// encodes with the factors of the subclass it announces; the client decodes
// with the factors of the subclass it was told.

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
  double diff_conv = 0;         // (right - left) wheel velocity to rad/s factor (mm/s -> rad/s)
  int vel2_divisor = 1;
  double max_vel_mm_s = 0;
  double max_rot_vel_deg_s = 0;
  double radius_mm = 0;         // for collisions: a circle around the centre
  double wheel_base_mm = 0;     // rotation = (right - left) / wheel_base
  double max_sonar_range_mm = 0;
  std::vector<SonarPose> sonars;

  // Raw counts to physical and back.
  double angle_units_per_rev() const;
};

std::optional<RobotParams> find_robot_params(std::string_view subclass);
std::vector<std::string> known_subclasses();

}  // namespace tino::pioneer
