#include "pioneer/robot_params.hpp"

#include <numbers>

namespace tino::pioneer {
namespace {

RobotParams pioneer1(std::string subclass) {
  RobotParams p;
  p.subclass = std::move(subclass);
  p.angle_conv_rad = 2 * std::numbers::pi / 1024;
  p.dist_conv_mm = 0.05066;
  p.vel_conv_mm_s = 2.5332;
  p.range_conv_mm = 0.1734;
  p.diff_conv = 0.00333;
  p.vel2_divisor = 4;
  p.max_vel_mm_s = 400;
  p.max_rot_vel_deg_s = 100;
  p.radius_mm = 220;
  // 15-bit range counts of 0.1734 mm reach 5.68 m; sonars of the day saw ~5 m.
  p.max_sonar_range_mm = 5000;
  p.sonars = {{100, 100, 90}, {120, 80, 30}, {130, 40, 15}, {130, 0, 0},
              {130, -40, -15}, {120, -80, -30}, {100, -100, -90}};
  return p;
}

RobotParams p3dx_sh() {
  RobotParams p;
  p.subclass = "p3dx-sh";
  p.angle_conv_rad = 2 * std::numbers::pi / 4096;
  p.dist_conv_mm = 1;
  p.vel_conv_mm_s = 1;
  p.range_conv_mm = 1;
  p.diff_conv = 0.0056;
  p.vel2_divisor = 20;
  // ARIA's absolute maxima (MaxVelocity, MaxRVelocity); its TransVelMax and
  // RotVelMax are 0 there, "take the firmware's".
  p.max_vel_mm_s = 2200;
  p.max_rot_vel_deg_s = 500;
  p.radius_mm = 250;
  p.max_sonar_range_mm = 5000;
  p.sonars = {{69, 136, 90},     {114, 119, 50},   {148, 78, 30},    {166, 27, 10},
              {166, -27, -10},   {148, -78, -30},  {114, -119, -50}, {69, -136, -90},
              {-157, -136, -90}, {-203, -119, -130}, {-237, -78, -150}, {-255, -27, -170},
              {-255, 27, 170},   {-237, 78, 150},  {-203, 119, 130}, {-157, 136, 90}};
  return p;
}

}  // namespace

double RobotParams::angle_units_per_rev() const { return 2 * std::numbers::pi / angle_conv_rad; }

std::optional<RobotParams> find_robot_params(std::string_view subclass) {
  if (subclass == "pion1m" || subclass == "pion1x") return pioneer1(std::string(subclass));
  if (subclass == "p3dx-sh") return p3dx_sh();
  return std::nullopt;
}

std::vector<std::string> known_subclasses() { return {"pion1m", "pion1x", "p3dx-sh"}; }

}  // namespace tino::pioneer
