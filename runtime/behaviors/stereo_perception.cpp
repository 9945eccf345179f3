#include "behaviors/stereo_perception.hpp"

#include <fmt/format.h>
#include <opencv2/core.hpp>

#include "stereo/sensing.hpp"

namespace tino::behaviors {

DoorwayLook look_through(const StereoPercept& percept, Local jamb_a, Local jamb_b) {
  DoorwayLook look;
  if (!percept.reading) return look;
  const stereo::DoorwayGeometry doorway{{jamb_a.x / 1000, jamb_a.y / 1000}, {jamb_b.x / 1000, jamb_b.y / 1000}};
  const stereo::DoorReport report = stereo::sense_door_open(percept.reading->range, doorway);
  look.seen = report.state == stereo::DoorState::open     ? DoorSeen::open
              : report.state == stereo::DoorState::closed ? DoorSeen::closed
                                                          : DoorSeen::unknown;
  look.columns = report.columns_in_doorway;
  look.beyond = report.beyond;
  look.on_line = report.on_line;
  look.in_front = report.in_front;
  look.invalid = report.invalid;
  look.confidence = report.confidence;
  return look;
}

StereoPerception::StereoPerception(std::unique_ptr<stereo::FrameSource> source, stereo::StereoCalibration calibration)
    : source_(std::move(source)), sensor_(std::move(calibration)) {}

bool StereoPerception::update(std::uint64_t robot_cycle) {
  if (!percept_.fault.empty()) return false;
  auto frame = source_->next();
  if (!frame) {
    const std::string why = source_->error();
    percept_.fault = why.empty() ? fmt::format("the camera ({}) gave no more frames", source_->describe()) : why;
    return false;
  }
  const auto& calibration = sensor_.calibration();
  const cv::Size expected(calibration.image_width, calibration.image_height);
  if (frame->left.size() != expected || frame->right.size() != expected) {
    percept_.fault = fmt::format("the camera ({}) sends {}x{} and {}x{} images; the calibration is for {}x{}",
                                 source_->describe(), frame->left.cols, frame->left.rows, frame->right.cols,
                                 frame->right.rows, expected.width, expected.height);
    return false;
  }
  percept_.reading = sensor_.process(*frame);
  percept_.points.clear();
  for (const stereo::RangeSample& sample : percept_.reading->range.samples)
    if (sample.valid) percept_.points.push_back({sample.x * 1000, sample.y * 1000});
  const stereo::LightReport light = stereo::sense_light_on(frame->left);
  percept_.brightness = light.mean_brightness;
  percept_.light = light.state == stereo::SensedState::open_or_on      ? LightSeen::on
                   : light.state == stereo::SensedState::closed_or_off ? LightSeen::off
                                                                       : LightSeen::unknown;
  cycle_ = robot_cycle;
  return true;
}

}  // namespace tino::behaviors
