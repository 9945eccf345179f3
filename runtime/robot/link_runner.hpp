#pragma once
// Runs an activity on a robot over a pioneer::Link: every new SIP is one
// cycle of the controller, whose velocities go back to the robot at once.
// Robot time is counted in SIPs, so a sped-up simulator runs the same
// mission, only faster.

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

#include "activity/activity.hpp"
#include "geometry/geometry.hpp"
#include "pioneer/link.hpp"
#include "program/exit_code.hpp"
#include "robot/controller.hpp"

namespace tino::robot {

struct RunLimits {
  std::uint64_t max_cycles = geometry::seconds_to_cycles(600);  // 10 minutes of robot time
  std::chrono::milliseconds max_wall{std::chrono::minutes(15)};
};

// Why a run ended before its activity did.
enum class StopReason {
  none,               // it did not: the activity ended by itself
  link_lost,          // the link left `connected` (lost, closed, failed)
  interrupted,        // the caller's interrupted() said so (Ctrl-C)
  out_of_robot_time,  // RunLimits::max_cycles
  out_of_wall_time,   // RunLimits::max_wall
};
std::string_view to_string(StopReason reason);

struct RunReport {
  activity::Outcome outcome = activity::Outcome::stopped;
  StopReason stop = StopReason::none;
  std::string stopped_because;     // the stop in words ("the link to the robot is lost: no SIP for 500 ms")
  std::uint64_t cycles = 0;        // controller cycles run
  std::uint64_t sips = 0;          // SIPs that came in meanwhile (> cycles: some were skipped)
  double wall_s = 0;
  double mean_cycle_us = 0, max_cycle_us = 0;  // the controller's own work per cycle
};

// Starts `activity` on `controller` and runs it to its end, a limit, a link
// loss, or until `interrupted()` says so (read at least every 20 ms of wall
// time); the robot is stopped afterwards. Each cycle waits for the next SIP.
// Rethrows an exception that ended the activity.
RunReport run_on_link(pioneer::Link& link, Controller& controller, activity::Activity activity, RunLimits limits = {},
                      const std::function<bool()>& interrupted = {});

// The program's exit code for a run: success, failed (the activity failed or
// ran out of time), link_lost or interrupted.
program::ExitCode exit_code_for(const RunReport& report);

}  // namespace tino::robot
