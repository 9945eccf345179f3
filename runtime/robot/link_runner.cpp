#include "robot/link_runner.hpp"

#include <algorithm>

#include "robot/pioneer_adapter.hpp"

namespace tino::robot {

std::string_view to_string(StopReason reason) {
  switch (reason) {
    case StopReason::none: return "none";
    case StopReason::link_lost: return "link lost";
    case StopReason::interrupted: return "interrupted";
    case StopReason::out_of_robot_time: return "out of robot time";
    case StopReason::out_of_wall_time: return "out of wall-clock time";
  }
  return "?";
}

program::ExitCode exit_code_for(const RunReport& report) {
  switch (report.stop) {
    case StopReason::link_lost: return program::ExitCode::link_lost;
    case StopReason::interrupted: return program::ExitCode::interrupted;
    case StopReason::out_of_robot_time:
    case StopReason::out_of_wall_time: return program::ExitCode::failed;
    case StopReason::none: break;
  }
  return report.outcome == activity::Outcome::succeeded ? program::ExitCode::success : program::ExitCode::failed;
}

RunReport run_on_link(pioneer::Link& link, Controller& controller, activity::Activity activity, RunLimits limits,
                      const std::function<bool()>& interrupted) {
  using clock = std::chrono::steady_clock;
  RunReport report;
  const auto began = clock::now();
  const std::uint64_t first_sip = link.state().sip_count;
  std::uint64_t last_sip = first_sip;
  double busy_us = 0;

  // How long a wait for a SIP may last before the stop conditions are read again.
  constexpr auto poll = std::chrono::milliseconds(20);
  const auto stop = [&](StopReason reason, std::string why) {
    report.stop = reason;
    report.stopped_because = std::move(why);
  };
  controller.start(std::move(activity));
  while (controller.running()) {
    if (link.status() != pioneer::LinkStatus::connected) {
      stop(StopReason::link_lost, "the link to the robot is " + std::string(pioneer::to_string(link.status())) +
                                      (link.last_error().empty() ? "" : ": " + link.last_error()));
      break;
    }
    if (interrupted && interrupted()) {
      stop(StopReason::interrupted, "interrupted");
      break;
    }
    if (report.cycles >= limits.max_cycles) {
      stop(StopReason::out_of_robot_time, "out of robot time (" + std::to_string(limits.max_cycles) + " cycles)");
      break;
    }
    if (clock::now() - began > limits.max_wall) {
      stop(StopReason::out_of_wall_time, "out of wall-clock time");
      break;
    }
    // SIPs come every 100 ms of robot time; a sped-up simulator sends them faster.
    if (!link.wait_for_sip(last_sip, poll)) continue;
    const pioneer::RobotState state = link.state();
    last_sip = state.sip_count;
    const auto t0 = clock::now();
    const behaviors::MotionCommand command = controller.cycle(state_of(state));
    const double us = std::chrono::duration<double, std::micro>(clock::now() - t0).count();
    busy_us += us;
    report.max_cycle_us = std::max(report.max_cycle_us, us);
    ++report.cycles;
    send(link, command, controller.take_gripper_commands());
  }
  const activity::Outcome outcome = controller.executor().outcome();
  const std::exception_ptr error = controller.executor().error();
  controller.stop_all();
  link.stop();
  report.outcome = report.stop == StopReason::none ? outcome : activity::Outcome::stopped;
  report.sips = link.state().sip_count - first_sip;
  report.wall_s = std::chrono::duration<double>(clock::now() - began).count();
  report.mean_cycle_us = report.cycles ? busy_us / static_cast<double>(report.cycles) : 0;
  if (error) std::rethrow_exception(error);
  return report;
}

}  // namespace tino::robot
