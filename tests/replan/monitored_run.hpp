#pragma once
// A task run through the replanner in lock-step with the simulator (no
// sockets, deterministic, faster than real time), with what the tests check
// against the simulator's truth: each sensing outcome with the door's true
// state at that moment, the KA state's lines, the replans, the true end pose.

#include <fmt/format.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "geometry/geometry.hpp"
#include "../mission/lockstep.hpp"
#include "replan/replanner.hpp"
#include "robot/pioneer_adapter.hpp"
#include "support/office_map.hpp"

namespace tino::test {

struct Sensed {
  std::string proposition;
  bool value = false;
  bool truth = false;  // the simulator's door at the end of the sensing
};

struct MonitoredRun {
  activity::Outcome outcome = activity::Outcome::stopped;
  std::vector<std::string> started;  // KB actions in order
  std::vector<Sensed> sensed;
  std::vector<std::string> lines;    // what the replanner printed
  std::string stop_reason;
  int replans = 0;
  std::uint64_t cycles = 0;
  geometry::Pose truth;
  geometry::Pose localised;

  bool printed(const std::string& text) const {
    for (const auto& line : lines)
      if (line.find(text) != std::string::npos) return true;
    return false;
  }
  std::string transcript() const { return fmt::format("{}", fmt::join(lines, "\n")); }
};

struct RunSetup {
  const map::Map* map = nullptr;
  const char* knowledge = nullptr;
  std::string activity;
  sim::Scenario scenario;
  std::optional<geometry::Pose> start;  // the map's RobotHome when empty
  std::uint64_t max_cycles = 3000;
  // Called before each cycle with its number: a test may move the robot.
  std::function<void(std::uint64_t cycle, sim::Simulation&)> before_cycle;
  // Called after each cycle: a test may compare the estimate with the truth.
  std::function<void(std::uint64_t cycle, const sim::Simulation&, const robot::Controller&)> after_cycle;
};

inline MonitoredRun run_monitored(RunSetup setup) {
  sim::SimulationOptions options;
  options.seed = 7;
  options.start = setup.start;
  sim::Simulation simulation(sim::World(*setup.map), *pioneer::find_robot_params("pion1m"), std::move(setup.scenario), options);
  LockStep lockstep(simulation);
  MonitoredRun run;
  replan::Replanner replanner(setup.knowledge, *setup.map);
  replanner.print = [&](const std::string& line) { run.lines.push_back(line); };
  executor::ExecutorHooks hooks;
  hooks.ended = [&](const activity::TraceEntry& entry, const std::string& why) {
    replanner.behavior_ended(why);
    run.lines.push_back(fmt::format("{:6.1f} s  end   {}{}", geometry::cycles_to_seconds(entry.ended), describe(entry), why.empty() ? "" : ": " + why));
    if (entry.proposition && entry.outcome == activity::Outcome::succeeded) {
      const std::string door = entry.behavior.artifacts.at(0);
      run.sensed.push_back({*entry.proposition, entry.sensed, simulation.world().door_open(door)});
    }
  };
  geometry::Pose home = robot::home_pose(*setup.map);
  if (setup.start) home = {setup.start->x_mm, setup.start->y_mm, setup.start->th_rad};
  robot::Controller controller(*setup.map, robot::body_of(simulation.params()), home, hooks);
  controller.on_localised = [&](const behaviors::Lps& lps) {
    replanner.observe_pose(lps.pose().point(), controller.executor().cycle() + 1);
  };
  controller.start(replanner.run(setup.activity));
  while (controller.running() && run.cycles < setup.max_cycles) {
    if (setup.before_cycle) setup.before_cycle(run.cycles, simulation);
    lockstep.command(controller.cycle(lockstep.advance()));
    if (setup.after_cycle) setup.after_cycle(run.cycles, simulation, controller);
    ++run.cycles;
  }
  lockstep.command({});
  run.outcome = controller.executor().outcome();
  for (const auto& entry : controller.executor().trace()) run.started.push_back(entry.action);
  run.truth = simulation.truth().pose;
  run.localised = controller.lps().pose();
  run.stop_reason = replanner.stop_reason();
  run.replans = replanner.replans();
  if (controller.running()) controller.stop_all();
  return run;
}

inline bool inside(const map::Room& room, const geometry::Pose& pose, double margin) {
  return pose.x_mm > room.min.x + margin && pose.x_mm < room.max.x - margin && pose.y_mm > room.min.y + margin &&
         pose.y_mm < room.max.y - margin;
}

}  // namespace tino::test
