#pragma once
// The runtime's behavior catalogue: a KB binding's name and artifacts (as the
// generated code writes them, `FollowCorridor(Corridor1, Door4)`) resolved
// against the map to a running behavior over one LPS and one fuzzy blender.
//
//   FollowCorridor(corridor, door | corridor)   EnterDoor(door)   ExitDoor(door)
//   SenseDoor(door) (also SenseOpenDoor)        GoTo(place)       AvoidObstacles()
//   DetectLight(room)                           PickUp()          PutDown()

#include <string>
#include <vector>

#include "behaviors/behaviors.hpp"
#include "behaviors/gripper.hpp"
#include "executor/behavior_catalogue.hpp"

namespace tino::behaviors {

class Catalogue final : public executor::BehaviorCatalogue {
 public:
  Catalogue(const Lps& lps, FuzzyBlender& blender, BehaviorTuning tuning = {});

  // Throws std::invalid_argument: unknown name, wrong number of artifacts, an
  // artifact the map does not have, sensing asked of a behavior that does not sense.
  std::unique_ptr<executor::RunningBehavior> make(const activity::BehaviorRequest& request) override;

  static std::vector<std::string> names();
  // The GRIPPER commands PickUp and PutDown asked for, for the caller to send.
  GripperChannel& gripper() { return gripper_; }

 private:
  const Lps& lps_;
  FuzzyBlender& blender_;
  GripperChannel gripper_;
  BehaviorTuning tuning_;
};

}  // namespace tino::behaviors
