#pragma once
// SenseDoorStereo(door): is the door open, by stereo (thesis, sections 7.4.1
// and 8.1.2)? The robot turns until the doorway is well inside the head's
// field of view, stands still, and reads the range line through the gap:
// open when the ranges lie well beyond the door's line, closed when they lie
// on it. Unlike the sonar routine it needs no position square to the door;
// two range lines that agree decide. Fails with the reason when the robot
// has no stereo head, the head reports a fault, the door is too far, or no
// two range lines agree in time.

#include <cstdint>
#include <optional>
#include <string>

#include "behaviors/fuzzy_blender.hpp"
#include "behaviors/lps.hpp"
#include "behaviors/stereo_head.hpp"
#include "executor/behavior_catalogue.hpp"
#include "map/map.hpp"

namespace tino::behaviors {

struct StereoDoorTuning {
  double max_distance_mm = 4000;  // farther, the gap spans too few columns
  double facing_rad = 0.26;       // 15 degrees: the gap's middle this close to the optical axis
  int agreeing_scans = 2;         // range lines in a row with the same verdict
  int max_cycles = 150;           // 15 s of robot time
};

class SenseDoorStereo final : public executor::RunningBehavior {
 public:
  // `head` may be null: a robot without a camera (the behavior then fails, saying so).
  SenseDoorStereo(const Lps& lps, FuzzyBlender& blender, const StereoHead* head, const map::Door& door,
                  StereoDoorTuning tuning = {});
  executor::Tick step() override;
  // The verdicts read so far, for the tests and the trace.
  const std::optional<DoorwayLook>& last_look() const { return last_; }

 private:
  const Lps& lps_;
  FuzzyBlender& blender_;
  const StereoHead* head_;
  const map::Door& door_;
  StereoDoorTuning tuning_;
  int steps_ = 0;
  std::uint64_t last_scan_ = 0;
  int agreeing_ = 0;
  std::optional<DoorwayLook> last_;
};

}  // namespace tino::behaviors
