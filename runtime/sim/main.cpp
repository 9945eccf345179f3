// tino-sim: a simulated Pioneer serving the robot protocol over TCP and a
// pseudo-terminal, in a 2D-Map world. See docs/pioneer.md.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <thread>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "geometry/geometry.hpp"
#include "map/map.hpp"
#include "map/tokens.hpp"
#include "pioneer/robot_params.hpp"
#include "program/exit_code.hpp"
#include "program/interrupts.hpp"
#include "sim/camera_stream.hpp"
#include "sim/recorder.hpp"
#include "sim/sim_server.hpp"
#include "stereo/calibration_file.hpp"

namespace {

using tino::program::ExitCode;

int fail(const std::string& message) {
  fmt::print(stderr, "tino-sim: error: {}\n", message);
  return tino::program::code(ExitCode::usage);
}

struct RobotSpec {
  std::string subclass, name;
};

// MobileSim's `-r MODEL[:NAME]`.
std::optional<RobotSpec> parse_robot(const std::string& text, std::string& error) {
  const auto colon = text.find(':');
  RobotSpec spec{text.substr(0, colon), colon == std::string::npos ? "" : text.substr(colon + 1)};
  if (!tino::pioneer::find_robot_params(spec.subclass)) {
    error = fmt::format("-r `{}`: unknown subclass `{}` (known: pion1m, pion1x, p3dx-sh)", text, spec.subclass);
    return std::nullopt;
  }
  if (colon != std::string::npos && spec.name.empty()) {
    error = fmt::format("-r `{}`: an empty robot name", text);
    return std::nullopt;
  }
  return spec;
}

// FILE.svg for one robot, FILE-NAME.svg for each of several.
std::string per_robot(const std::string& path, const std::string& name, bool several) {
  if (path.empty() || !several) return path;
  const std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + "-" + name + p.extension().string())).string();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tino;
  CLI::App app{"tino-sim: a simulated Pioneer robot speaking the robot-server protocol"};
  std::string map_file = "kb/office.map", subclass = "pion1m", name = "tino-sim", svg, trace, start;
  std::vector<std::string> doors, door_changes, obstacles, panels, robots, lights, light_changes, packages;
  sim::ServerOptions server;
  sim::SimulationOptions options;
  double duration = 0;
  bool no_tcp = false;
  app.add_option("--map", map_file, "world in the 2D-Map format")->capture_default_str();
  app.add_option("--subclass", subclass, "robot subclass to announce: pion1m, pion1x or p3dx-sh")->capture_default_str();
  app.add_option("--name", name, "robot name to announce")->capture_default_str();
  app.add_option("-r,--robot", robots,
                 "a robot MODEL[:NAME] (pion1m, pion1x, p3dx-sh), repeated for several: one TCP port each from --port on");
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
  app.add_option("--panel", panels, "a thin panel the map does not know, at any angle: x1,y1,x2,y2 (mm)");
  app.add_option("--light", lights, "initial light state of a room, e.g. Room10=on (default: the map's, else off)");
  app.add_option("--light-change", light_changes, "light change at a simulated time, e.g. 30:Room10=off");
  app.add_option("--package", packages, "put a package in a room, e.g. Package1=Room12 (declares it if new)");
  app.add_option("--svg", svg, "write a picture of the world and the robot's path at exit");
  app.add_option("--trace", trace, "write the robot's poses, one line per SIP cycle");
  app.add_option("--duration", duration, "stop after this many simulated seconds (0: run until SIGINT/SIGTERM)");
  app.add_option("--odometry-error", options.odometry_distance_error,
                 "odometry's distance scale error, e.g. 0.02 for 2% (default: exact odometry)")->capture_default_str();
  app.add_option("--odometry-turn-error", options.odometry_turn_error,
                 "odometry's turn scale error, e.g. -0.03")->capture_default_str();
  app.add_option("--sonar-noise", options.sonar.noise_sigma_mm, "sonar noise sigma (mm), plus 1% of the range")->capture_default_str();
  int camera_port = -1;
  std::string camera_size = "320x120";
  double camera_tilt_deg = 0, camera_k1 = 0;
  sim::StereoHeadGeometry head;
  app.add_option("--camera-port", camera_port,
                 "serve the stereo head's frames on this TCP port (0: any free port, printed; default: no camera)");
  app.add_option("--camera-size", camera_size, "camera image size WxH: 320x120 (the pipeline's band) or 320x240")
      ->capture_default_str();
  app.add_option("--camera-height", head.height_m, "camera height above the floor (m)")->capture_default_str();
  app.add_option("--camera-tilt", camera_tilt_deg, "camera tilt, degrees downward")->capture_default_str();
  std::string camera_calibration_out;
  app.add_option("--camera-calibration", camera_calibration_out,
                 "write the head's calibration (what a perfect calibration gives) to this file, for tino-robot --camera");
  app.add_option("--camera-k1", camera_k1, "radial distortion k1 of both lenses (thesis model, barrel > 0)")
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? tino::program::code(ExitCode::success) : tino::program::code(ExitCode::usage);
  }

  std::vector<RobotSpec> specs;
  std::string error;
  for (const auto& r : robots) {
    auto spec = parse_robot(r, error);
    if (!spec) return fail(error);
    specs.push_back(*spec);
  }
  if (specs.empty()) specs.push_back({subclass, name});
  if (!pioneer::find_robot_params(specs[0].subclass))
    return fail(fmt::format("unknown subclass `{}` (known: pion1m, pion1x, p3dx-sh)", specs[0].subclass));
  for (std::size_t i = 0; i < specs.size(); ++i)
    if (specs[i].name.empty()) specs[i].name = specs.size() == 1 ? name : fmt::format("{}-{}", name, i + 1);
  for (std::size_t i = 0; i < specs.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (specs[i].name == specs[j].name) return fail(fmt::format("two robots named `{}`", specs[i].name));
  if (server.speed <= 0) return fail("--speed must be positive");
  if (specs.size() > 1 && server.port > 0 && server.port + static_cast<int>(specs.size()) - 1 > 65535)
    return fail(fmt::format("{} robots from port {} run past port 65535", specs.size(), server.port));
  if (no_tcp) server.port = -1;
  if (no_tcp && !server.pty) return fail("with --no-tcp, give --pty, or nothing can connect");
  if (no_tcp && specs.size() > 1) return fail("--no-tcp with several robots: only the first has a pseudo-terminal");

  if (!camera_calibration_out.empty() && camera_port < 0) return fail("--camera-calibration needs --camera-port");
  std::unique_ptr<sim::CameraStream> camera;
  if (camera_port >= 0) {
    const auto x = camera_size.find('x');
    const auto w = x == std::string::npos ? std::nullopt : map::parse_number(camera_size.substr(0, x));
    const auto h = x == std::string::npos ? std::nullopt : map::parse_number(camera_size.substr(x + 1));
    if (!w || !h) return fail(fmt::format("--camera-size `{}`: expected WxH, e.g. 320x120", camera_size));
    head.width = static_cast<int>(*w);
    head.height = static_cast<int>(*h);
    head.tilt_rad = geometry::deg_to_rad(camera_tilt_deg);
    if (camera_k1 != 0)
      head.left_lens = head.right_lens = {camera_k1, (head.width - 1) / 2.0, (head.height - 1) / 2.0, head.width, head.height};
    if (specs.size() > 1) return fail("--camera-port with several robots: the camera is on the first robot only; run one robot");
    try {
      sim::CameraStreamOptions camera_options;
      camera_options.host = server.host;
      camera_options.port = camera_port;
      camera = std::make_unique<sim::CameraStream>(head, camera_options);
      camera->start();
    } catch (const std::exception& e) {
      return fail(e.what());
    }
    server.on_cycle = [&camera](const sim::Simulation& s) { camera->on_cycle(s); };
    if (!camera_calibration_out.empty()) {
      try {
        stereo::write_calibration(camera_calibration_out, sim::true_calibration(head));
      } catch (const std::exception& e) {
        return fail(fmt::format("--camera-calibration {}: {}", camera_calibration_out, e.what()));
      }
    }
    fmt::print("tino-sim: camera {}x{} streaming on tcp:{}:{}\n", head.width, head.height, server.host, camera->port());
  }

  sim::Scenario scenario;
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
  for (const auto& p : panels) {
    auto panel = sim::parse_panel(p, error);
    if (!panel) return fail(error);
    scenario.panels.push_back(*panel);
  }
  for (const auto& l : lights) {
    auto setting = sim::parse_light_setting(l, error);
    if (!setting) return fail(error);
    scenario.lights.push_back(*setting);
  }
  for (const auto& l : light_changes) {
    auto change = sim::parse_light_change(l, error);
    if (!change) return fail(error);
    scenario.light_changes.push_back(*change);
  }
  for (const auto& p : packages) {
    auto placement = sim::parse_package_placement(p, error);
    if (!placement) return fail(error);
    scenario.packages.push_back(*placement);
  }
  if (!start.empty()) {
    const auto words = map::split_words(start, ",");
    std::vector<double> v;
    for (const auto& w : words)
      if (auto n = map::parse_number(w)) v.push_back(*n);
    if (words.size() != 3 || v.size() != 3) return fail(fmt::format("--start `{}`: expected x,y,th_deg", start));
    options.start = geometry::Pose{v[0], v[1], geometry::deg_to_rad(v[2])};
  }
  options.robot_name = name;
  options.trace_path = trace;

  try {
    const map::Map world_map = map::load_map(map_file);
    std::vector<map::Pose> homes;
    for (const auto& c : world_map.cairns)
      if (c.type == "RobotHome") homes.push_back(c.pose);
    const bool several = specs.size() > 1;
    std::vector<std::unique_ptr<sim::SimServer>> servers;
    for (std::size_t i = 0; i < specs.size(); ++i) {
      // Robot i starts at the map's i-th RobotHome (the first if there are
      // fewer); the robots do not see each other (each has its own world).
      sim::SimulationOptions robot_options = options;
      robot_options.robot_name = specs[i].name;
      robot_options.trace_path = per_robot(trace, specs[i].name, several);
      if (i > 0 && i < homes.size())
        robot_options.start = geometry::Pose{homes[i].x_mm, homes[i].y_mm, geometry::deg_to_rad(homes[i].th_deg)};
      else if (i > 0)
        robot_options.start.reset();
      sim::ServerOptions robot_server = server;
      if (server.port > 0) robot_server.port = server.port + static_cast<int>(i);
      if (i > 0) robot_server.pty = false;  // one pseudo-terminal, the first robot's
      servers.push_back(std::make_unique<sim::SimServer>(
          sim::Simulation(sim::World(world_map), *pioneer::find_robot_params(specs[i].subclass), scenario, robot_options),
          robot_server));
      servers.back()->start();
      if (servers.back()->port() >= 0)
        fmt::print("tino-sim: {} listening on tcp:{}:{}\n", specs[i].name, server.host, servers.back()->port());
    }
    if (server.pty)
      fmt::print("tino-sim: serving on serial:{}\n", server.pty_link.empty() ? servers[0]->pty_path() : server.pty_link);
    fmt::print("tino-sim: {} robot{} in {}, speed x{}\n", specs.size(), several ? "s" : "", map_file, server.speed);
    std::fflush(stdout);
    // SIGINT, SIGTERM and a client's SIM_EXIT end the simulation as --duration
    // does (pictures and the last lines written): the exit code is still success.
    const tino::program::Interrupts interrupts;
    const auto exit_requested = [&] {
      return std::ranges::any_of(servers, [](const auto& s) { return s->exit_requested(); });
    };
    while (!interrupts.wait_for(std::chrono::milliseconds(1)) && !exit_requested() &&
           (duration <= 0 || servers[0]->snapshot().time_s < duration)) {
    }
    for (auto& s : servers) s->stop();
    if (camera) camera->stop();
    for (std::size_t i = 0; i < servers.size(); ++i) {
      const std::string svg_path = per_robot(svg, specs[i].name, several);
      if (!svg_path.empty()) {
        std::string svg_text;
        servers[i]->with_simulation(
            [&](sim::Simulation& s) { svg_text = sim::render_svg(s.world(), s.recorder(), s.params().radius_mm); });
        if (!sim::write_text_file(svg_path, svg_text, error)) return fail(error);
        fmt::print("tino-sim: wrote {}\n", svg_path);
      }
      const auto snap = servers[i]->snapshot();
      fmt::print("tino-sim: {} stopped after {:.1f} s simulated, robot at ({:.0f}, {:.0f}) mm, {:.1f} deg\n",
                 specs[i].name, snap.time_s, snap.truth.pose.x_mm, snap.truth.pose.y_mm,
                 geometry::rad_to_deg(snap.truth.pose.th_rad));
      for (const auto& [package, place] : snap.packages)
        fmt::print("tino-sim: {} package {} in {}\n", specs[i].name, package, place.empty() ? "no place" : place);
    }
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  return tino::program::code(ExitCode::success);
}
