#include "behaviors/stereo_perception.hpp"

#include <fmt/format.h>
#include <opencv2/core.hpp>

#include "stereo/sensing.hpp"

namespace tino::behaviors {

StereoPerception::StereoPerception(std::unique_ptr<stereo::FrameSource> source, stereo::StereoCalibration calibration)
    : source_(std::move(source)), sensor_(std::move(calibration)) {}

bool StereoPerception::update(std::uint64_t robot_cycle) {
  if (!fault_.empty()) return false;
  auto frame = source_->next();
  if (!frame) {
    const std::string why = source_->error();
    fault_ = why.empty() ? fmt::format("the camera ({}) gave no more frames", source_->describe()) : why;
    return false;
  }
  const auto& calibration = sensor_.calibration();
  const cv::Size expected(calibration.image_width, calibration.image_height);
  if (frame->left.size() != expected || frame->right.size() != expected) {
    fault_ = fmt::format("the camera ({}) sends {}x{} and {}x{} images; the calibration is for {}x{}", source_->describe(),
                         frame->left.cols, frame->left.rows, frame->right.cols, frame->right.rows, expected.width,
                         expected.height);
    return false;
  }
  reading_ = sensor_.process(*frame);
  const stereo::LightReport light = stereo::sense_light_on(frame->left);
  brightness_ = light.mean_brightness;
  light_ = light.state == stereo::SensedState::open_or_on  ? LightSeen::on
           : light.state == stereo::SensedState::closed_or_off ? LightSeen::off
                                                    : LightSeen::unknown;
  cycle_ = robot_cycle;
  return true;
}

DoorwayLook StereoPerception::look_through(Local jamb_a, Local jamb_b) const {
  DoorwayLook look;
  if (!reading_) return look;
  const stereo::DoorwayGeometry doorway{{jamb_a.x / 1000, jamb_a.y / 1000}, {jamb_b.x / 1000, jamb_b.y / 1000}};
  const stereo::DoorReport report = stereo::sense_door_open(reading_->range, doorway);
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

}  // namespace tino::behaviors
