// The point of it all: tino-sim in-process on kb/office.map, the real Pioneer
// link over TCP, and the generated COND_PLAN_FOR_Room12 run by the robot
// executor with the fuzzy behaviors, in each world of Door4 and Door8; each
// run writes its SVG (the thesis's Figs. 8.2 to 8.4) into the build folder.
#include <doctest/doctest.h>

#include <chrono>
#include <fstream>
#include <numbers>
#include <optional>
#include <cstdlib>
#include <thread>

#include <fmt/format.h>

#include "activity/scripted_executor.hpp"
#include "office_activities.hpp"
#include "pioneer/link.hpp"
#include "robot/controller.hpp"
#include "robot/link_runner.hpp"
#include "sim/sim_server.hpp"

using namespace tino;
using activity::Outcome;

namespace {

pioneer::LogSink quiet(std::string prefix) {
  if (!std::getenv("TINO_TEST_LOG")) return [](std::string_view) {};
  return pioneer::stderr_log_sink(std::move(prefix));
}

struct MissionRun {
  robot::RunReport report;
  std::vector<activity::TraceEntry> trace;
  sim::SimSnapshot end;
  std::map<std::string, bool> doors;  // the simulator's truth at the end
};

// One mission: a generated activity started at `start` (a map pose) in a
// world of open and closed doors; `svg` names the picture of the run the
// test writes into its build folder (the thesis's Figs. 8.2 to 8.4).
struct Mission {
  std::string svg;
  activity::Activity (*activity)();
  std::map<std::string, bool> doors;
  std::optional<behaviors::Pose> start{};
  std::string goal_room;
};

// Robot time runs `speed` times faster than wall time; SIPs follow it.
MissionRun fly(const Mission& mission, double speed) {
  const map::Map map = map::load_map(TINO_SOURCE_DIR "/kb/office.map");
  sim::Scenario scenario;
  for (const auto& [door, open] : mission.doors) scenario.doors.push_back({door, open});
  sim::SimulationOptions options;
  options.seed = 11;  // sonar noise and specular misses on, as tino-sim runs by default
  const behaviors::Pose start = mission.start.value_or(robot::home_pose(map));
  options.start = sim::Pose2{start.x_mm, start.y_mm, start.th_rad};
  sim::ServerOptions server;
  server.port = 0;
  server.speed = speed;
  server.log = quiet("sim");
  sim::SimServer simulator(sim::Simulation(sim::World(map), *pioneer::find_robot_params("pion1m"), scenario, options), server);
  simulator.start();

  pioneer::LinkOptions link_options;
  link_options.uri = "tcp:127.0.0.1:" + std::to_string(simulator.port());
  link_options.sync_timeout = std::chrono::milliseconds(300);
  link_options.log = quiet("link");
  pioneer::Link link(link_options);
  REQUIRE(link.connect_and_wait(std::chrono::seconds(5)) == pioneer::LinkStatus::connected);
  REQUIRE(link.params());

  robot::Controller controller(map, *link.params(), start);
  robot::RunLimits limits;
  limits.max_cycles = 3000;  // 5 minutes of robot time; the longest branch needs about 2
  limits.max_wall = std::chrono::seconds(90);
  MissionRun run;
  run.report = robot::run_on_link(link, controller, mission.activity(), limits);
  run.trace = controller.executor().trace();
  link.close();
  run.end = simulator.snapshot();
  std::string svg;
  simulator.with_simulation([&](sim::Simulation& s) {
    for (const auto& [door, open] : mission.doors) run.doors[door] = s.world().door_open(door);
    svg = sim::render_svg(s.world(), s.recorder(), s.params().radius_mm);
  });
  simulator.stop();
  std::ofstream(std::string(TINO_BINARY_DIR "/tests/mission/") + mission.svg) << svg;
  return run;
}

std::vector<std::string> started(const std::vector<activity::TraceEntry>& trace) {
  std::vector<std::string> names;
  for (const auto& entry : trace) names.push_back(entry.action);
  return names;
}

void check_mission(const Mission& mission) {
  for (const auto& [door, open] : mission.doors) MESSAGE(fmt::format("{} {}", door, open ? "open" : "closed"));
  const auto began = std::chrono::steady_clock::now();
  const MissionRun run = fly(mission, 15);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();

  // The plan's branch for this world, as the scripted executor walks it.
  std::map<std::string, bool> world;
  for (const auto& [door, open] : mission.doors) world["Open" + door] = open;
  activity::ScriptedExecutor scripted({.world = world});
  const auto expected = scripted.run(mission.activity());

  for (const auto& entry : run.trace) MESSAGE(fmt::format("{} cycles {}-{}", describe(entry), entry.started, entry.ended));
  CHECK(run.report.stopped_because == "");
  CHECK(run.report.outcome == expected.outcome);
  CHECK(started(run.trace) == expected.started());
  for (const auto& entry : run.trace) {
    if (!entry.proposition) continue;
    CAPTURE(entry.action);
    CHECK(entry.outcome == Outcome::succeeded);
    const std::string door = entry.proposition->substr(std::string("Open").size());
    CHECK(entry.sensed == run.doors.at(door));
  }
  const auto& pose = run.end.truth.pose;
  const map::Map office = map::load_map(TINO_SOURCE_DIR "/kb/office.map");
  const auto& room = *office.find_room(mission.goal_room);
  if (expected.outcome == Outcome::succeeded) {
    CHECK(room.contains({pose.x_mm, pose.y_mm}));
    CHECK(pose.x_mm > room.min.x + 300);
    CHECK(pose.x_mm < room.max.x - 300);
    CHECK(pose.y_mm > room.min.y + 300);
    CHECK(pose.y_mm < room.max.y - 300);
  } else {
    CHECK_FALSE(room.contains({pose.x_mm, pose.y_mm}));
  }
  CHECK(run.report.sips >= run.report.cycles);
  MESSAGE(fmt::format("{}: {} cycles ({:.1f} s robot time, {} SIPs), {:.1f} s wall, controller {:.0f} us mean / {:.0f} us max "
                      "per cycle; ends at ({:.0f}, {:.0f}); {}",
                      to_string(run.report.outcome), run.report.cycles, run.end.time_s, run.report.sips, wall,
                      run.report.mean_cycle_us, run.report.max_cycle_us, pose.x_mm, pose.y_mm, mission.svg));
}

Mission room12(bool door4, bool door8, std::string svg) {
  return {std::move(svg), generated::office::COND_PLAN_FOR_Room12, {{"Door4", door4}, {"Door8", door8}}, {}, "Room12"};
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
  robot::Controller controller(map, *link.params(), robot::home_pose(map));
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

TEST_CASE("mission: Door4 open, Door8 closed - in through Door4") { check_mission(room12(true, false, "room12-door4.svg")); }
TEST_CASE("mission: Door4 closed, Door8 open - round the U and in through Door8") {
  check_mission(room12(false, true, "room12-door8.svg"));
}
TEST_CASE("mission: both doors closed - the plan fails at Door8, outside Room12") {
  check_mission(room12(false, false, "room12-closed.svg"));
}
