#pragma once
// The stereo head of a robot program: frames from a FrameSource (tino-sim's
// camera stream, image files, V4L2 cameras) through the stereo pipeline
// (Fig. 7.5) into the range line the stereo behaviors read. Library
// tino_stereo_behaviors: the only part of the behaviors that needs OpenCV.

#include <memory>
#include <optional>

#include "behaviors/stereo_head.hpp"
#include "stereo/frame_source.hpp"
#include "stereo/range_sensor.hpp"

namespace tino::behaviors {

class StereoPerception final : public StereoHead {
 public:
  StereoPerception(std::unique_ptr<stereo::FrameSource> source, stereo::StereoCalibration calibration);

  // Takes the source's next frame (blocking until it comes or the source
  // fails) and ranges it as the line of robot cycle `robot_cycle`. False,
  // with fault() saying why, when there is no frame or it cannot be used;
  // a fault stays (a camera that failed is not trusted again silently).
  bool update(std::uint64_t robot_cycle);

  std::uint64_t scan_cycle() const override { return reading_ ? cycle_ : 0; }
  std::string fault() const override { return fault_; }
  DoorwayLook look_through(Local jamb_a, Local jamb_b) const override;
  std::optional<double> brightness() const override { return brightness_; }
  LightSeen light_seen() const override { return light_; }
  // The newest range line (robot frame, metres), if any.
  const std::optional<stereo::RangeReading>& reading() const { return reading_; }

 private:
  std::unique_ptr<stereo::FrameSource> source_;
  stereo::StereoRangeSensor sensor_;
  std::optional<stereo::RangeReading> reading_;
  std::optional<double> brightness_;
  LightSeen light_ = LightSeen::unknown;
  std::uint64_t cycle_ = 0;
  std::string fault_;
};

}  // namespace tino::behaviors
