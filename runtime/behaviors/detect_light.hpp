#pragma once
// DetectLight(room): is the room's light on? The robot, standing in the room,
// turns on the spot one full revolution while it samples its photocell (a
// forward-looking light sensor on the analog input); a reading above the
// threshold ends the turn early: the light is on. A robot with a camera
// would threshold the image's brightness the same way (kb/surveillance.kb).

#include <cstdint>
#include <string>

#include "behaviors/fuzzy_blender.hpp"
#include "behaviors/lps.hpp"
#include "executor/behavior_catalogue.hpp"

namespace tino::behaviors {

struct DetectLightTuning {
  double on_threshold = 0.5;    // of the photocell's range: a lamp in view reads ~0.9, darkness ~0.1
  int max_cycles = 300;         // 30 s of robot time for one revolution and the samples
};

class DetectLight final : public executor::RunningBehavior {
 public:
  DetectLight(const Lps& lps, FuzzyBlender& blender, const map::Room& room, DetectLightTuning tuning = {});
  executor::Tick step() override;
  double brightest() const { return brightest_; }

 private:
  const Lps& lps_;
  FuzzyBlender& blender_;
  const map::Room& room_;
  DetectLightTuning tuning_;
  int steps_ = 0;
  std::uint64_t last_cycle_ = 0;
  double last_heading_ = 0, turned_rad_ = 0;
  bool started_ = false;
  double brightest_ = 0;
};

}  // namespace tino::behaviors
