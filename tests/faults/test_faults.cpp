// Faults, with tino-robot run as a user runs it and the simulator's truth as
// the judge: the office mission through a proxy that corrupts or drops 1% of
// the bytes both ways; the simulator falling silent mid-run (the robot stops
// within 1 s, tino-robot exits link_lost); SIGINT to tino-robot (the motors
// stop and are disabled, the link is closed, exit interrupted).
#include <doctest/doctest.h>

#include <csignal>
#include <chrono>
#include <cmath>
#include <thread>

#include "map/map.hpp"
#include "pioneer/command.hpp"
#include "program/exit_code.hpp"
#include "sim/sim_server.hpp"
#include "support/child_process.hpp"
#include "support/fault_proxy.hpp"

using namespace tino;
using program::ExitCode;
using Clock = std::chrono::steady_clock;

namespace {

const std::string kRobot = TINO_BINARY_DIR "/runtime/robot/tino-robot";
const std::string kMap = TINO_SOURCE_DIR "/kb/office.map";

// The office with Door4 open: the plan senses it and enters Room12 by it.
std::unique_ptr<sim::SimServer> office(double speed) {
  sim::Scenario scenario;
  scenario.doors = {{"Door4", true}, {"Door8", false}};
  sim::ServerOptions server;
  server.port = 0;
  server.speed = speed;
  server.log = [](std::string_view) {};
  auto s = std::make_unique<sim::SimServer>(
      sim::Simulation(sim::World(map::load_map(kMap)), *pioneer::find_robot_params("pion1m"), scenario, {}), server);
  s->start();
  return s;
}

test::ChildProcess robot(unsigned short port, const std::string& log_name) {
  return test::ChildProcess({kRobot, "--robot", "tcp:127.0.0.1:" + std::to_string(port), "--map", kMap, "--activity",
                             "COND_PLAN_FOR_Room12"},
                            TINO_BINARY_DIR "/tests/faults/" + log_name + ".log");
}

bool in_room12(const sim::SimSnapshot& snapshot) {
  return map::load_map(kMap).find_room("Room12")->contains({snapshot.truth.pose.x_mm, snapshot.truth.pose.y_mm});
}

bool still(const sim::SimSnapshot& s) { return std::abs(s.truth.vel_mm_s) < 1 && std::abs(s.truth.rot_vel_rad_s) < 0.01; }

// Until the simulated robot is a metre from its start, the map's RobotHome,
// and drives at more than 100 mm/s (the plan is well under way).
bool wait_until_driving(const sim::SimServer& sim, test::ChildProcess& child) {
  const auto start = *map::load_map(kMap).robot_home();
  const auto give_up = Clock::now() + std::chrono::seconds(60);
  while (Clock::now() < give_up && child.running()) {
    const auto now = sim.snapshot().truth;
    if (std::hypot(now.pose.x_mm - start.x_mm, now.pose.y_mm - start.y_mm) > 1000 && now.vel_mm_s > 100) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

// Wall time from `since` until the simulated robot stands still.
std::optional<double> seconds_until_still(const sim::SimServer& sim, Clock::time_point since, std::chrono::seconds limit) {
  while (Clock::now() - since < limit) {
    if (still(sim.snapshot())) return std::chrono::duration<double>(Clock::now() - since).count();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return std::nullopt;
}

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

}  // namespace

TEST_CASE("faults: the office mission completes through a proxy corrupting or dropping 1% of the bytes both ways") {
  auto sim = office(10);
  test::FaultProxy proxy(static_cast<unsigned short>(sim->port()), test::ByteFaults{0.01}, 2026);
  auto child = robot(proxy.port(), "noisy-mission");
  const auto code = child.wait(std::chrono::seconds(180));
  const auto output = child.output();
  MESSAGE(output);
  REQUIRE(code);
  CHECK(*code == program::code(ExitCode::success));
  CHECK(has(output, "COND_PLAN_FOR_Room12 succeeded after"));
  CHECK(in_room12(sim->snapshot()));

  const auto up = proxy.to_client(), down = proxy.to_server();
  MESSAGE("robot -> link: ", up.bytes, " bytes, ", up.corrupted, " corrupted, ", up.dropped, " dropped; link -> robot: ",
          down.bytes, " bytes, ", down.corrupted, " corrupted, ", down.dropped, " dropped; the simulator refused ",
          sim->malformed_packets(), " packets");
  // The damage was what was asked for, both ways: 1% of some ten thousand
  // bytes toward the link (within 30%, 3.5 sigma), of some two thousand
  // toward the robot (a wider band: about 20 faults).
  REQUIRE(up.bytes > 8000);
  REQUIRE(down.bytes > 1000);
  const auto fraction = [](const test::FaultCounts& c) {
    return static_cast<double>(c.corrupted + c.dropped) / static_cast<double>(c.bytes);
  };
  CHECK(fraction(up) == doctest::Approx(0.01).epsilon(0.3));
  CHECK(fraction(down) > 0.002);
  CHECK(fraction(down) < 0.025);
  CHECK(up.corrupted > 0);
  CHECK(up.dropped > 0);
  CHECK(down.corrupted + down.dropped > 0);
  // The robot's side saw damaged commands and refused them.
  CHECK(sim->malformed_packets() > 0);
}

TEST_CASE("faults: the simulator falls silent mid-run - the robot stops within 1 s, tino-robot exits link_lost") {
  auto sim = office(4);
  auto child = robot(static_cast<unsigned short>(sim->port()), "link-loss");
  REQUIRE(wait_until_driving(*sim, child));
  const auto muted_at = Clock::now();
  sim->set_muted(true);
  const auto stopped_after = seconds_until_still(*sim, muted_at, std::chrono::seconds(5));
  const auto code = child.wait(std::chrono::seconds(20));
  const auto output = child.output();
  MESSAGE(output);
  REQUIRE(stopped_after);
  MESSAGE("the robot stood still ", *stopped_after, " s (wall) after the simulator fell silent, at speed 4");
  CHECK(*stopped_after < 1.0);
  REQUIRE(code);
  CHECK(*code == program::code(ExitCode::link_lost));
  CHECK(has(output, "stopped: the link to the robot is lost: no SIP for 500 ms"));
  // tino-robot closed the connection on its way out.
  const auto give_up = Clock::now() + std::chrono::seconds(3);
  while (sim->snapshot().client_open && Clock::now() < give_up) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  CHECK_FALSE(sim->snapshot().client_open);
}

TEST_CASE("faults: SIGINT to tino-robot stops and disables the motors, closes the link and exits interrupted") {
  auto sim = office(4);
  auto child = robot(static_cast<unsigned short>(sim->port()), "interrupted");
  REQUIRE(wait_until_driving(*sim, child));
  const auto signalled_at = Clock::now();
  child.signal(SIGINT);
  const auto code = child.wait(std::chrono::seconds(10));
  const auto output = child.output();
  MESSAGE(output);
  REQUIRE(code);
  CHECK(*code == program::code(ExitCode::interrupted));
  CHECK(has(output, "COND_PLAN_FOR_Room12 stopped: interrupted"));
  CHECK(has(output, "tino-robot: signal 2: the robot is stopped, its motors disabled and the link closed"));
  const auto stopped_after = seconds_until_still(*sim, signalled_at, std::chrono::seconds(5));
  REQUIRE(stopped_after);
  MESSAGE("the robot stood still ", *stopped_after, " s (wall) after SIGINT, at speed 4");
  const auto give_up = Clock::now() + std::chrono::seconds(3);
  while (sim->snapshot().client_open && Clock::now() < give_up) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const auto end = sim->snapshot();
  CHECK(still(end));
  CHECK_FALSE(end.truth.motors_enabled);
  CHECK_FALSE(end.client_open);
  const auto commands = sim->commands_received();
  REQUIRE(commands.size() >= 3);
  CHECK(commands[commands.size() - 3] == static_cast<std::uint8_t>(pioneer::Command::stop));
  CHECK(commands[commands.size() - 2] == static_cast<std::uint8_t>(pioneer::Command::enable));
  CHECK(commands.back() == static_cast<std::uint8_t>(pioneer::Command::close));
}
