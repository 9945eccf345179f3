#pragma once
// One robot's runtime without I/O: the LPS, the fuzzy blender, the behavior
// vocabulary bound to them and the executor, advanced one cycle per robot
// state (one SIP).
// The caller owns the clock and the wire: the link runner (link_runner.hpp)
// feeds it SIPs from a Pioneer, a lock-step test feeds it a Simulation.

#include <cstdint>
#include <functional>

#include "activity/activity.hpp"
#include "behaviors/fuzzy_blender.hpp"
#include "behaviors/lps.hpp"
#include "behaviors/robot_state.hpp"
#include "behaviors/vocabulary.hpp"
#include "executor/robot_executor.hpp"
#include "geometry/geometry.hpp"
#include "localisation/localiser.hpp"
#include "geometry/geometry.hpp"
#include "map/map.hpp"

namespace tino::robot {

class Controller {
 public:
  // `map` and `vocabulary` must outlive the controller; `start` is the
  // robot's map pose where its odometry reads zero.
  Controller(const map::Map& map, const behaviors::Vocabulary& vocabulary, behaviors::RobotBody body,
             geometry::Pose start, executor::ExecutorHooks hooks = {}, behaviors::BehaviorTuning tuning = {});
  // With the standard vocabulary.
  Controller(const map::Map& map, behaviors::RobotBody body, geometry::Pose start, executor::ExecutorHooks hooks = {},
             behaviors::BehaviorTuning tuning = {});
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;

  void start(activity::Activity activity) { executor_.start(std::move(activity)); }
  // One cycle: the LPS takes the new state, the localiser corrects its pose
  // against the map, the stereo head's new range line (if any) joins the
  // LPS, the behaviors step and post their wishes, the blender turns them
  // into the velocities to send.
  behaviors::MotionCommand cycle(const behaviors::RobotState& state);
  // The GRIPPER commands the last cycle's behaviors asked for, to send after its velocities.
  std::vector<behaviors::GripperCommand> take_gripper_commands() { return catalogue_.gripper().take(); }
  bool running() const { return executor_.running(); }
  // The robot's stereo head (null: none); it must outlive the controller.
  // Each cycle takes up its newest range line into the LPS beside the sonar
  // echoes, and the stereo behaviors (SenseDoorStereo, DetectLight) read it.
  void attach_stereo(behaviors::StereoHead* head) {
    stereo_ = head;
    catalogue_.attach_stereo(head);
  }
  void stop_all() noexcept { executor_.stop_all(); }

  // Called every cycle once the pose is localised, before the behaviors
  // step: the KA state follows the robot (replan/replanner.hpp).
  std::function<void(const behaviors::Lps&)> on_localised;

  const behaviors::Lps& lps() const { return lps_; }
  const behaviors::FuzzyBlender& blender() const { return blender_; }
  const executor::RobotExecutor& executor() const { return executor_; }
  // On by default; switched off, the pose is odometry alone.
  localisation::Localiser& localiser() { return localiser_; }
  const localisation::Localiser& localiser() const { return localiser_; }

 private:
  behaviors::Lps lps_;
  localisation::Localiser localiser_;
  behaviors::FuzzyBlender blender_;
  behaviors::VocabularyCatalogue catalogue_;
  executor::RobotExecutor executor_;
  behaviors::StereoHead* stereo_ = nullptr;
};

// The map pose a robot starts from: the map's RobotHome, else the origin.
geometry::Pose home_pose(const map::Map& map);

}  // namespace tino::robot
