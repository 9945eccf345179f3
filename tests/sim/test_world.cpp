// World geometry, kinematics, sonar, doors and obstacles, without any wire.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "geometry/geometry.hpp"
#include "map/map.hpp"
#include "sim/simulation.hpp"

using namespace tino;
using namespace tino::sim;

namespace {
using tino::geometry::deg_to_rad;

World office() { return World(map::load_map(TINO_SOURCE_DIR "/kb/office.map")); }

pioneer::DecodedCommand cmd(pioneer::Command c, int arg) { return {static_cast<std::uint8_t>(c), arg, {}}; }

SimulationOptions starting_at(geometry::Pose pose) {
  SimulationOptions o;
  o.start = pose;
  return o;
}

void run(Simulation& s, double seconds) {
  for (int i = 0; i < std::lround(seconds / geometry::kCycleS); ++i) s.advance_cycle();
}
}  // namespace

TEST_CASE("ray casting meets the nearest wall with its incidence") {
  const auto w = office();
  // From the middle of Room12 toward its east wall (x = 15000).
  const auto hit = w.cast_ray({12500, 4500}, 0, 5000);
  REQUIRE(hit);
  CHECK(hit->distance_mm == doctest::Approx(2500));
  CHECK(hit->incidence_rad == doctest::Approx(0).epsilon(1e-9));
  const auto slanted = w.cast_ray({12500, 4500}, deg_to_rad(30), 5000);
  REQUIRE(slanted);
  CHECK(slanted->distance_mm == doctest::Approx(2500 / std::cos(deg_to_rad(30))));
  CHECK(slanted->incidence_rad == doctest::Approx(deg_to_rad(30)));
  CHECK_FALSE(w.cast_ray({12500, 4500}, 0, 1000));  // out of range
  CHECK(w.clearance({11000, 2500}) == doctest::Approx(500));
  CHECK(w.clearance({12450, 2500}) == doctest::Approx(std::hypot(450, 500)));  // Door8's gap
}

TEST_CASE("sonar facing a wall reads its distance within the noise") {
  const auto params = *pioneer::find_robot_params("pion1m");
  const auto w = office();
  SonarOptions options;  // default noise: 10 mm + 1%
  SonarModel sonar(params, options, 11);
  // Sonar 3 of a Pioneer 1 looks straight ahead from 130 mm in front of the centre.
  for (double d : {300.0, 1000.0, 2000.0, 3000.0}) {
    CAPTURE(d);
    const geometry::Pose robot{15000 - 130 - d, 4500, 0};
    double sum = 0;
    const int n = 40;
    for (int i = 0; i < n; ++i) {
      const double r = sonar.read(w, robot)[3];
      const double sigma = options.noise_sigma_mm + options.noise_sigma_fraction * d;
      CHECK(std::abs(r - d) < 5 * sigma);
      sum += r;
    }
    CHECK(std::abs(sum / n - d) < 3 * (options.noise_sigma_mm + options.noise_sigma_fraction * d) / std::sqrt(n) + 1);
  }
}

TEST_CASE("sonar misses a wall at steep incidence (specular reflection), and a seed repeats a run") {
  const auto params = *pioneer::find_robot_params("pion1m");
  const auto w = office();
  const auto readings = [&](double incidence_deg, std::uint64_t seed) {
    SonarModel sonar(params, {}, seed);
    const geometry::Pose robot{8000, 8000, deg_to_rad(90 - incidence_deg)};
    std::vector<double> out;
    for (int i = 0; i < 50; ++i) out.push_back(sonar.read(w, robot)[3]);
    return out;
  };
  const auto misses = [&](double incidence_deg, std::uint64_t seed) {
    SonarModel sonar(params, {}, seed);
    // In Corridor1, 1 m below its north wall, looking at it `incidence_deg` off its normal.
    const geometry::Pose robot{8000, 8000, deg_to_rad(90 - incidence_deg)};
    int n = 0;
    for (int i = 0; i < 200; ++i) n += sonar.read(w, robot)[3] >= params.max_sonar_range_mm;
    return n;
  };
  CHECK(misses(0, 1) == 0);
  CHECK(misses(70, 1) > 100);   // most pings are lost
  CHECK(misses(70, 1) < 200);   // but not all: some energy returns
  CHECK(misses(70, 1) == misses(70, 1));
  CHECK(readings(70, 1) == readings(70, 1));
  CHECK(readings(70, 1) != readings(70, 2));
}

TEST_CASE("kinematics: acceleration limits, rotation, MOVE and HEAD") {
  Simulation s(office(), *pioneer::find_robot_params("pion1m"), {}, starting_at(geometry::Pose{11000, 4500, 0}));
  s.command(cmd(pioneer::Command::vel, 300));
  s.advance_cycle();
  // 300 mm/s^2 by default: 30 mm/s after 0.1 s.
  CHECK(s.truth().vel_mm_s == doctest::Approx(30));
  run(s, 2);
  CHECK(s.truth().vel_mm_s == doctest::Approx(300));
  s.command(cmd(pioneer::Command::vel, 0));
  run(s, 1.5);
  CHECK(s.truth().vel_mm_s == 0);
  const double x = s.truth().pose.x_mm;
  CHECK(x > 11000 + 2 * 300 - 300);

  s.command(cmd(pioneer::Command::head, 90));
  run(s, 3);
  CHECK(s.odometry().th_rad == doctest::Approx(deg_to_rad(90)).epsilon(0.01));
  s.command(cmd(pioneer::Command::move, -500));
  run(s, 5);
  CHECK(s.truth().pose.y_mm == doctest::Approx(4500 - 500).epsilon(0.01));
  CHECK(s.truth().vel_mm_s == doctest::Approx(0).epsilon(0.01));

  s.command(cmd(pioneer::Command::setv, 100));
  s.command(cmd(pioneer::Command::vel, 400));
  run(s, 2);
  CHECK(s.truth().vel_mm_s == doctest::Approx(100));
}

TEST_CASE("collisions: no passing through walls, stall flags in the SIP") {
  Simulation s(office(), *pioneer::find_robot_params("p3dx-sh"), {}, starting_at(geometry::Pose{14000, 4500, 0}));
  s.command(cmd(pioneer::Command::vel, 400));
  run(s, 6);
  // Stopped by the east wall of Room12 at one body radius (ARIA's RobotRadius, 250 mm).
  const double radius = s.params().radius_mm;
  CHECK(radius == 250);
  CHECK(s.truth().pose.x_mm <= 15000 - radius + 1);
  CHECK(s.truth().pose.x_mm > 15000 - radius - 20);
  auto sip = s.sip();
  CHECK(pioneer::left_stall(sip.stall_bumpers));
  CHECK(pioneer::right_stall(sip.stall_bumpers));
  CHECK(pioneer::front_bumpers(sip.stall_bumpers) != 0);
  CHECK(pioneer::rear_bumpers(sip.stall_bumpers) == 0);
  // Backing off works and clears the stall.
  s.command(cmd(pioneer::Command::vel, -200));
  run(s, 1);
  sip = s.sip();
  CHECK_FALSE(pioneer::left_stall(sip.stall_bumpers));
  CHECK(s.truth().pose.x_mm < 15000 - 300);
}

TEST_CASE("doors: closed is a wall across the gap, and doors change at a given time") {
  Scenario scenario;
  scenario.doors = {{"Door4", false}};
  scenario.door_changes = {{3.0, {"Door4", true}}};
  // Below Door4 in Room12, facing north through the gap toward Corridor1.
  Simulation s(office(), *pioneer::find_robot_params("pion1m"), scenario, starting_at(geometry::Pose{12450, 6300, deg_to_rad(90)}));
  CHECK_FALSE(s.world().door_open("Door4"));
  s.command(cmd(pioneer::Command::vel, 300));
  run(s, 2.5);
  CHECK(s.truth().pose.y_mm < 7000 - s.params().radius_mm + 1);  // blocked by the closed door
  CHECK(s.truth().left_stall);
  run(s, 3.5);                                  // the door opens at 3 s
  CHECK(s.world().door_open("Door4"));
  CHECK(s.truth().pose.y_mm > 7400);            // through it, into Corridor1
  CHECK(s.world().map().place_at({s.truth().pose.x_mm, s.truth().pose.y_mm}) == "Corridor1");
  REQUIRE(s.recorder().door_changes().size() == 1);
  CHECK(s.recorder().door_changes()[0].at_s == doctest::Approx(3.0));

  Scenario bad;
  bad.doors = {{"Door99", false}};
  CHECK_THROWS_AS(Simulation(office(), *pioneer::find_robot_params("pion1m"), bad, {}), std::invalid_argument);
}

TEST_CASE("obstacles the map does not know block the robot and echo") {
  Scenario scenario;
  std::string error;
  const auto box = parse_obstacle("13000,4000,13400,5000", error);
  REQUIRE(box);
  scenario.obstacles = {*box};
  Simulation s(office(), *pioneer::find_robot_params("pion1m"), scenario, starting_at(geometry::Pose{11000, 4500, 0}));
  s.command(cmd(pioneer::Command::vel, 300));
  run(s, 10);
  CHECK(s.truth().pose.x_mm == doctest::Approx(13000 - 230).epsilon(0.002));
  const auto sip = s.sip();
  REQUIRE(sip.sonars.size() == 7);
  const double front = sip.sonars[3].range * s.params().range_conv_mm;
  CHECK(front == doctest::Approx(230 - 130).epsilon(0.3));
  CHECK_FALSE(parse_obstacle("1,2,3", error));
  CHECK_FALSE(parse_obstacle("1,1,1,5", error));
  CHECK(parse_door_change("12.5:Door2=closed", error)->at_s == 12.5);
  CHECK_FALSE(parse_door_change("Door2=closed", error));
  CHECK_FALSE(parse_door_setting("Door2=ajar", error));
}

TEST_CASE("SIP encoding uses the announced subclass's units") {
  Simulation p1(office(), *pioneer::find_robot_params("pion1m"), {}, starting_at(geometry::Pose{11000, 4500, 0}));
  Simulation p3(office(), *pioneer::find_robot_params("p3dx-sh"), {}, starting_at(geometry::Pose{11000, 4500, 0}));
  for (auto* s : {&p1, &p3}) {
    s->command(cmd(pioneer::Command::vel, 200));
    s->command(cmd(pioneer::Command::rvel, 10));
    run(*s, 3);
  }
  const auto a = p1.sip(), b = p3.sip();
  const auto odo1 = p1.odometry(), odo3 = p3.odometry();
  CHECK(a.x == static_cast<std::uint16_t>(std::lround(odo1.x_mm / 0.05066) & 0xFFFF));
  CHECK(b.x == static_cast<std::uint16_t>(std::lround(odo3.x_mm)));
  CHECK(a.theta == std::lround(odo1.th_rad / (2 * std::numbers::pi / 1024)));
  CHECK(b.theta == std::lround(odo3.th_rad / (2 * std::numbers::pi / 4096)));
  CHECK(a.left_vel == std::lround(p1.truth().left_mm_s / 2.5332));
  CHECK(a.id == pioneer::kSipMoving);
  CHECK(b.tail.battery_x10);      // the p3dx-sh tail, as MobileSim's successor sends it
  CHECK(a.tail.digout);           // a Pioneer 1 sends its first five bytes: gripper, analog, digital I/O
  CHECK_FALSE(a.tail.battery_x10);
  CHECK(b.sonars.size() == 16);
  p1.command(cmd(pioneer::Command::sonar, 0));
  CHECK(p1.sip().sonars.empty());
  CHECK((p1.sip().flags & pioneer::kFlagSonarArrays) == 0);
}

TEST_CASE("odometry errors: distance and turn scale errors show in the odometry, not in the truth") {
  auto options = starting_at(geometry::Pose{11000, 4500, 0});
  options.odometry_distance_error = 0.05;
  options.odometry_turn_error = -0.1;
  Simulation s(office(), *pioneer::find_robot_params("pion1m"), {}, options);
  s.command(cmd(pioneer::Command::vel, 300));
  run(s, 3);
  s.command(cmd(pioneer::Command::vel, 0));
  run(s, 1.5);
  const double travelled = s.truth().pose.x_mm - 11000;
  CHECK(travelled > 500);
  CHECK(s.odometry().x_mm == doctest::Approx(1.05 * travelled));
  s.command(cmd(pioneer::Command::rvel, 30));
  run(s, 3);
  s.command(cmd(pioneer::Command::rvel, 0));
  run(s, 1);
  CHECK(s.odometry().th_rad == doctest::Approx(0.9 * s.truth().pose.th_rad));
  // HEAD is obeyed in the odometry's frame.
  s.command(cmd(pioneer::Command::head, 0));
  run(s, 3);
  CHECK(std::abs(s.odometry().th_rad) < deg_to_rad(0.5));
  // SETO zeroes the odometry where the robot stands.
  s.command(cmd(pioneer::Command::seto, 0));
  CHECK(s.odometry().x_mm == 0);
}
