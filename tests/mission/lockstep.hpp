#pragma once
// The simulator stepped in lock-step with the controller, without sockets:
// one Simulation cycle, its SIP decoded as the link decodes it, one
// controller cycle, its velocities back as VEL and RVEL. Deterministic and
// fast: for tuning and checking the behaviors themselves.

#include <cmath>
#include <numbers>
#include <string>

#include "geometry/geometry.hpp"
#include "map/map.hpp"
#include "pioneer/command.hpp"
#include "pioneer/robot_state.hpp"
#include "robot/controller.hpp"
#include "sim/simulation.hpp"
#include "robot/pioneer_adapter.hpp"

namespace tino::test {

inline sim::Simulation office_simulation(const map::Map& map, sim::Scenario scenario, std::string subclass = "pion1m",
                                         std::uint64_t seed = 7, std::optional<geometry::Pose> start = std::nullopt) {
  sim::SimulationOptions options;
  options.seed = seed;
  options.start = start;
  return sim::Simulation(sim::World(map), *pioneer::find_robot_params(subclass), std::move(scenario), options);
}

class LockStep {
 public:
  explicit LockStep(sim::Simulation& simulation)
      : simulation_(simulation), interpreter_(simulation.params()) {}

  // One cycle of robot time; returns the state the controller sees, as the
  // robot loop makes it from the SIP.
  const behaviors::RobotState& advance() {
    simulation_.advance_cycle();
    std::string why;
    interpreter_.apply(simulation_.sip(), sip_state_, why);
    state_ = robot::state_of(sip_state_);
    return state_;
  }
  void command(const behaviors::MotionCommand& command) {
    simulation_.command({static_cast<std::uint8_t>(pioneer::Command::vel), static_cast<int>(std::lround(command.vel_mm_s)), {}});
    simulation_.command({static_cast<std::uint8_t>(pioneer::Command::rvel),
                         static_cast<int>(std::lround(geometry::rad_to_deg(command.rot_vel_rad_s))), {}});
  }
  // Runs the controller until its activity ends or `max_cycles` pass; the number of cycles.
  std::uint64_t run(robot::Controller& controller, std::uint64_t max_cycles) {
    std::uint64_t cycles = 0;
    while (controller.running() && cycles < max_cycles) {
      command(controller.cycle(advance()));
      for (const auto gripper : controller.take_gripper_commands())
        simulation_.command({static_cast<std::uint8_t>(pioneer::Command::gripper), static_cast<int>(robot::to_pioneer(gripper)), {}});
      ++cycles;
    }
    command({});
    return cycles;
  }

 private:
  sim::Simulation& simulation_;
  pioneer::SipInterpreter interpreter_;
  pioneer::RobotState sip_state_;
  behaviors::RobotState state_;
};

}  // namespace tino::test
