// The point of it all: tino-sim in-process on kb/office.map, the real Pioneer
// link over TCP, and the generated COND_PLAN_FOR_Room12 run by the robot
// executor with the fuzzy behaviors, in each world of Door4 and Door8 (the
// thesis's Fig. 8.2); and a link that falls silent mid-mission.
#include <doctest/doctest.h>

#include <thread>

#include "mission.hpp"
#include "office_activities.hpp"
#include "pioneer/link.hpp"
#include "robot/controller.hpp"
#include "robot/pioneer_adapter.hpp"
#include "sim/sim_server.hpp"

using namespace tino;
using activity::Outcome;
using test::quiet;

namespace {

test::Mission room12(std::string name, bool door4, bool door8, test::MissionTruth truth) {
  return {.name = std::move(name),
          .activity = generated::office::COND_PLAN_FOR_Room12,
          .world = {.doors = {{"Door4", door4}, {"Door8", door8}}},
          .truth = std::move(truth)};
}

}  // namespace

TEST_CASE("mission: the link falls silent mid-mission - the run stops, says why, and leaves no behavior running") {
  const map::Map map = map::load_map(TINO_SOURCE_DIR "/kb/office.map");
  sim::ServerOptions server;
  server.port = 0;
  server.speed = 10;
  server.log = quiet("sim");
  sim::SimServer simulator(sim::Simulation(sim::World(map), *pioneer::find_robot_params("pion1m"), {}, {}), server);
  simulator.start();
  pioneer::LinkOptions link_options;
  link_options.uri = "tcp:127.0.0.1:" + std::to_string(simulator.port());
  link_options.sync_timeout = std::chrono::milliseconds(300);
  link_options.lost_timeout = std::chrono::milliseconds(400);
  link_options.log = quiet("link");
  pioneer::Link link(link_options);
  REQUIRE(link.connect_and_wait(std::chrono::seconds(5)) == pioneer::LinkStatus::connected);
  robot::Controller controller(map, robot::body_of(*link.params()), robot::home_pose(map));
  std::thread radio_silence([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // about 5 s of robot time: still in Corridor1
    simulator.set_muted(true);
  });
  const auto report = robot::run_on_link(link, controller, generated::office::COND_PLAN_FOR_Room12());
  radio_silence.join();
  CHECK(report.stopped_because.rfind("the link to the robot is lost", 0) == 0);
  CHECK(report.outcome == Outcome::stopped);
  CHECK_FALSE(controller.running());
  CHECK(controller.executor().active_behaviors() == 0);
  REQUIRE(controller.executor().trace().size() == 1);
  CHECK(controller.executor().trace()[0].outcome == Outcome::stopped);
  CHECK(report.cycles > 10);
  link.close();
  simulator.stop();
}

TEST_CASE("mission: Door4 open, Door8 closed - in through Door4") {
  test::check_mission(room12("room12-door4", true, false, {.ends_in = "Room12", .rooms_in_order = {{"Room12"}}}));
}
TEST_CASE("mission: Door4 closed, Door8 open - round the U and in through Door8") {
  test::check_mission(room12("room12-door8", false, true, {.ends_in = "Room12", .rooms_in_order = {{"Room12"}}}));
}
TEST_CASE("mission: both doors closed - the plan fails at Door8, outside Room12") {
  test::check_mission(
      room12("room12-closed", false, false, {.ends_in = "Corridor7", .rooms_in_order = std::vector<std::string>{}}));
}
