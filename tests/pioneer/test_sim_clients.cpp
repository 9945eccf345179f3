// tino-sim's clients over TCP: one drives a robot, a second waits its turn
// (with a log line) instead of stealing it; and what the link decodes of
// the SIP's tail (the photocell and the gripper) as the simulator sends it.
#include <doctest/doctest.h>

#include <mutex>
#include <string>
#include <vector>

#include "geometry/geometry.hpp"
#include "pioneer/command.hpp"
#include "pioneer/gripper.hpp"
#include "sim_fixture.hpp"

using namespace tino;
using namespace tino::test;
using pioneer::LinkStatus;

namespace {

struct LoggedSim {
  explicit LoggedSim(sim::Scenario scenario = {}, geometry::Pose start = {11800, 3800, 0}) {
    sim::SimulationOptions options;
    options.start = start;
    sim::ServerOptions server;
    server.port = 0;
    server.speed = 10;
    server.log = [this](std::string_view line) {
      std::lock_guard lock(mutex);
      lines.emplace_back(line);
    };
    sim = std::make_unique<sim::SimServer>(
        sim::Simulation(sim::World(map::load_map(TINO_SOURCE_DIR "/kb/office.map")), *pioneer::find_robot_params("pion1m"),
                        std::move(scenario), options),
        server);
    sim->start();
  }
  bool logged(std::string_view text) {
    std::lock_guard lock(mutex);
    return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.find(text) != std::string::npos; });
  }
  std::mutex mutex;
  std::vector<std::string> lines;
  std::unique_ptr<sim::SimServer> sim;
};

}  // namespace

TEST_CASE("a second client waits while the robot is busy, and gets it when the first leaves") {
  LoggedSim s;
  pioneer::Link first(link_options(tcp_uri(*s.sim)));
  REQUIRE(first.connect_and_wait(std::chrono::seconds(5)) == LinkStatus::connected);
  first.set_velocity(200);
  REQUIRE(wait_sips(first, 10));

  auto options = link_options(tcp_uri(*s.sim));
  options.sync_attempts = 2;
  pioneer::Link second(options);
  CHECK(second.connect_and_wait(std::chrono::seconds(3)) != LinkStatus::connected);
  CHECK(s.logged("waits: the robot is busy with tcp 127.0.0.1:"));
  // The first client still drives: its SIPs keep coming and the robot moves.
  REQUIRE(wait_sips(first, 10));
  CHECK(first.state().vel_mm_s > 150);
  CHECK(s.sim->snapshot().truth.vel_mm_s > 150);

  first.close();
  second.reconnect();
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (second.status() != LinkStatus::connected && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  REQUIRE(second.status() == LinkStatus::connected);
  second.set_velocity(-100);
  REQUIRE(wait_sips(second, 20));
  CHECK(s.sim->snapshot().truth.vel_mm_s < -50);
}

TEST_CASE("the link decodes the photocell and the gripper, and a GRIPPER command picks the package up") {
  sim::Scenario scenario;
  scenario.lights = {{"Room10", true}};
  LoggedSim s(scenario, {9250, 10500, geometry::deg_to_rad(90)});  // Room10, facing its lamp and Package1
  pioneer::Link link(link_options(tcp_uri(*s.sim)));
  REQUIRE(link.connect_and_wait(std::chrono::seconds(5)) == LinkStatus::connected);
  REQUIRE(wait_sips(link, 2));
  auto state = link.state();
  REQUIRE(state.light_level);
  CHECK(*state.light_level > 0.8);
  REQUIRE(state.gripper);
  CHECK(state.gripper->paddles_closed());
  CHECK_FALSE(state.gripper->inner_beam);
  link.send(pioneer::make_command(pioneer::Command::gripper, static_cast<int>(pioneer::GripperCommand::deploy)));
  REQUIRE(wait_sips(link, 25));
  state = link.state();
  CHECK(state.gripper->paddles_open);
  CHECK(state.gripper->inner_beam);
  link.send(pioneer::make_command(pioneer::Command::gripper, static_cast<int>(pioneer::GripperCommand::grip_close)));
  REQUIRE(wait_sips(link, 15));
  link.send(pioneer::make_command(pioneer::Command::gripper, static_cast<int>(pioneer::GripperCommand::lift_up)));
  REQUIRE(wait_sips(link, 20));
  state = link.state();
  CHECK(state.gripper->inner_beam);
  CHECK(state.gripper->paddles_closed());
  CHECK(state.gripper->lift_at_limit);
  CHECK(s.sim->snapshot().packages.at("Package1") == "held");
  CHECK(s.sim->snapshot().lights.at("Room10"));
}
