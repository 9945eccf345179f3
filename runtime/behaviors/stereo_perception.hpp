#pragma once
// The stereo head of a robot program: frames from a FrameSource (tino-sim's
// camera stream, image files, V4L2 cameras) through the stereo pipeline
// (Fig. 7.5) into the range line the stereo behaviors and the LPS read.
// Library tino_stereo_behaviors: the only part of the behaviors that needs
// OpenCV. StereoPerception is updated by its caller (a lock-step test, one
// frame per cycle); PerceptionThread (perception_thread.hpp) runs one on a
// thread of its own beside the control cycle.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "behaviors/stereo_head.hpp"
#include "stereo/frame_source.hpp"
#include "stereo/range_sensor.hpp"

namespace tino::behaviors {

// What the head made of its newest frame: a value, so that a perception
// thread can hand it to the control cycle whole.
struct StereoPercept {
  std::optional<stereo::RangeReading> reading;  // robot frame, metres
  std::vector<Local> points;                    // its valid samples, robot frame, mm
  std::optional<double> brightness;
  LightSeen light = LightSeen::unknown;
  std::string fault;  // why there is no new reading ("" while the head works); it stays
};

// The newest range line read across the doorway between two jambs (robot frame, mm).
DoorwayLook look_through(const StereoPercept& percept, Local jamb_a, Local jamb_b);

class StereoPerception final : public StereoHead {
 public:
  StereoPerception(std::unique_ptr<stereo::FrameSource> source, stereo::StereoCalibration calibration);

  // Takes the source's next frame (blocking until it comes or the source
  // fails) and ranges it as the line of robot cycle `robot_cycle`. False,
  // with fault() saying why, when there is no frame or it cannot be used;
  // a fault stays (a camera that failed is not trusted again silently).
  bool update(std::uint64_t robot_cycle);
  const StereoPercept& percept() const { return percept_; }

  std::uint64_t scan_cycle() const override { return percept_.reading ? cycle_ : 0; }
  std::string fault() const override { return percept_.fault; }
  DoorwayLook look_through(Local jamb_a, Local jamb_b) const override {
    return behaviors::look_through(percept_, jamb_a, jamb_b);
  }
  std::optional<double> brightness() const override { return percept_.brightness; }
  LightSeen light_seen() const override { return percept_.light; }
  const std::vector<Local>& range_points() const override { return percept_.points; }
  // The newest range line (robot frame, metres), if any.
  const std::optional<stereo::RangeReading>& reading() const { return percept_.reading; }
  std::string describe() const { return source_->describe(); }

 private:
  std::unique_ptr<stereo::FrameSource> source_;
  stereo::StereoRangeSensor sensor_;
  StereoPercept percept_;
  std::uint64_t cycle_ = 0;
};

}  // namespace tino::behaviors
