#pragma once
// DetectLight(room): is the room's light on? The robot, standing in the room,
// turns on the spot one full revolution while it samples its photocell (a
// forward-looking light sensor on the analog input); a reading above the
// threshold ends the turn early: the light is on. A robot with a stereo head
// reads its camera instead of the photocell (section 8.2's routine on the
// left image: mean grey and visible lamps): two images in a row that agree
// decide, and it turns only while the images are ambiguous. A camera that
// fails fails the behavior with its reason; it does not fall back silently.

#include <cstdint>
#include <optional>
#include <string>

#include "behaviors/fuzzy_blender.hpp"
#include "behaviors/lps.hpp"
#include "behaviors/stereo_head.hpp"
#include "executor/behavior_catalogue.hpp"

namespace tino::behaviors {

struct DetectLightTuning {
  double on_threshold = 0.5;    // of the photocell's range: a lamp in view reads ~0.9, darkness ~0.1
  int max_cycles = 300;         // 30 s of robot time for one revolution and the samples
  int agreeing_images = 2;      // with a camera: images in a row with the same verdict
};

class DetectLight final : public executor::RunningBehavior {
 public:
  // `camera` null: the photocell.
  DetectLight(const Lps& lps, FuzzyBlender& blender, const map::Room& room, DetectLightTuning tuning = {},
              const StereoHead* camera = nullptr);
  executor::Tick step() override;
  double brightest() const { return brightest_; }

 private:
  executor::Tick by_camera();
  const Lps& lps_;
  FuzzyBlender& blender_;
  const map::Room& room_;
  DetectLightTuning tuning_;
  const StereoHead* camera_;
  std::uint64_t last_image_ = 0;
  std::optional<LightSeen> last_seen_;
  int agreeing_ = 0;
  int steps_ = 0;
  std::uint64_t last_cycle_ = 0;
  double last_heading_ = 0, turned_rad_ = 0;
  bool started_ = false;
  double brightest_ = 0;
};

}  // namespace tino::behaviors
