// The unit tables of both ends against ARIA's own parameter files: the values
// below are transcribed from AriaCoda's params/pion1m.p, pion1x.p and
// p3dx-sh.p (section "Conversion factors", MaxVelocity, MaxRVelocity,
// RobotRadius, SonarUnit). ARIA prints its factors rounded to 5 decimals, so
// a table matches when it rounds to ARIA's figure. Then the turn rate: what
// tino-sim encodes in the wheel velocities, decoded the way ARIA decodes it
// (ArRobot::processMotorPacket: (R - L) / 2 * DiffConvFactor), and by the link.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "geometry/geometry.hpp"
#include "map/map.hpp"
#include "pioneer/robot_params.hpp"
#include "pioneer/robot_state.hpp"
#include "sim/simulation.hpp"

using namespace tino;

namespace {

struct AriaParams {
  const char* subclass;
  double angle_conv, dist_conv, vel_conv, range_conv, diff_conv, vel2_divisor;
  double max_velocity, max_rvelocity, robot_radius;
  std::vector<pioneer::SonarPose> sonars;
};

const std::vector<pioneer::SonarPose> kPioneer1Sonars{{100, 100, 90}, {120, 80, 30}, {130, 40, 15}, {130, 0, 0},
                                                      {130, -40, -15}, {120, -80, -30}, {100, -100, -90}};

const std::array kAria{
    AriaParams{"pion1m", 0.00614, 0.05066, 2.53320, 0.17340, 0.00333, 4, 400, 100, 220, kPioneer1Sonars},
    AriaParams{"pion1x", 0.00614, 0.05066, 2.53320, 0.17340, 0.00333, 4, 400, 100, 220, kPioneer1Sonars},
    AriaParams{"p3dx-sh", 0.00153, 1, 1, 1, 0.00560, 20, 2200, 500, 250,
               {{69, 136, 90}, {114, 119, 50}, {148, 78, 30}, {166, 27, 10}, {166, -27, -10}, {148, -78, -30},
                {114, -119, -50}, {69, -136, -90}, {-157, -136, -90}, {-203, -119, -130}, {-237, -78, -150},
                {-255, -27, -170}, {-255, 27, 170}, {-237, 78, 150}, {-203, 119, 130}, {-157, 136, 90}}},
};

bool rounds_to(double ours, double aria) { return std::abs(ours - aria) <= 0.5e-5 + 1e-12; }

}  // namespace

TEST_CASE("every subclass's unit table is ARIA's params file") {
  CHECK(pioneer::known_subclasses().size() == kAria.size());
  for (const auto& aria : kAria) {
    CAPTURE(aria.subclass);
    const auto ours = pioneer::find_robot_params(aria.subclass);
    REQUIRE(ours);
    CHECK(rounds_to(ours->angle_conv_rad, aria.angle_conv));
    CHECK(rounds_to(ours->dist_conv_mm, aria.dist_conv));
    CHECK(rounds_to(ours->vel_conv_mm_s, aria.vel_conv));
    CHECK(rounds_to(ours->range_conv_mm, aria.range_conv));
    CHECK(ours->diff_conv == aria.diff_conv);
    CHECK(ours->vel2_divisor == aria.vel2_divisor);
    CHECK(ours->max_vel_mm_s == aria.max_velocity);
    CHECK(ours->max_rot_vel_deg_s == aria.max_rvelocity);
    CHECK(ours->radius_mm == aria.robot_radius);
    REQUIRE(ours->sonars.size() == aria.sonars.size());
    for (std::size_t i = 0; i < aria.sonars.size(); ++i) {
      CAPTURE(i);
      CHECK(ours->sonars[i].x_mm == aria.sonars[i].x_mm);
      CHECK(ours->sonars[i].y_mm == aria.sonars[i].y_mm);
      CHECK(ours->sonars[i].heading_deg == aria.sonars[i].heading_deg);
    }
  }
}

TEST_CASE("a commanded turn rate reads the same in ARIA's decoding, the link's and the simulator's truth") {
  const auto world_map = map::load_map(TINO_SOURCE_DIR "/kb/office.map");
  for (const auto& aria : kAria) {
    CAPTURE(aria.subclass);
    const auto params = *pioneer::find_robot_params(aria.subclass);
    sim::SimulationOptions options;
    options.start = geometry::Pose{12500, 4500, 0};  // the middle of Room12: room to turn
    sim::Simulation simulation(sim::World(world_map), params, {}, options);
    simulation.command({static_cast<std::uint8_t>(pioneer::Command::rvel), 40, {}});
    for (int i = 0; i < 20; ++i) simulation.advance_cycle();  // up to speed
    const auto sip = simulation.sip();
    const double left = sip.left_vel * aria.vel_conv, right = sip.right_vel * aria.vel_conv;
    // ARIA uses the tail's rotational velocity when the SIP carries it, the
    // wheels otherwise: check the wheels in both cases, they must agree.
    const double aria_deg_s = (right - left) / 2 * geometry::rad_to_deg(aria.diff_conv);
    CHECK(aria_deg_s == doctest::Approx(40).epsilon(0.02));
    CHECK(geometry::rad_to_deg(simulation.truth().rot_vel_rad_s) == doctest::Approx(40).epsilon(0.001));
    if (sip.tail.rot_vel_x10) CHECK(*sip.tail.rot_vel_x10 == 400);
    pioneer::SipInterpreter interpreter(params);
    pioneer::RobotState state;
    std::string why;
    REQUIRE(interpreter.apply(sip, state, why));
    CHECK(geometry::rad_to_deg(state.rot_vel_rad_s) == doctest::Approx(40).epsilon(0.02));
  }
}
