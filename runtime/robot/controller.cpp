#include "robot/controller.hpp"

#include "behaviors/standard_vocabulary.hpp"
#include "geometry/geometry.hpp"

namespace tino::robot {

Controller::Controller(const map::Map& map, const behaviors::Vocabulary& vocabulary, behaviors::RobotBody body,
                       geometry::Pose start, executor::ExecutorHooks hooks, behaviors::BehaviorTuning tuning)
    : lps_(map, std::move(body), start),
      localiser_(map),
      catalogue_(vocabulary, lps_, blender_, tuning),
      executor_(catalogue_, std::move(hooks)) {}

Controller::Controller(const map::Map& map, behaviors::RobotBody body, geometry::Pose start,
                       executor::ExecutorHooks hooks, behaviors::BehaviorTuning tuning)
    : Controller(map, behaviors::standard_vocabulary(), std::move(body), start, std::move(hooks), tuning) {}

behaviors::MotionCommand Controller::cycle(const behaviors::RobotState& state) {
  lps_.update(state);
  if (localiser_.enabled()) lps_.relocate(localiser_.update(lps_));
  if (stereo_) {
    // After the relocation: the line's points are placed from the corrected pose.
    stereo_->begin_cycle(lps_.cycle());
    if (stereo_->fault().empty() && stereo_->scan_cycle() == lps_.cycle()) lps_.add_range_points(stereo_->range_points());
  }
  if (on_localised) on_localised(lps_);
  blender_.begin_cycle();
  executor_.step();
  return blender_.evaluate(lps_);
}

geometry::Pose home_pose(const map::Map& map) {
  if (const auto home = map.robot_home())
    return {home->x_mm, home->y_mm, geometry::deg_to_rad(home->th_deg)};
  return {};
}

}  // namespace tino::robot
