#pragma once
// The simulated robot: world, drive, sonar, odometry and simulated time. It
// implements what the protocol server needs (identity, commands, SIPs) and
// nothing of the wire; a future camera reads the same World and pose through
// this class without any change to the protocol server.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "geometry/geometry.hpp"
#include "pioneer/command.hpp"
#include "pioneer/robot_params.hpp"
#include "pioneer/simulator_packets.hpp"
#include "pioneer/sip.hpp"
#include "sim/diff_drive.hpp"
#include "sim/gripper_model.hpp"
#include "sim/photocell.hpp"
#include "sim/recorder.hpp"
#include "sim/scenario.hpp"
#include "sim/sonar_model.hpp"
#include "sim/world.hpp"

namespace tino::sim {

// The protocol server's view of a robot.
class RobotBackend {
 public:
  virtual ~RobotBackend() = default;
  virtual pioneer::RobotIdentity identity() const = 0;
  virtual void command(const pioneer::DecodedCommand& command) = 0;
  virtual pioneer::RawSip sip() = 0;
  // No client any more, or the client fell silent (watchdog): stop moving.
  virtual void halt() = 0;
  // What the server answers CONFIG, SIM_STAT and GRIPPERPACREQUEST with.
  virtual pioneer::RobotConfig config() const = 0;
  virtual pioneer::SimStat sim_stat() const = 0;
  virtual std::uint8_t gripper_switches() const = 0;
  // SIM_SET_POSE: move the robot in the world; its odometry does not notice.
  virtual void set_true_pose(const pioneer::TruePose& pose) = 0;
};

struct SimulationOptions {
  std::string robot_name = "tino-sim";
  std::optional<geometry::Pose> start;  // default: the map's first RobotHome, else the origin
  std::uint64_t seed = 1;
  SonarOptions sonar;
  std::string trace_path;
  // Odometry errors: systematic scale errors of the travelled distance and the
  // turned angle (0.02 = 2% too long), as wheel-diameter and wheel-base
  // mismatches cause. Zero: odometry is exact.
  double odometry_distance_error = 0;
  double odometry_turn_error = 0;
};

class Simulation final : public RobotBackend {
 public:
  static constexpr double kStepS = 0.01;   // physics step

  Simulation(World world, pioneer::RobotParams params, Scenario scenario, SimulationOptions options);

  pioneer::RobotIdentity identity() const override;
  void command(const pioneer::DecodedCommand& command) override;
  pioneer::RawSip sip() override;
  void halt() override { drive_.stop(); }
  pioneer::RobotConfig config() const override;
  pioneer::SimStat sim_stat() const override;
  std::uint8_t gripper_switches() const override;
  void set_true_pose(const pioneer::TruePose& pose) override;

  // Advances simulated time by one SIP cycle.
  void advance_cycle();
  double time_s() const { return steps_ * kStepS; }
  const DriveState& truth() const { return drive_.state(); }
  geometry::Pose odometry() const;
  const World& world() const { return world_; }
  const GripperModel& gripper() const { return gripper_; }
  const pioneer::RobotParams& params() const { return params_; }
  const Recorder& recorder() const { return recorder_; }
  bool sonar_on() const { return sonar_on_; }
  // The last sonar ranges sent (mm), one per transducer.
  const std::vector<double>& last_sonar() const { return last_sonar_; }

 private:
  void apply_scheduled_changes();
  void integrate_odometry(const geometry::Pose& before, const geometry::Pose& after);
  pioneer::RobotParams params_;
  World world_;
  Scenario scenario_;
  SimulationOptions options_;
  DiffDrive drive_;
  SonarModel sonar_;
  GripperModel gripper_;
  Recorder recorder_;
  geometry::Pose odometry_origin_;  // where the odometry was last zeroed, in the map
  geometry::Pose odometry_;  // integrated from the wheels' motion, with the errors
  std::uint64_t steps_ = 0;
  std::size_t next_door_change_ = 0, next_light_change_ = 0;
  bool sonar_on_ = true;
  std::vector<double> last_sonar_;
};

}  // namespace tino::sim
