// The robot built from a generated building of 100 rooms (issue 9, section
// 3): ring100-robot, made by tino_add_robot from the activities tinoc wrote
// for the KB `tinoc --from-map` wrote for the map tino_ring_map wrote, run as
// a user runs it against tino-sim on that map, in three door worlds of its
// plan; the outcome and the branch are the plan's for that world, the robot's
// final pose (the simulator's truth) in the far room or outside it. Then what
// a map of that size costs the simulator and the control cycle, in lock-step.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <fstream>
#include <sstream>

#include "activity/scripted_executor.hpp"
#include "ring100_activities.hpp"
#include "ring_lockstep.hpp"
#include "sim/sim_server.hpp"
#include "support/mission_speed.hpp"
#include "support/run_command.hpp"

using namespace tino;
using activity::Outcome;

namespace {

// The plan's task is Corridor28:Room100: seven corridor segments along the
// top row to the far room's first door, and round by the right-hand
// corridor and the bottom row to its second. (From Corridor1, 34 segments:
// test_ring_home.cpp, in lock-step.)
constexpr geometry::Pose kStart = test::kRingStart;
constexpr const char* kActivity = "COND_PLAN_FOR_Room100";
constexpr const char* kGoalRoom = "Room100";
constexpr double kSpeed = test::mission_speed(15);  // as the mission tests run: at 20 a loaded machine starves the robot program of SIPs

const map::Map& ring_map() {
  static const map::Map map = map::load_map(RING_MAP);
  return map;
}

struct DoorWorld {
  std::string svg;
  std::vector<std::string> closed;  // every other door is open
};

// The doors of the top row between the start and the far room: the robot
// passes them on its way, whether or not the plan looks at them.
std::vector<std::string> doors_passed() {
  std::vector<std::string> doors;
  for (const auto& door : ring_map().doors)
    if (door.gap.a.x > kStart.x_mm && door.name != "Door101" && std::abs(door.gap.a.y - kStart.y_mm) < 1500)
      doors.push_back(door.name);
  return doors;
}

// What the generated plan does in this world, as the scripted executor walks it.
activity::RunResult predicted(const DoorWorld& world) {
  std::map<std::string, bool> facts;
  for (const auto& door : ring_map().doors) facts["Open" + door.name] = true;
  for (const auto& door : world.closed) facts["Open" + door] = false;
  activity::ScriptedExecutor scripted({.world = facts});
  return scripted.run(*generated::ring100::activities().make(kActivity));
}

// The actions the robot program printed as started ("  12.3 s  start NAME [...]").
std::vector<std::string> started_actions(const std::string& output) {
  std::vector<std::string> names;
  std::istringstream lines(output);
  std::string line;
  while (std::getline(lines, line)) {
    const auto at = line.find(" s  start ");
    if (at == std::string::npos) continue;
    std::istringstream words(line.substr(at + 10));
    std::string name;
    words >> name;
    names.push_back(name);
  }
  return names;
}

void check_world(const DoorWorld& world) {
  for (const auto& door : world.closed) MESSAGE(door << " closed");
  sim::Scenario scenario;
  for (const auto& door : world.closed) scenario.doors.push_back({door, false});
  sim::SimulationOptions options;
  options.seed = 11;  // sonar noise and specular misses on, as tino-sim runs by default
  options.start = kStart;
  sim::ServerOptions server;
  server.port = 0;
  server.speed = kSpeed;
  server.log = [](std::string_view) {};
  sim::SimServer simulator(sim::Simulation(sim::World(ring_map()), *pioneer::find_robot_params("pion1m"), scenario, options),
                           server);
  simulator.start();

  const auto began = std::chrono::steady_clock::now();
  const auto run = test::run_command(fmt::format("{} --robot tcp:127.0.0.1:{} --start {},{},0 --activity {} --max-time 400",
                                                 RING_ROBOT, simulator.port(), kStart.x_mm, kStart.y_mm, kActivity));
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  const sim::SimSnapshot end = simulator.snapshot();
  std::string svg;
  simulator.with_simulation([&](sim::Simulation& s) { svg = sim::render_svg(s.world(), s.recorder(), s.params().radius_mm); });
  simulator.stop();
  std::ofstream(std::string(TINO_BINARY_DIR "/tests/frommap/") + world.svg) << svg;
  MESSAGE(run.output);

  const auto expected = predicted(world);
  CHECK(run.code == (expected.outcome == Outcome::succeeded ? 0 : 1));
  CHECK(started_actions(run.output) == expected.started());
  // Every door the plan sensed, sensed as the simulator has it.
  for (const auto& door : {"Door100", "Door101"}) {
    const bool closed = std::find(world.closed.begin(), world.closed.end(), door) != world.closed.end();
    const std::string line = fmt::format("end   SenseOpen{} [SenseDoor({})] Open{}=", door, door, door);
    const auto at = run.output.find(line);
    if (at != std::string::npos) CHECK(run.output.substr(at + line.size(), closed ? 5 : 4) == (closed ? "false" : "true"));
  }
  const auto& pose = end.truth.pose;
  const auto& room = *ring_map().find_room(kGoalRoom);
  if (expected.outcome == Outcome::succeeded) {
    CHECK(room.contains({pose.x_mm, pose.y_mm}));
    CHECK(pose.x_mm > room.min.x + 300);
    CHECK(pose.x_mm < room.max.x - 300);
    CHECK(pose.y_mm > room.min.y + 300);
    CHECK(pose.y_mm < room.max.y - 300);
  } else {
    CHECK_FALSE(room.contains({pose.x_mm, pose.y_mm}));
  }
  // Faster than real time, and keeping up with the speed asked for.
  CHECK(end.time_s / wall_s > kSpeed / 2);
  MESSAGE(fmt::format("{:.1f} s robot time in {:.1f} s wall (x{:.1f}); ends at ({:.0f}, {:.0f}); {}", end.time_s, wall_s,
                      end.time_s / wall_s, pose.x_mm, pose.y_mm, world.svg));
}

}  // namespace

TEST_CASE("ring100-robot: the far room's first door open - in through Door101") { check_world({"ring100-door101.svg", {}}); }

// The long way round: under the sanitizers (8x) it once lost the robot's
// place along Corridor70, before door jambs were along-corridor observations
// (test_ring_home.cpp drives the whole row within 36 mm).
TEST_CASE("ring100-robot: Door101 and every other door passed closed - round the ring and in through Door100") {
  const std::vector<std::string> passed = doors_passed();
  REQUIRE(passed.size() >= 4);
  std::vector<std::string> closed;
  for (std::size_t i = 0; i < passed.size(); i += 2) closed.push_back(passed[i]);
  closed.push_back("Door101");
  check_world({"ring100-door100.svg", closed});
}

TEST_CASE("ring100-robot: both of the far room's doors closed - the plan fails at Door100, outside the room") {
  check_world({"ring100-closed.svg", {"Door100", "Door101"}});
}
