#pragma once
// A mission over the real link: tino-sim in-process (an ephemeral TCP port,
// faster than real time), the Pioneer link, the controller with the fuzzy
// behaviors, and a generated (or hand-written) activity started at a pose in
// a world of doors, lights and packages. `fly` runs it and draws its SVG (the
// thesis's Figs. 8.2 to 8.4); `check_mission` runs it and checks it against
// the plan's prediction for that world (the ScriptedExecutor's walk of it) and
// against the simulator's truth.

#include <chrono>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "activity/scripted_executor.hpp"
#include "pioneer/rate_limited_log.hpp"
#include "robot/link_runner.hpp"
#include "sim/diff_drive.hpp"
#include "sim/scenario.hpp"

namespace tino::test {

// What differs from the map at the start. Doors are open and lights as the
// map says unless named here; packages are where the map puts them.
struct MissionWorld {
  std::map<std::string, bool> doors{};   // door -> open
  std::map<std::string, bool> lights{};  // room -> on
  std::vector<sim::PackagePlacement> packages{};
};

// What the simulator must show at the end, beside what the prediction says.
struct MissionTruth {
  std::string ends_in{};  // the place the robot stands in; a room: 300 mm clear of its walls
  std::optional<std::vector<std::string>> rooms_in_order{};  // the rooms it was seen in, in order
  std::map<std::string, std::string> packages{};  // package -> its room (or "held")
};

struct Mission {
  std::string name{};  // the picture: <build>/tests/mission/<name>.svg
  std::function<activity::Activity()> activity{};
  MissionWorld world{};
  std::optional<geometry::Pose> start{};  // the map's RobotHome when not given
  MissionTruth truth{};
  std::string map_path = TINO_SOURCE_DIR "/kb/office.map";
  double speed = 20;              // simulated seconds per wall second
  double max_robot_s = 400;       // the run stops itself after this much robot time
  std::uint64_t seed = 11;        // sonar noise and specular misses, as tino-sim runs by default
  // The robot carries tino-sim's stereo head, streamed over TCP beside the
  // protocol and ranged on its own thread (behaviors/perception_thread.hpp);
  // the SVG shows its range lines.
  bool camera = false;
};

struct MissionRun {
  robot::RunReport report;
  std::vector<activity::TraceEntry> trace;
  geometry::Pose end;     // the simulator's truth
  double robot_s = 0;  // the simulator's time from the activity's start to its end
  double wall_s = 0;
  std::vector<std::string> rooms_in_order;  // from the recorder's truth, one entry per visit
  std::string ends_in;                      // the place of the end pose
  bool well_inside = false;                 // a room's: 300 mm clear of its walls
  std::map<std::string, std::optional<bool>> truth;  // each sensed proposition's value in the simulator
  std::map<std::string, std::string> packages;       // package -> where it lies
  bool stalled = false;                              // the simulator refused a step into a wall
  std::uint64_t range_lines = 0;                     // with the camera: lines the control cycle took up
};

// Silent unless TINO_TEST_LOG is set: then to stderr, each line after `prefix`.
pioneer::LogSink quiet(std::string prefix);

// The plan's walk of the mission's world: every sensing action reports the
// world's value (OpenDoorN from the doors, <Light>On from the lights).
activity::RunResult predict(const Mission& mission);

// Runs the mission over TCP and writes its SVG.
MissionRun fly(const Mission& mission);

// fly, then check: no stop reason, the outcome and the actions started are
// the prediction's, each sensed value is the simulator's, and the end is the
// mission's truth. Returns the run for checks of the case's own.
MissionRun check_mission(const Mission& mission);

}  // namespace tino::test
