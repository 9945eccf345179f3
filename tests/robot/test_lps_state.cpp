// The LPS fed a hardware-neutral RobotState, as any robot's adapter makes it:
// no Pioneer type involved.
#include <doctest/doctest.h>

#include <numbers>

#include "behaviors/lps.hpp"
#include "behaviors/robot_state.hpp"
#include "map/map.hpp"

using namespace tino;

namespace {

constexpr double pi = std::numbers::pi;

const map::Map& office() {
  static const map::Map map = map::load_map(TINO_SOURCE_DIR "/kb/office.map");
  return map;
}

behaviors::RobotBody body() { return {.model = "test", .radius_mm = 200, .max_sonar_range_mm = 5000}; }

// Three sonars: one ahead reading `ahead_mm` in this cycle, one to the left
// at the maximum range (it saw nothing), one never read.
behaviors::RobotState state(std::uint64_t cycle, geometry::Pose odometry, double ahead_mm, bool ahead_fresh) {
  behaviors::RobotState s;
  s.cycle = cycle;
  s.odometry = odometry;
  s.sonars = {{.mount = {100, 0, 0}, .range_mm = ahead_mm, .ever_read = true, .fresh = ahead_fresh},
              {.mount = {0, 100, pi / 2}, .range_mm = 5000, .ever_read = true, .fresh = true},
              {.mount = {0, -100, -pi / 2}, .range_mm = 0, .ever_read = false, .fresh = false}};
  return s;
}

}  // namespace

TEST_CASE("LPS on a RobotState: a fresh echo is kept in the map frame, a maximum range or an unread sonar is no echo") {
  behaviors::Lps lps(office(), body(), {15000, 8000, pi});  // RobotHome, facing west
  lps.update(state(1, {}, 900, true));
  CHECK(lps.cycle() == 1);
  REQUIRE(lps.sonars().size() == 3);
  CHECK(lps.sonars()[0].echo);
  CHECK(lps.sonars()[0].fresh);
  CHECK(lps.sonars()[0].heading_rad == 0);
  CHECK_FALSE(lps.sonars()[1].echo);
  CHECK_FALSE(lps.sonars()[2].echo);
  REQUIRE(lps.obstacle_points().size() == 1);
  // 100 mm ahead of the centre plus 900 mm of range, westward on the map.
  CHECK(lps.obstacle_points()[0].where.x == doctest::Approx(14000));
  CHECK(lps.obstacle_points()[0].where.y == doctest::Approx(8000));
  CHECK(lps.clearance(-0.2, 0.2) == doctest::Approx(1000));
  CHECK(lps.clearance(1, 2) == doctest::Approx(5000));  // nothing to the left: the sonars' maximum range
}

TEST_CASE("LPS on a RobotState: odometry composes with the start, its unwrapped heading is normalised, a stale reading adds nothing") {
  behaviors::Lps lps(office(), body(), {15000, 8000, pi});
  lps.update(state(1, {}, 900, true));
  lps.update(state(2, {500, 0, 0.5 + 2 * pi}, 900, false));  // a turn and a half, 500 mm along the start heading
  CHECK(lps.pose().x_mm == doctest::Approx(14500));
  CHECK(lps.pose().y_mm == doctest::Approx(8000));
  CHECK(lps.pose().th_rad == doctest::Approx(0.5 - pi));
  CHECK(lps.odometry().th_rad == doctest::Approx(0.5 + 2 * pi));  // the odometry as the robot reported it
  CHECK_FALSE(lps.sonars()[0].fresh);
  CHECK(lps.obstacle_points().size() == 1);  // the echo of cycle 1, not a second one
}

TEST_CASE("LPS on a RobotState: stall cycles count in a row, velocity, photocell and gripper pass through") {
  behaviors::Lps lps(office(), body(), {15000, 8000, pi});
  auto s = state(1, {}, 900, true);
  s.stalled = true;
  s.vel_mm_s = 120;
  s.light_level = 0.25;
  s.gripper = behaviors::GripperSwitches{.inner_beam = true};
  lps.update(s);
  s.cycle = 2;
  lps.update(s);
  CHECK(lps.stalled_cycles() == 2);
  CHECK(lps.vel_mm_s() == 120);
  CHECK(lps.light_level() == 0.25);
  REQUIRE(lps.gripper());
  CHECK(lps.gripper()->inner_beam);
  s.cycle = 3;
  s.stalled = false;
  s.gripper.reset();
  s.light_level.reset();
  lps.update(s);
  CHECK(lps.stalled_cycles() == 0);
  CHECK_FALSE(lps.gripper());
  CHECK_FALSE(lps.light_level());
}
