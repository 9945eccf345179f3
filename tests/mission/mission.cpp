#include "geometry/geometry.hpp"
#include "mission.hpp"

#include <doctest/doctest.h>

#include <cstdlib>
#include <fstream>
#include <string_view>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "behaviors/perception_thread.hpp"
#include "pioneer/link.hpp"
#include "robot/controller.hpp"
#include "robot/pioneer_adapter.hpp"
#include "sim/camera_stream.hpp"
#include "sim/sim_server.hpp"
#include "stereo/stream_frame_source.hpp"
#include "support/mission_speed.hpp"

namespace tino::test {

namespace {

sim::Scenario scenario_of(const MissionWorld& world) {
  sim::Scenario scenario;
  for (const auto& [door, open] : world.doors) scenario.doors.push_back({door, open});
  for (const auto& [room, on] : world.lights) scenario.lights.push_back({room, on});
  scenario.packages = world.packages;
  return scenario;
}

// The simulator's value of a thesis KB's proposition: Open<Door> for a door
// of the map, <Light>On and <Light>Off for a light of the map (LightRoom10On).
std::optional<bool> truth_of(const sim::World& world, std::string_view proposition) {
  const map::Map& map = world.map();
  if (proposition.starts_with("Open") && map.find_door(proposition.substr(4))) return world.door_open(proposition.substr(4));
  for (const auto& light : map.lights) {
    if (proposition == light.name + "On") return world.light_on(light.room);
    if (proposition == light.name + "Off") return !world.light_on(light.room);
  }
  return std::nullopt;
}

geometry::Pose start_of(const Mission& mission, const map::Map& map) {
  if (mission.start) return *mission.start;
  const geometry::Pose home = robot::home_pose(map);
  return {home.x_mm, home.y_mm, home.th_rad};
}

bool well_inside(const map::Room& room, const geometry::Pose& pose) {
  constexpr double clear_mm = 300;
  return pose.x_mm > room.min.x + clear_mm && pose.x_mm < room.max.x - clear_mm && pose.y_mm > room.min.y + clear_mm &&
         pose.y_mm < room.max.y - clear_mm;
}

// What the simulator knows at the end of a run, read on its own thread.
void read_truth(const sim::Simulation& simulation, MissionRun& run) {
  const sim::World& world = simulation.world();
  const map::Map& map = world.map();
  for (const auto& entry : run.trace)
    if (entry.proposition) run.truth[*entry.proposition] = truth_of(world, *entry.proposition);
  for (const auto& [package, where] : world.packages()) run.packages[package] = world.package_place(package);
  for (const auto& sample : simulation.recorder().samples()) {
    run.stalled = run.stalled || sample.stall;
    const std::string place = map.place_at({sample.truth.x_mm, sample.truth.y_mm});
    if (map.find_room(place) && (run.rooms_in_order.empty() || run.rooms_in_order.back() != place))
      run.rooms_in_order.push_back(place);
  }
  run.end = simulation.truth().pose;
  run.ends_in = map.place_at({run.end.x_mm, run.end.y_mm});
  const map::Room* room = map.find_room(run.ends_in);
  run.well_inside = room && well_inside(*room, run.end);
}

}  // namespace

pioneer::LogSink quiet(std::string prefix) {
  if (!std::getenv("TINO_TEST_LOG")) return [](std::string_view) {};
  return pioneer::stderr_log_sink(std::move(prefix));
}

activity::RunResult predict(const Mission& mission) {
  sim::World world(map::load_map(mission.map_path));
  sim::apply_initial(scenario_of(mission.world), world);
  activity::Script script;
  for (const auto& door : world.map().doors) script.world["Open" + door.name] = world.door_open(door.name);
  for (const auto& light : world.map().lights) script.world[light.name + "On"] = world.light_on(light.room);
  for (const auto& light : world.map().lights) script.world[light.name + "Off"] = !world.light_on(light.room);
  activity::ScriptedExecutor scripted(script);
  return scripted.run(mission.activity());
}

MissionRun fly(const Mission& mission) {
  const map::Map map = map::load_map(mission.map_path);
  const geometry::Pose start = start_of(mission, map);
  sim::SimulationOptions options;
  options.seed = mission.seed;
  options.start = start;
  sim::ServerOptions server;
  server.port = 0;
  const double speed = test::mission_speed(mission.speed);
  server.speed = speed;
  server.log = quiet("sim");
  const sim::StereoHeadGeometry head{};
  std::optional<sim::CameraStream> camera;
  if (mission.camera) {
    sim::CameraStreamOptions camera_options;
    camera_options.port = 0;
    camera_options.log = quiet("camera");
    camera.emplace(head, camera_options);
    camera->start();
    server.on_cycle = [&camera](const sim::Simulation& s) { camera->on_cycle(s); };
  }
  sim::SimServer simulator(
      sim::Simulation(sim::World(map), *pioneer::find_robot_params("pion1m"), scenario_of(mission.world), options),
      server);
  simulator.start();

  pioneer::LinkOptions link_options;
  link_options.uri = "tcp:127.0.0.1:" + std::to_string(simulator.port());
  link_options.sync_timeout = std::chrono::milliseconds(300);
  link_options.log = quiet("link");
  pioneer::Link link(link_options);
  REQUIRE(link.connect_and_wait(std::chrono::seconds(5)) == pioneer::LinkStatus::connected);
  REQUIRE(link.params());

  robot::Controller controller(map, robot::body_of(*link.params()), start);
  std::optional<behaviors::PerceptionThread> perception;
  std::vector<sim::RangeLineDrawing> drawn;
  MissionRun run;
  if (camera) {
    stereo::StreamSourceOptions source;
    source.port = camera->port();
    source.expected_width = head.width;
    source.expected_height = head.height;
    source.newest_only = true;
    perception.emplace(std::make_unique<stereo::StreamFrameSource>(source), sim::true_calibration(head));
    controller.attach_stereo(&*perception);
    // Every second of robot time, the line the cycle took up, as the robot placed it.
    controller.on_localised = [&](const behaviors::Lps& lps) {
      if (perception->scan_cycle() != lps.cycle()) return;
      ++run.range_lines;
      if (lps.cycle() % 10 != 0) return;
      sim::RangeLineDrawing line{lps.pose().point(), {}};
      for (const behaviors::Local& point : perception->range_points()) line.points.push_back(lps.to_map(point));
      drawn.push_back(std::move(line));
    };
  }
  robot::RunLimits limits;
  limits.max_cycles = geometry::seconds_to_cycles(mission.max_robot_s);
  // Three times what the robot time needs at this speed, and never less than a minute (ASan, a loaded machine).
  limits.max_wall = std::chrono::seconds(60 + static_cast<int>(3 * mission.max_robot_s / speed));
  const double robot_began_s = simulator.snapshot().time_s;
  const auto began = std::chrono::steady_clock::now();
  run.report = robot::run_on_link(link, controller, mission.activity(), limits);
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  run.robot_s = simulator.snapshot().time_s - robot_began_s;
  run.trace = controller.executor().trace();
  link.close();
  std::string svg;
  simulator.with_simulation([&](sim::Simulation& s) {
    read_truth(s, run);
    svg = sim::render_svg(s.world(), s.recorder(), s.params().radius_mm, drawn);
  });
  simulator.stop();
  if (camera) camera->stop();  // the perception thread's read ends with the stream
  perception.reset();
  std::ofstream(fmt::format("{}/tests/mission/{}.svg", TINO_BINARY_DIR, mission.name)) << svg;
  return run;
}

MissionRun check_mission(const Mission& mission) {
  for (const auto& [door, open] : mission.world.doors) MESSAGE(fmt::format("{} {}", door, open ? "open" : "closed"));
  for (const auto& [room, on] : mission.world.lights) MESSAGE(fmt::format("light in {} {}", room, on ? "on" : "off"));
  const activity::RunResult expected = predict(mission);
  const MissionRun run = fly(mission);
  for (const auto& entry : run.trace) MESSAGE(fmt::format("{} cycles {}-{}", describe(entry), entry.started, entry.ended));

  CHECK(run.report.stopped_because == "");
  CHECK(run.report.outcome == expected.outcome);
  std::vector<std::string> started;
  for (const auto& entry : run.trace) started.push_back(entry.action);
  CHECK(started == expected.started());
  for (const auto& entry : run.trace) {
    if (!entry.proposition) continue;
    CAPTURE(entry.action);
    CHECK(entry.outcome == activity::Outcome::succeeded);
    CHECK(run.truth.at(*entry.proposition) == std::optional<bool>(entry.sensed));
  }
  CHECK(run.ends_in == mission.truth.ends_in);
  if (map::load_map(mission.map_path).find_room(mission.truth.ends_in)) CHECK(run.well_inside);
  if (mission.truth.rooms_in_order) CHECK(run.rooms_in_order == *mission.truth.rooms_in_order);
  for (const auto& [package, place] : mission.truth.packages) {
    const auto lies = run.packages.find(package);
    CHECK((lies == run.packages.end() ? "not in the simulator" : lies->second) == place);
  }
  CHECK_FALSE(run.stalled);
  CHECK(run.report.sips >= run.report.cycles);
  CHECK(run.robot_s > run.wall_s);  // faster than real time, even under ASan

  MESSAGE(fmt::format("{}: {} cycles, {:.1f} s robot time, {:.1f} s wall ({:.1f}x), controller {:.0f} us mean / {:.0f} us "
                      "max per cycle; ends at ({:.0f}, {:.0f}) in {}; rooms {}; {}.svg",
                      to_string(run.report.outcome), run.report.cycles, run.robot_s, run.wall_s,
                      run.robot_s / run.wall_s, run.report.mean_cycle_us, run.report.max_cycle_us, run.end.x_mm,
                      run.end.y_mm, run.ends_in, fmt::join(run.rooms_in_order, ", "), mission.name));
  return run;
}

}  // namespace tino::test
