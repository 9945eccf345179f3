#pragma once
// An in-process tino-sim on an ephemeral loopback port (or a pty) for the
// link tests, and helpers that wait in robot time (SIPs).

#include <chrono>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <thread>

#include "geometry/geometry.hpp"
#include "map/map.hpp"
#include "pioneer/link.hpp"
#include "sim/sim_server.hpp"

namespace tino::test {

struct SimSetup {
  std::string subclass = "pion1m";
  double speed = 10;
  bool pty = false;
  bool tcp = true;
  geometry::Pose start{11800, 3800, 0};  // Room12 of kb/office.map, room for a 1 m square
  bool exact_sonar = false;          // no noise, no specular misses
  sim::Scenario scenario;
};

// Quiet unless TINO_TEST_LOG is set.
inline pioneer::LogSink log_sink(std::string prefix) {
  if (!std::getenv("TINO_TEST_LOG")) return [](std::string_view) {};
  return pioneer::stderr_log_sink(std::move(prefix));
}

inline std::unique_ptr<sim::SimServer> start_sim(const SimSetup& setup = {}) {
  sim::World world(map::load_map(TINO_SOURCE_DIR "/kb/office.map"));
  sim::SimulationOptions options;
  options.start = setup.start;
  options.seed = 7;
  if (setup.exact_sonar) {
    options.sonar.noise_sigma_mm = 0;
    options.sonar.noise_sigma_fraction = 0;
    options.sonar.specular_start_deg = 90;
    options.sonar.specular_full_deg = 91;
  }
  sim::ServerOptions server;
  server.port = setup.tcp ? 0 : -1;
  server.pty = setup.pty;
  server.speed = setup.speed;
  server.log = log_sink("sim");
  auto s = std::make_unique<sim::SimServer>(
      sim::Simulation(std::move(world), *pioneer::find_robot_params(setup.subclass), setup.scenario, options), server);
  s->start();
  return s;
}

inline pioneer::LinkOptions link_options(std::string uri) {
  pioneer::LinkOptions o;
  o.uri = std::move(uri);
  o.sync_timeout = std::chrono::milliseconds(300);
  o.log = log_sink("link");
  return o;
}

inline std::string tcp_uri(const sim::SimServer& s) { return "tcp:127.0.0.1:" + std::to_string(s.port()); }

// Waits for `n` more SIPs; false if the link stops being connected or 10 s pass.
inline bool wait_sips(const pioneer::Link& link, std::uint64_t n) {
  const auto until = link.state().sip_count + n;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (link.state().sip_count < until) {
    if (link.status() != pioneer::LinkStatus::connected || std::chrono::steady_clock::now() > give_up) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

using tino::geometry::deg_to_rad;

}  // namespace tino::test
