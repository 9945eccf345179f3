// The parts of the behaviors without a simulator: artifacts from the map, the
// LPS's frames and the fuzzy blender's answers to typical situations (the
// vocabulary's checks: test_vocabulary.cpp).
#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "behaviors/artifacts.hpp"
#include "behaviors/fuzzy_blender.hpp"
#include "behaviors/lps.hpp"
#include "geometry/geometry.hpp"
#include "robot/pioneer_adapter.hpp"

using namespace tino;
using namespace tino::behaviors;

namespace {

using tino::geometry::deg_to_rad;

const map::Map& office() {
  static const map::Map map = map::load_map(TINO_SOURCE_DIR "/kb/office.map");
  return map;
}

// A robot state at the odometry origin whose sonars see nothing, except
// those overridden (index -> range).
// `sip` moves time on: the LPS forgets echoes older than 3 s (30 SIPs).
pioneer::RobotState state_with(const pioneer::RobotParams& params, std::map<std::size_t, double> ranges = {},
                               std::uint64_t sip = 1) {
  pioneer::RobotState state;
  state.sip_count = sip;
  state.sonars.resize(params.sonars.size());
  for (std::size_t i = 0; i < params.sonars.size(); ++i) {
    state.sonars[i].pose = params.sonars[i];
    state.sonars[i].range_mm = ranges.count(i) ? ranges[i] : params.max_sonar_range_mm;
    state.sonars[i].updated_at_sip = sip;
  }
  return state;
}

struct Bench {
  pioneer::RobotParams params = *pioneer::find_robot_params("pion1m");
  Lps lps{office(), robot::body_of(params), geometry::Pose{10000, 8000, 0}};  // in Corridor1, facing east
  FuzzyBlender blender;
  std::uint64_t sip = 1;

  // Each situation is seen afresh: 100 SIPs after the last one.
  void see(std::map<std::size_t, double> ranges = {}) {
    sip += 100;
    lps.update(robot::state_of(state_with(params, std::move(ranges), sip)));
  }
  MotionCommand drive_to(map::Point goal, std::map<std::size_t, double> ranges = {}) {
    see(std::move(ranges));
    blender.begin_cycle();
    blender.want_goal(goal);
    blender.want_avoid();
    return blender.evaluate(lps);
  }
};

}  // namespace

TEST_CASE("artifacts: approach points, junctions and door passages of the office map") {
  const auto& map = office();
  const auto approach = door_approach(map, corridor_named(map, "Corridor1"), door_named(map, "Door4"));
  CHECK(approach == map::Point{12450, 8000});
  CHECK(door_approach(map, corridor_named(map, "Corridor7"), door_named(map, "Door8")) == map::Point{12450, 1000});
  CHECK(junction(corridor_named(map, "Corridor1"), corridor_named(map, "Corridor5")) == map::Point{6000, 8000});
  CHECK(junction(corridor_named(map, "Corridor5"), corridor_named(map, "Corridor7")) == map::Point{6000, 1000});
  const auto passage = door_passage(map, door_named(map, "Door4"), 1000);
  CHECK(passage.normal.x == doctest::Approx(0));
  CHECK(passage.normal.y == doctest::Approx(-1));  // from Corridor1 into Room12: south
  CHECK(passage.inside.y == doctest::Approx(6000));
  CHECK(passage.outside == map::Point{12450, 8000});
  const auto door3 = door_passage(map, door_named(map, "Door3"), 1000);
  CHECK(door3.normal.y == doctest::Approx(1));  // into Room11: north
  CHECK_THROWS_WITH_AS(door_approach(map, corridor_named(map, "Corridor1"), door_named(map, "Door8")),
                       "Door8 does not open on Corridor1 (it joins Corridor7 and Room12)", std::invalid_argument);
  CHECK_THROWS_WITH_AS(corridor_named(map, "Corridor9"), "the map has no corridor named `Corridor9`", std::invalid_argument);
}

TEST_CASE("lps: odometry composed with the start pose, artifacts in the robot frame, sonar clearances") {
  const auto params = *pioneer::find_robot_params("pion1m");
  Lps lps(office(), robot::body_of(params), geometry::Pose{15000, 8000, std::numbers::pi});  // RobotHome, facing west
  auto state = state_with(params, {{3, 900}, {0, 700}});
  state.x_mm = 1000;  // one metre forward by odometry
  lps.update(robot::state_of(state));
  CHECK(lps.pose().x_mm == doctest::Approx(14000));
  CHECK(lps.pose().y_mm == doctest::Approx(8000));
  const Local door4 = lps.to_robot({12450, 7000});  // ahead and to the left (south)
  CHECK(door4.x == doctest::Approx(1550));
  CHECK(door4.y == doctest::Approx(1000));
  CHECK(lps.to_map(door4).x == doctest::Approx(12450));
  CHECK(lps.clearance(-deg_to_rad(20), deg_to_rad(20)) == doctest::Approx(900 + 130));  // sonar 3 sits 130 mm ahead
  CHECK(lps.clearance(deg_to_rad(80), deg_to_rad(100)) == doctest::Approx(std::hypot(100, 100 + 700)));
  const auto* left = lps.sonar_toward(deg_to_rad(88), deg_to_rad(12));
  REQUIRE(left);
  CHECK(left->heading_rad == doctest::Approx(deg_to_rad(90)));
  CHECK(lps.sonar_toward(deg_to_rad(60), deg_to_rad(12)) == nullptr);
}

TEST_CASE("fuzzy blender: fast and straight to a far goal, turn on the spot for one behind, stop when nothing is asked") {
  Bench bench;
  auto ahead = bench.drive_to({14000, 8000});
  CHECK(ahead.vel_mm_s > 280);
  CHECK(std::abs(ahead.rot_vel_rad_s) < deg_to_rad(1));
  auto left = bench.drive_to({10000, 10000});  // 90 degrees to the left
  CHECK(left.rot_vel_rad_s > deg_to_rad(30));
  CHECK(std::abs(left.vel_mm_s) < 20);
  auto behind_right = bench.drive_to({8000, 7000});
  CHECK(behind_right.rot_vel_rad_s < -deg_to_rad(30));
  auto slight_right = bench.drive_to({12000, 7700});
  CHECK(slight_right.rot_vel_rad_s < 0);
  CHECK(slight_right.vel_mm_s > 60);
  auto near = bench.drive_to({10400, 8000});
  CHECK(near.vel_mm_s > 60);
  CHECK(near.vel_mm_s < ahead.vel_mm_s);

  bench.blender.begin_cycle();
  CHECK(bench.blender.idle());
  const auto idle = bench.blender.evaluate(bench.lps);
  CHECK(idle.vel_mm_s == 0);
  CHECK(idle.rot_vel_rad_s == 0);
}

TEST_CASE("fuzzy blender: context-dependent blending - an obstacle ahead silences goal seeking and avoidance turns to the freer side") {
  Bench bench;
  // Front sonars (2, 3, 4) see a box 300 mm ahead; the right side (sonar 6) is close, the left open.
  auto blocked = bench.drive_to({14000, 8000}, {{2, 320}, {3, 300}, {4, 320}, {6, 400}});
  CHECK(bench.blender.last_inputs().front_mm < 450);
  CHECK(std::abs(blocked.vel_mm_s) < 20);
  CHECK(blocked.rot_vel_rad_s > deg_to_rad(20));
  // The mirror image turns the other way.
  auto mirrored = bench.drive_to({14000, 8000}, {{2, 320}, {3, 300}, {4, 320}, {0, 400}});
  CHECK(mirrored.rot_vel_rad_s < -deg_to_rad(20));
  // A wall close on the front left (sonar 1) pushes the heading right while going on.
  auto wall_left = bench.drive_to({14000, 8000}, {{1, 300}});
  CHECK(wall_left.rot_vel_rad_s < -deg_to_rad(5));
  CHECK(wall_left.vel_mm_s > 100);
  // Without the avoidance behavior's context, nothing stops the goal seeking but its own "front is not close".
  bench.see({{6, 400}});
  bench.blender.begin_cycle();
  bench.blender.want_goal({14000, 8000});
  CHECK(bench.blender.evaluate(bench.lps).rot_vel_rad_s == doctest::Approx(0).epsilon(0.01));
}

TEST_CASE("fuzzy blender: facing turns on the spot and holds still once facing") {
  Bench bench;
  bench.see();
  bench.blender.begin_cycle();
  bench.blender.want_face({10000, 6000});  // to the right
  auto turn = bench.blender.evaluate(bench.lps);
  CHECK(turn.rot_vel_rad_s < -deg_to_rad(30));
  CHECK(std::abs(turn.vel_mm_s) < 1);
  bench.blender.begin_cycle();
  bench.blender.want_face({12000, 8000});  // straight ahead
  auto hold = bench.blender.evaluate(bench.lps);
  CHECK(std::abs(hold.rot_vel_rad_s) < deg_to_rad(1));
  CHECK(std::abs(hold.vel_mm_s) < 1);
}
