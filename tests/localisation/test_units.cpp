// The parts of the localiser on their own: the beam model, the filter, the
// wall extraction, the walls of the office map, and the LPS following a
// relocation.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "geometry/geometry.hpp"
#include "behaviors/lps.hpp"
#include "localisation/beam_model.hpp"
#include "localisation/localiser.hpp"
#include "localisation/map_walls.hpp"
#include "localisation/pose_filter.hpp"
#include "localisation/wall_extraction.hpp"
#include "patrol.hpp"
#include "pioneer/robot_params.hpp"
#include "robot/pioneer_adapter.hpp"

using namespace tino;
using namespace tino::localisation;

namespace {
using tino::geometry::deg_to_rad;
constexpr double kHalfBeam = deg_to_rad(12.5);
const map::Segment kWallNorth{{-5000, 1000}, {5000, 1000}};  // y = 1000
}  // namespace

TEST_CASE("beam model: square on, the perpendicular distance, off the normal, the edge ray's longer slant") {
  const auto square = expected_return({0, 0}, deg_to_rad(90), kHalfBeam, kWallNorth);
  REQUIRE(square);
  CHECK(square->range_mm == doctest::Approx(1000));
  CHECK(square->incidence_rad == doctest::Approx(0).epsilon(1e-9));
  // Inside the lobe the normal is still seen: the same range.
  CHECK(expected_return({0, 0}, deg_to_rad(80), kHalfBeam, kWallNorth)->range_mm == doctest::Approx(1000));
  // 30 degrees off: the edge nearest the normal is 17.5 degrees off it.
  const auto slant = expected_return({0, 0}, deg_to_rad(60), kHalfBeam, kWallNorth);
  REQUIRE(slant);
  CHECK(slant->range_mm == doctest::Approx(1000 / std::cos(deg_to_rad(17.5))));
  CHECK(slant->incidence_rad == doctest::Approx(deg_to_rad(17.5)));
  // Looking away, or at a wall that ends before the beam: nothing.
  CHECK_FALSE(expected_return({0, 0}, -deg_to_rad(90), kHalfBeam, kWallNorth));
  CHECK_FALSE(expected_return({0, 0}, deg_to_rad(90), kHalfBeam, {{2000, 1000}, {3000, 1000}}));
  // A wall whose end lies inside the beam: its end, the nearest point in the beam.
  const auto end = expected_return({0, 0}, deg_to_rad(90), kHalfBeam, {{100, 1000}, {3000, 1000}});
  REQUIRE(end);
  CHECK(end->range_mm == doctest::Approx(std::hypot(100, 1000)));
  CHECK(end->from_end_mm == doctest::Approx(0).epsilon(1e-9));
}

TEST_CASE("filter: a scale error shows as growing uncertainty, and a wall's echo corrects across it, not along it") {
  PoseFilter filter({0, 0, 0});
  for (int i = 0; i < 50; ++i) filter.predict(40, 0);  // 2 m east
  CHECK(filter.pose().x_mm == doctest::Approx(2000));
  const double sigma_along = std::sqrt(filter.covariance()(0, 0));
  CHECK(sigma_along > 100);  // 6% of 2 m, the scale's prior
  // The robot is really 200 mm further north: a left sonar reads 800 mm to y = 1000.
  const auto innovation = filter.innovation(PoseFilter::SonarReading{{0, 100}, deg_to_rad(90), 700}, kHalfBeam, 20 * 20,
                                            {{-5000, 1000}, {5000, 1000}});
  REQUIRE(innovation);
  CHECK(innovation->innovation(0) == doctest::Approx(-200));
  CHECK(innovation->jacobian(0, 1) == doctest::Approx(-1));
  CHECK(innovation->jacobian(0, 0) == doctest::Approx(0));
  filter.correct(*innovation);
  CHECK(filter.pose().y_mm > 150);
  CHECK(filter.pose().x_mm == doctest::Approx(2000).epsilon(0.001));
  CHECK(std::sqrt(filter.covariance()(1, 1)) < 25);
  CHECK(std::sqrt(filter.covariance()(0, 0)) == doctest::Approx(sigma_along).epsilon(0.01));
}

TEST_CASE("filter: a wall seen off its normal corrects the heading after a turn, and teaches the turn scale") {
  PoseFilter filter({0, 0, 0});
  for (int i = 0; i < 30; ++i) filter.predict(0, deg_to_rad(3));  // the wheels say 90 degrees; it turned 95
  CHECK(filter.pose().th_rad == doctest::Approx(deg_to_rad(90)));
  // Standing still before the wall x = -1000: a sonar 85 degrees left of the
  // axis sees it square on (its range says where the robot is, whatever the
  // heading); one 60 degrees left has it 25 degrees off its axis, 12.5 beyond
  // the lobe's edge, so its range is the edge ray's, and says how far the
  // robot turned.
  const map::Segment west{{-1000, -5000}, {-1000, 5000}};
  const double square_on = 1000, slanted = 1000 / std::cos(deg_to_rad(12.5));
  for (int i = 0; i < 20; ++i) {
    for (const auto& reading : {PoseFilter::SonarReading{{0, 0}, deg_to_rad(85), square_on},
                                PoseFilter::SonarReading{{0, 0}, deg_to_rad(60), slanted}}) {
      const auto innovation = filter.innovation(reading, kHalfBeam, 10 * 10, west);
      REQUIRE(innovation);
      filter.correct(*innovation);
    }
  }
  CHECK(filter.pose().th_rad == doctest::Approx(deg_to_rad(95)).epsilon(0.015));
  CHECK(filter.state()(4) > 1.03);  // the turn scale, towards 95/90
}

TEST_CASE("extraction: a wall seen square on is found where it is, and echoes off a slanted beam are not taken for it") {
  std::vector<EchoPoint> echoes;
  // A robot driving east along y = 0 with a left sonar: echoes from y = 1000.
  for (int i = 0; i < 15; ++i) {
    const double x = 100.0 * i;
    echoes.push_back({{x, 1000 + (i % 3 - 1) * 10.0}, {x, 100}, deg_to_rad(90)});
  }
  // A 30 degree sonar's echoes: nearer than the wall, on a parallel line.
  for (int i = 0; i < 10; ++i) {
    const double x = 100.0 * i;
    echoes.push_back({{x + 500, 740}, {x, 80}, deg_to_rad(30)});
  }
  const auto walls = extract_walls(echoes);
  REQUIRE(walls.size() == 1);
  CHECK(walls[0].line.r_mm == doctest::Approx(1000).epsilon(0.01));
  CHECK(walls[0].line.alpha_rad == doctest::Approx(deg_to_rad(90)).epsilon(0.01));
  CHECK(walls[0].points == 15);
  CHECK(walls[0].length() == doctest::Approx(1400).epsilon(0.02));
  CHECK(walls[0].var_r > 0);
}

TEST_CASE("extraction: a gap wider than a door splits a wall in two") {
  std::vector<EchoPoint> echoes;
  for (int i = 0; i < 30; ++i) {
    if (i >= 10 && i < 20) continue;  // 1 m without echoes: an open door
    const double x = 100.0 * i;
    echoes.push_back({{x, 1000}, {x, 100}, deg_to_rad(90)});
  }
  CHECK(extract_walls(echoes).size() == 2);
}

TEST_CASE("office walls: collinear walls share a line, doors are walls that may be open") {
  const WallMap walls(test::office_map());
  CHECK(walls.walls().size() == test::office_map().lines.size() + test::office_map().doors.size());
  const MapWall* west_of_door4 = nullptr;
  const MapWall* door4 = nullptr;
  for (const auto& wall : walls.walls()) {
    if (wall.segment.a == map::Point{7000, 7000} && wall.segment.b == map::Point{12000, 7000}) west_of_door4 = &wall;
    if (wall.segment.a == map::Point{12000, 7000} && wall.segment.b == map::Point{12900, 7000}) door4 = &wall;
  }
  REQUIRE(west_of_door4);
  REQUIRE(door4);
  CHECK(door4->door);
  CHECK_FALSE(west_of_door4->door);
  CHECK(door4->line_id == west_of_door4->line_id);
  CHECK(west_of_door4->line.r_mm == doctest::Approx(7000));
  CHECK(walls.near({12450, 8000}, 1100).size() >= 3);
}

TEST_CASE("LPS: relocating moves the pose and the kept echoes with it, and odometry goes on from there") {
  const auto params = *pioneer::find_robot_params("pion1m");
  behaviors::Lps lps(test::office_map(), robot::body_of(params), {15000, 8000, std::numbers::pi});
  pioneer::RobotState state;
  state.sip_count = 1;
  state.sonars.resize(params.sonars.size());
  for (std::size_t i = 0; i < params.sonars.size(); ++i) {
    state.sonars[i].pose = params.sonars[i];
    state.sonars[i].range_mm = 1000;
    state.sonars[i].updated_at_sip = 1;
  }
  lps.update(robot::state_of(state));
  REQUIRE(!lps.obstacle_points().empty());
  const behaviors::Local seen = lps.to_robot(lps.obstacle_points().front().where);
  lps.relocate({14900, 8100, std::numbers::pi - 0.1});
  CHECK(lps.pose().x_mm == doctest::Approx(14900));
  const behaviors::Local still = lps.to_robot(lps.obstacle_points().front().where);
  CHECK(still.x == doctest::Approx(seen.x));
  CHECK(still.y == doctest::Approx(seen.y));
  // 100 mm more on the odometry (its x axis is the start heading): along the new heading.
  state.sip_count = 2;
  state.x_mm = 100;
  lps.update(robot::state_of(state));
  CHECK(lps.pose().x_mm == doctest::Approx(14900 + 100 * std::cos(std::numbers::pi - 0.1)));
  CHECK(lps.pose().y_mm == doctest::Approx(8100 + 100 * std::sin(std::numbers::pi - 0.1)));
}

TEST_CASE("localiser: switched off, it hands back the LPS's pose and keeps no estimate") {
  LocaliserOptions options;
  options.enabled = false;
  Localiser localiser(test::office_map(), options);
  const auto params = *pioneer::find_robot_params("pion1m");
  behaviors::Lps lps(test::office_map(), robot::body_of(params), {15000, 8000, std::numbers::pi});
  pioneer::RobotState state;
  state.sip_count = 1;
  state.x_mm = 50;
  lps.update(robot::state_of(state));
  const auto pose = localiser.update(lps);
  CHECK(pose.x_mm == doctest::Approx(lps.pose().x_mm));
  CHECK_FALSE(localiser.filter());
  localiser.set_enabled(true);
  localiser.update(lps);
  CHECK(localiser.filter());
}
