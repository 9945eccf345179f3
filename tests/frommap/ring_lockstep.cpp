#include "geometry/geometry.hpp"
#include "ring_lockstep.hpp"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <numeric>

#include "mission/lockstep.hpp"
#include "ring100_activities.hpp"
#include "robot/pioneer_adapter.hpp"

namespace tino::test {

namespace {

// The thread's CPU time: what a cycle costs, whatever else the machine runs.
double thread_cpu_us() {
  timespec t{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) / 1e3;
}

double wall_us() {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

CycleCosts run_ring_lockstep(const map::Map& ring100, const RingRun& run) {
  sim::Scenario scenario;
  for (const auto& door : run.closed_doors) scenario.doors.push_back({door, false});
  auto simulation = office_simulation(ring100, scenario, "pion1m", 11, run.start);
  pioneer::SipInterpreter interpreter(simulation.params());
  pioneer::RobotState state;
  robot::Controller controller(ring100, robot::body_of(simulation.params()), run.start);
  controller.start(*generated::ring100::activities().make(run.activity));
  CycleCosts costs;
  while (controller.running() && costs.controller_wall_us.size() < run.max_cycles) {
    const double wall0 = wall_us(), cpu0 = thread_cpu_us();
    simulation.advance_cycle();
    const pioneer::RawSip sip = simulation.sip();  // the sonar's rays are cast here
    const double wall1 = wall_us(), cpu1 = thread_cpu_us();
    std::string why;
    interpreter.apply(sip, state, why);
    const double wall2 = wall_us(), cpu2 = thread_cpu_us();
    const behaviors::MotionCommand command = controller.cycle(robot::state_of(state));
    const double wall3 = wall_us(), cpu3 = thread_cpu_us();
    costs.simulator_wall_us.push_back(wall1 - wall0);
    costs.simulator_cpu_us.push_back(cpu1 - cpu0);
    costs.controller_wall_us.push_back(wall3 - wall2);
    costs.controller_cpu_us.push_back(cpu3 - cpu2);
    simulation.command({static_cast<std::uint8_t>(pioneer::Command::vel), static_cast<int>(std::lround(command.vel_mm_s)), {}});
    simulation.command({static_cast<std::uint8_t>(pioneer::Command::rvel),
                        static_cast<int>(std::lround(geometry::rad_to_deg(command.rot_vel_rad_s))), {}});
    const auto& truth = simulation.truth().pose;
    const auto estimate = controller.lps().pose();
    costs.worst_error_mm = std::max(costs.worst_error_mm, std::hypot(truth.x_mm - estimate.x_mm, truth.y_mm - estimate.y_mm));
  }
  costs.outcome = controller.executor().outcome();
  costs.truth_end = simulation.truth().pose;
  costs.edge_corrections = controller.localiser().edge_corrections();
  costs.along_shifts = controller.localiser().along_recovery().shifts();
  return costs;
}

CostSummary summarise(std::vector<double> us) {
  if (us.empty()) return {};
  std::sort(us.begin(), us.end());
  return {std::accumulate(us.begin(), us.end(), 0.0) / static_cast<double>(us.size()), us[us.size() / 2],
          us[us.size() * 99 / 100], us.back()};
}

}  // namespace tino::test
