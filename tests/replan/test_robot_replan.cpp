// tino-robot (a program made by tino_add_robot) with monitoring and
// replanning on, against an in-process tino-sim: a corridor blocked wall to
// wall with no way round stops the robot with exit code 1 and the reason in
// the KB's words.
#include <doctest/doctest.h>

#include <fmt/format.h>

#include <string>

#include "map/map.hpp"
#include "sim/sim_server.hpp"
#include "support/mission_speed.hpp"
#include "support/run_command.hpp"

using namespace tino;

TEST_CASE("tino-robot: Corridor1 blocked before Door4, no plan is left, exit 1 with the reason") {
  sim::Scenario scenario;
  scenario.obstacles = {{{13700, 7000}, {14000, 9000}}};  // wall to wall, between RobotHome and Door4
  sim::ServerOptions server;
  server.port = 0;
  server.speed = tino::test::mission_speed(20);
  server.log = [](std::string_view) {};
  sim::SimServer simulator(sim::Simulation(sim::World(map::load_map(TINO_SOURCE_DIR "/kb/office.map")),
                                           *pioneer::find_robot_params("pion1m"), scenario, {}),
                           server);
  simulator.start();
  const auto result = tino::test::run_command(fmt::format("{} -r tcp:127.0.0.1:{} -a COND_PLAN_FOR_Room12",
                                                          TINO_BINARY_DIR "/runtime/robot/tino-robot", simulator.port()));
  INFO(result.output);
  CHECK(result.code == 1);
  CHECK(result.output.find("FollowC1ToD4 failed: ") != std::string::npos);
  CHECK(result.output.find("no plan reaches Room12 from Corridor1") != std::string::npos);
  CHECK(simulator.snapshot().truth.pose.x_mm > 14000);  // it never got past the box
}
