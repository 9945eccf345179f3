// tino-drive: check a robot (or a simulator) before running plans on it:
// connect, print its identity, a live line of pose, battery and sonar, and
// run a short motion script.

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "drive/script.hpp"
#include "geometry/geometry.hpp"
#include "pioneer/endpoint.hpp"
#include "pioneer/link.hpp"
#include "program/exit_code.hpp"
#include "program/interrupts.hpp"

namespace {

std::string status_line(const tino::pioneer::RobotState& s) {
  std::string sonar;
  for (std::size_t i = 0; i < s.sonars.size(); ++i)
    sonar += s.sonars[i].updated_at_sip ? fmt::format(" {:.0f}", s.sonars[i].range_mm) : std::string(" -");
  return fmt::format("sip {:6} | x {:8.0f} y {:8.0f} th {:7.1f} deg | v {:5.0f} w {:6.1f} | {:4.1f} V{}{} | sonar{}",
                     s.sip_count, s.x_mm, s.y_mm, tino::geometry::rad_to_deg(s.th_rad), s.vel_mm_s, tino::geometry::rad_to_deg(s.rot_vel_rad_s), s.battery_v,
                     s.left_stall || s.right_stall ? " STALL" : "", s.motors_on ? "" : " motors-off", sonar);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tino;
  using program::ExitCode;
  CLI::App app{"tino-drive: connect to a Pioneer or a simulator, show its state, run a motion script"};
  std::string robot = "tcp:127.0.0.1:8101", script_text, script_file;
  double duration = 0, timeout = 10, lost_timeout = 1;
  bool quiet = false, no_sonar = false;
  app.add_option("-r,--robot", robot, "serial:/dev/ttyS0[@baud] or tcp:host:port")->capture_default_str();
  app.add_option("-s,--script", script_text, "motion script, e.g. \"vel 200; wait 2; rvel 30; wait 3; stop\"");
  app.add_option("-f,--script-file", script_file, "read the motion script from a file");
  app.add_option("-d,--duration", duration, "with no script: watch for this many seconds (0: until Ctrl-C)");
  app.add_option("--timeout", timeout, "seconds to wait for the connection")->capture_default_str();
  app.add_option("--lost-timeout", lost_timeout, "seconds without a SIP before the link is lost")->capture_default_str();
  app.add_flag("-q,--quiet", quiet, "no live line, only the identity and the final state");
  app.add_flag("--no-sonar", no_sonar, "leave the sonars off");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? program::code(ExitCode::success) : program::code(ExitCode::usage);
  }

  if (!script_file.empty()) {
    std::ifstream in(script_file);
    if (!in) {
      fmt::print(stderr, "tino-drive: error: cannot read `{}`\n", script_file);
      return program::code(ExitCode::usage);
    }
    std::stringstream buffer;
    buffer << in.rdbuf();
    script_text += "\n" + buffer.str();
  }
  drive::ScriptError script_error;
  const auto script = drive::parse_script(script_text, script_error);
  if (!script) {
    fmt::print(stderr, "tino-drive: error: script statement {}: {}\n", script_error.statement, script_error.message);
    return program::code(ExitCode::usage);
  }

  if (std::string why; !pioneer::parse_endpoint(robot, why)) {
    fmt::print(stderr, "tino-drive: error: --robot {}\n", why);
    return program::code(ExitCode::usage);
  }
  // Ctrl-C ends the run: the robot is stopped and the link closed below.
  const program::Interrupts interrupts;
  pioneer::LinkOptions options;
  options.uri = robot;
  options.sonar = !no_sonar;
  options.lost_timeout = std::chrono::milliseconds(static_cast<long>(lost_timeout * 1000));
  const bool tty = isatty(STDOUT_FILENO);
  // Over the live line, if there is one.
  options.log = [tty, quiet](std::string_view m) {
    if (tty && !quiet) fmt::print("\r\033[K");
    fmt::print(stderr, "tino-drive: {}\n", m);
  };
  pioneer::Link link(options);
  const auto status = link.connect_and_wait(std::chrono::milliseconds(static_cast<long>(timeout * 1000)));
  if (status != pioneer::LinkStatus::connected) {
    const auto why = link.last_error();
    fmt::print(stderr, "tino-drive: error: no connection to {}: {}\n", robot, why.empty() ? "timed out" : why);
    return program::code(ExitCode::no_connection);
  }
  const auto id = link.identity();
  const auto params = link.params();
  fmt::print("robot: {} ({} {}), {} sonars, max {:.0f} mm/s and {:.0f} deg/s\n", id->name, id->robot_class,
             id->subclass, params->sonars.size(), params->max_vel_mm_s, params->max_rot_vel_deg_s);

  auto last_print = std::chrono::steady_clock::now();
  std::uint64_t last_printed_sip = 0;
  const auto show = [&](bool force) {
    const auto s = link.state();
    const auto now = std::chrono::steady_clock::now();
    if (quiet || (!force && (s.sip_count == last_printed_sip || now - last_print < std::chrono::milliseconds(tty ? 100 : 1000))))
      return;
    last_print = now;
    last_printed_sip = s.sip_count;
    if (tty) fmt::print("\r{}\033[K", status_line(s));
    else fmt::print("{}\n", status_line(s));
    std::fflush(stdout);
  };
  // Waits in robot time: SIPs, 100 ms each.
  const auto wait_sips = [&](std::uint64_t sips) {
    const auto until = link.state().sip_count + sips;
    while (link.state().sip_count < until) {
      if (link.status() != pioneer::LinkStatus::connected || interrupts.requested()) return false;
      show(false);
      link.wait_for_sip(link.state().sip_count, std::chrono::milliseconds(20));
    }
    return true;
  };

  bool ok = true;
  if (!script->empty()) {
    for (const auto& step : *script) {
      using K = drive::Step::Kind;
      switch (step.kind) {
        case K::vel: link.set_velocity(step.a); break;
        case K::rvel: link.set_rot_velocity(geometry::deg_to_rad(step.a)); break;
        case K::head: link.set_heading(geometry::deg_to_rad(step.a)); break;
        case K::vel2: link.set_wheel_velocities(step.a, step.b); break;
        case K::stop: link.stop(); break;
        case K::sonar: link.set_sonar(step.a != 0); break;
        case K::seto: link.reset_odometry(); break;
        case K::wait: ok = wait_sips(static_cast<std::uint64_t>(std::lround(step.a * geometry::kCyclesPerSecond))); break;
      }
      if (!ok) break;
    }
    if (ok) link.stop(), ok = wait_sips(5);
  } else {
    ok = wait_sips(duration > 0 ? static_cast<std::uint64_t>(std::lround(duration * geometry::kCyclesPerSecond)) : UINT64_MAX);
  }
  show(true);
  if (!quiet && tty) fmt::print("\n");
  const auto counters = link.counters();
  const auto& f = counters.framing;
  fmt::print("link: {} SIPs, {} refused, faults: {} bad checksum, {} truncated, {} garbage bytes, {} unknown ids\n",
             counters.sips, counters.refused_sips, f.bad_checksum, f.truncated, f.garbage_bytes, f.unknown_id);
  const bool lost = link.status() == pioneer::LinkStatus::lost;
  const bool interrupted = interrupts.requested();
  if (lost) fmt::print(stderr, "tino-drive: error: link lost: {}\n", link.last_error());
  link.close();
  if (interrupted) {
    fmt::print(stderr, "tino-drive: signal {}: the robot is stopped, its motors disabled and the link closed\n",
               interrupts.signal());
    return program::code(ExitCode::interrupted);
  }
  return program::code(lost ? ExitCode::link_lost : ExitCode::success);
}
