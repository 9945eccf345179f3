#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
// DetectLight, PickUp and PutDown on the simulator in lock-step (no sockets):
// each checked against the simulator's truth (the light's state, the room
// the package lies in), alone and in the thesis's mail and surveillance
// plans as tinoc generated them.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "activity/activity.hpp"
#include "behaviors/standard_vocabulary.hpp"
#include "geometry/geometry.hpp"
#include "mail_activities.hpp"
#include "mission/lockstep.hpp"
#include "surveillance_activities.hpp"
#include "robot/pioneer_adapter.hpp"
#include "support/office_map.hpp"

using namespace tino;
using activity::Outcome;

namespace {

using tino::geometry::deg_to_rad;

using test::office_map;

struct Run {
  Outcome outcome = Outcome::stopped;
  std::vector<std::string> ended;
  std::uint64_t cycles = 0;
  double turned_rad = 0;  // the truth's heading change, summed
  double mean_cycle_us = 0, max_cycle_us = 0;
};

Run run(sim::Simulation& simulation, activity::Activity activity, std::uint64_t max_cycles = 3000) {
  test::LockStep lockstep(simulation);
  Run result;
  executor::ExecutorHooks hooks;
  hooks.ended = [&](const activity::TraceEntry& entry, const std::string& why) {
    result.ended.push_back(fmt::format("{}{}", describe(entry), why.empty() ? "" : " - " + why));
  };
  const auto start = simulation.truth().pose;
  robot::Controller controller(office_map(), robot::body_of(simulation.params()), start, hooks);
  controller.start(std::move(activity));
  // LockStep::run's loop, timing the controller's own work per cycle.
  double busy_us = 0;
  while (controller.running() && result.cycles < max_cycles) {
    const auto& state = lockstep.advance();
    const auto t0 = std::chrono::steady_clock::now();
    const auto motion = controller.cycle(state);
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    busy_us += us;
    result.max_cycle_us = std::max(result.max_cycle_us, us);
    lockstep.command(motion);
    for (const auto gripper : controller.take_gripper_commands())
      simulation.command({static_cast<std::uint8_t>(pioneer::Command::gripper), static_cast<int>(robot::to_pioneer(gripper)), {}});
    ++result.cycles;
  }
  lockstep.command({});
  result.mean_cycle_us = result.cycles ? busy_us / static_cast<double>(result.cycles) : 0;
  result.outcome = controller.executor().outcome();
  const auto& samples = simulation.recorder().samples();
  for (std::size_t i = 1; i < samples.size(); ++i)
    result.turned_rad += std::abs(std::remainder(samples[i].truth.th_rad - samples[i - 1].truth.th_rad, 2 * std::numbers::pi));
  for (const auto& line : result.ended) MESSAGE(line);
  MESSAGE(fmt::format("{} cycles, controller {:.0f} us mean / {:.0f} us max per cycle", result.cycles,
                      result.mean_cycle_us, result.max_cycle_us));
  return result;
}

// The behaviors as named values: g++ 12 cannot initialise a braced
// temporary with a string literal inside a co_await ("array used as initializer").
activity::Activity detect_light(activity::Behavior detect, bool& on) { on = co_await activity::sense(detect, "LightOn"); }

activity::Activity detect_light(const std::string& room, bool& on) {
  return detect_light(activity::Behavior{"DetectLight", {room}}, on);
}

activity::Activity gripper(std::vector<std::string> names) {
  for (const auto& name : names) {
    const activity::Behavior behavior{name, {}};
    co_await activity::start(behavior).or_fail();
  }
}

sim::Simulation simulation_at(geometry::Pose start, sim::Scenario scenario = {}) {
  return test::office_simulation(office_map(), std::move(scenario), "pion1m", 7, start);
}

}  // namespace

TEST_CASE("DetectLight turns on the spot until its photocell sees the lit lamp") {
  sim::Scenario scenario;
  scenario.lights = {{"Room12", true}};
  auto simulation = simulation_at({11000, 4500, deg_to_rad(180)}, scenario);  // the lamp behind the robot
  bool on = false;
  const auto r = run(simulation, detect_light("Room12", on));
  CHECK(r.outcome == Outcome::succeeded);
  CHECK(on == simulation.world().light_on("Room12"));
  CHECK(r.turned_rad > deg_to_rad(60));   // it had to turn to face the lamp
  CHECK(r.turned_rad < deg_to_rad(300));  // and stopped once it saw it
  CHECK(r.cycles < 150);
}

TEST_CASE("DetectLight in a dark room turns a full revolution and senses the light off") {
  auto simulation = simulation_at({11000, 4500, deg_to_rad(180)});
  bool on = true;
  const auto r = run(simulation, detect_light("Room12", on));
  CHECK(r.outcome == Outcome::succeeded);
  CHECK_FALSE(on);
  CHECK_FALSE(simulation.world().light_on("Room12"));
  CHECK(r.turned_rad >= 2 * std::numbers::pi - 0.2);
  // Another room's light does not light this one.
  sim::Scenario other;
  other.lights = {{"Room13", true}};
  auto second = simulation_at({11000, 4500, 0}, other);
  run(second, detect_light("Room12", on));
  CHECK_FALSE(on);
}

TEST_CASE("DetectLight outside its room fails with the reason") {
  auto simulation = simulation_at({12450, 8000, 0});  // Corridor1
  bool on = false;
  const auto r = run(simulation, detect_light("Room12", on));
  CHECK(r.outcome == Outcome::failed);
  REQUIRE_FALSE(r.ended.empty());
  CHECK(r.ended.back().find("the robot is not in Room12") != std::string::npos);
}

TEST_CASE("PickUp takes the package of the robot's room and PutDown leaves it where the robot stands") {
  auto simulation = simulation_at({9250, 11000, deg_to_rad(90)});  // Room10, with Package1
  auto r = run(simulation, gripper({"PickUp"}));
  CHECK(r.outcome == Outcome::succeeded);
  CHECK(simulation.world().package_place("Package1") == "held");
  CHECK(r.cycles < 80);
  simulation.set_true_pose({13750, 11000, 90});  // carried into Room11
  r = run(simulation, gripper({"PutDown"}));
  CHECK(r.outcome == Outcome::succeeded);
  CHECK(simulation.world().package_place("Package1") == "Room11");
  CHECK_FALSE(simulation.gripper().held());
}

TEST_CASE("PickUp where there is no package and PutDown with an empty gripper fail with the reason") {
  auto simulation = simulation_at({12500, 4500, 0});  // Room12: no package
  auto r = run(simulation, gripper({"PickUp"}));
  CHECK(r.outcome == Outcome::failed);
  CHECK(r.ended.back().find("no package within reach") != std::string::npos);
  r = run(simulation, gripper({"PutDown"}));
  CHECK(r.outcome == Outcome::failed);
  CHECK(r.ended.back().find("holds nothing") != std::string::npos);
  CHECK(simulation.world().package_place("Package1") == "Room10");
}

TEST_CASE("the mail plan of kb/mail.kb carries Package1 from Room10 to Room12") {
  sim::Scenario scenario;
  scenario.doors = {{"Door2", true}, {"Door4", true}};
  auto simulation = test::office_simulation(office_map(), scenario);
  const auto r = run(simulation, generated::mail::COND_PLAN_FOR_PkgRoom12(), 4000);
  CHECK(r.outcome == Outcome::succeeded);
  CHECK(simulation.world().package_place("Package1") == "Room12");
}

TEST_CASE("the surveillance plan for LightRoom10Off: back in Corridor1 when dark, failed as predicted when lit") {
  for (const bool lit : {false, true}) {
    CAPTURE(lit);
    sim::Scenario scenario;
    scenario.lights = {{"Room10", lit}};
    auto simulation = test::office_simulation(office_map(), scenario);
    const auto r = run(simulation, generated::surveillance::COND_PLAN_FOR_LightRoom10Off(), 4000);
    CHECK(r.outcome == (lit ? Outcome::failed : Outcome::succeeded));
    const auto& pose = simulation.truth().pose;
    CHECK(office_map().place_at({pose.x_mm, pose.y_mm}) == (lit ? "Room10" : "Corridor1"));
  }
}

TEST_CASE("the standard vocabulary makes DetectLight of a room and PickUp/PutDown of nothing, and refuses the rest with a reason") {
  behaviors::Lps lps(office_map(), robot::body_of(*pioneer::find_robot_params("pion1m")), {12500, 4500, 0});
  behaviors::FuzzyBlender blender;
  behaviors::VocabularyCatalogue catalogue(behaviors::standard_vocabulary(), lps, blender);
  const auto request = [](std::string name, std::vector<std::string> artifacts, bool sensing) {
    activity::BehaviorRequest r;
    r.behavior = {std::move(name), std::move(artifacts)};
    if (sensing) r.proposition = "P";
    return r;
  };
  CHECK(catalogue.make(request("DetectLight", {"Room12"}, true)));
  CHECK(catalogue.make(request("PickUp", {}, false)));
  CHECK(catalogue.make(request("PutDown", {}, false)));
  CHECK_THROWS_WITH(catalogue.make(request("DetectLight", {"Door4"}, true)),
                    "DetectLight(Door4): `Door4` is a door in the map, but `room` takes a room");
  CHECK_THROWS_WITH(catalogue.make(request("PickUp", {"Room10"}, false)), doctest::Contains("takes 0 artifacts"));
  CHECK_THROWS_WITH(catalogue.make(request("PutDown", {}, true)), doctest::Contains("senses nothing"));
}
