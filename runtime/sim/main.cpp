// tino-sim: a simulated Pioneer serving the robot protocol over TCP and a
// pseudo-terminal, in a 2D-Map world. See docs/pioneer.md.

#include <csignal>
#include <chrono>
#include <cmath>
#include <numbers>
#include <thread>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "map/map.hpp"
#include "map/tokens.hpp"
#include "pioneer/robot_params.hpp"
#include "sim/recorder.hpp"
#include "sim/sim_server.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

int fail(const std::string& message) {
  fmt::print(stderr, "tino-sim: error: {}\n", message);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tino;
  CLI::App app{"tino-sim: a simulated Pioneer robot speaking the robot-server protocol"};
  std::string map_file = "kb/office.map", subclass = "pion1m", name = "tino-sim", svg, trace, start;
  std::vector<std::string> doors, door_changes, obstacles;
  sim::ServerOptions server;
  sim::SimulationOptions options;
  double duration = 0;
  bool no_tcp = false;
  app.add_option("--map", map_file, "world in the 2D-Map format")->capture_default_str();
  app.add_option("--subclass", subclass, "robot subclass to announce: pion1m, pion1x or p3dx-sh")->capture_default_str();
  app.add_option("--name", name, "robot name to announce")->capture_default_str();
  app.add_option("--host", server.host, "address to listen on (loopback unless you mean otherwise)")->capture_default_str();
  app.add_option("--port", server.port, "TCP port (0: any free port, printed)")->capture_default_str();
  app.add_flag("--no-tcp", no_tcp, "do not listen on TCP");
  app.add_flag("--pty", server.pty, "also serve on a pseudo-terminal (its path is printed)");
  app.add_option("--pty-link", server.pty_link, "make this path a symlink to the pseudo-terminal");
  app.add_option("--speed", server.speed, "simulated seconds per real second")->capture_default_str();
  app.add_option("--seed", options.seed, "seed of the sonar noise")->capture_default_str();
  app.add_option("--start", start, "start pose x,y,th_deg (default: the map's RobotHome)");
  app.add_option("--door", doors, "initial door state, e.g. Door4=closed (all doors start open)");
  app.add_option("--door-change", door_changes, "door change at a simulated time, e.g. 30:Door4=closed");
  app.add_option("--obstacle", obstacles, "a box the map does not know: x1,y1,x2,y2 (mm)");
  app.add_option("--svg", svg, "write a picture of the world and the robot's path at exit");
  app.add_option("--trace", trace, "write the robot's poses, one line per SIP cycle");
  app.add_option("--duration", duration, "stop after this many simulated seconds (0: run until SIGINT/SIGTERM)");
  app.add_option("--odometry-error", options.odometry_distance_error,
                 "odometry's distance scale error, e.g. 0.02 for 2% (default: exact odometry)")->capture_default_str();
  app.add_option("--odometry-turn-error", options.odometry_turn_error,
                 "odometry's turn scale error, e.g. -0.03")->capture_default_str();
  app.add_option("--sonar-noise", options.sonar.noise_sigma_mm, "sonar noise sigma (mm), plus 1% of the range")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  auto params = pioneer::find_robot_params(subclass);
  if (!params) return fail(fmt::format("unknown subclass `{}` (known: pion1m, pion1x, p3dx-sh)", subclass));
  if (server.speed <= 0) return fail("--speed must be positive");
  if (no_tcp) server.port = -1;
  if (no_tcp && !server.pty) return fail("with --no-tcp, give --pty, or nothing can connect");

  sim::Scenario scenario;
  std::string error;
  for (const auto& d : doors) {
    auto s = sim::parse_door_setting(d, error);
    if (!s) return fail(error);
    scenario.doors.push_back(*s);
  }
  for (const auto& d : door_changes) {
    auto c = sim::parse_door_change(d, error);
    if (!c) return fail(error);
    scenario.door_changes.push_back(*c);
  }
  for (const auto& o : obstacles) {
    auto box = sim::parse_obstacle(o, error);
    if (!box) return fail(error);
    scenario.obstacles.push_back(*box);
  }
  if (!start.empty()) {
    const auto words = map::split_words(start, ",");
    std::vector<double> v;
    for (const auto& w : words)
      if (auto n = map::parse_number(w)) v.push_back(*n);
    if (words.size() != 3 || v.size() != 3) return fail(fmt::format("--start `{}`: expected x,y,th_deg", start));
    options.start = sim::Pose2{v[0], v[1], v[2] * std::numbers::pi / 180};
  }
  options.robot_name = name;
  options.trace_path = trace;

  try {
    sim::World world(map::load_map(map_file));
    sim::SimServer sim_server(sim::Simulation(std::move(world), *params, scenario, options), server);
    sim_server.start();
    if (sim_server.port() >= 0) fmt::print("tino-sim: listening on tcp:{}:{}\n", server.host, sim_server.port());
    if (server.pty) fmt::print("tino-sim: serving on serial:{}\n", server.pty_link.empty() ? sim_server.pty_path() : server.pty_link);
    fmt::print("tino-sim: {} ({}) in {}, speed x{}\n", name, subclass, map_file, server.speed);
    std::fflush(stdout);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    while (!g_stop && (duration <= 0 || sim_server.snapshot().time_s < duration))
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    sim_server.stop();
    if (!svg.empty()) {
      std::string svg_text;
      sim_server.with_simulation([&](sim::Simulation& s) { svg_text = sim::render_svg(s.world(), s.recorder(), s.params().radius_mm); });
      if (!sim::write_text_file(svg, svg_text, error)) return fail(error);
      fmt::print("tino-sim: wrote {}\n", svg);
    }
    const auto snap = sim_server.snapshot();
    fmt::print("tino-sim: stopped after {:.1f} s simulated, robot at ({:.0f}, {:.0f}) mm, {:.1f} deg\n", snap.time_s,
               snap.truth.pose.x_mm, snap.truth.pose.y_mm, snap.truth.pose.th_rad * 180 / std::numbers::pi);
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  return 0;
}
