#include "behaviors/detect_light.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "geometry/geometry.hpp"

namespace tino::behaviors {

using executor::Progress;
using executor::Tick;

DetectLight::DetectLight(const Lps& lps, FuzzyBlender& blender, const map::Room& room, DetectLightTuning tuning,
                         const StereoHead* camera)
    : lps_(lps), blender_(blender), room_(room), tuning_(tuning), camera_(camera) {}

Tick DetectLight::step() {
  if (++steps_ > tuning_.max_cycles)
    return {Progress::failed, false, fmt::format("DetectLight({}): no full turn after {} s", room_.name, tuning_.max_cycles / 10)};
  if (!room_.contains(lps_.pose().point()))
    return {Progress::failed, false, fmt::format("DetectLight({}): the robot is not in {}", room_.name, room_.name)};
  if (camera_) return by_camera();
  const auto level = lps_.light_level();
  if (!level) return {Progress::failed, false, "DetectLight: the robot reports no analog input (no photocell)"};
  if (lps_.cycle() != last_cycle_) {
    // One sample per SIP; the heading turned since the last one counts toward the revolution.
    last_cycle_ = lps_.cycle();
    if (started_) turned_rad_ += std::abs(geometry::normalise_angle(lps_.pose().th_rad - last_heading_));
    started_ = true;
    last_heading_ = lps_.pose().th_rad;
    brightest_ = std::max(brightest_, *level);
    if (brightest_ >= tuning_.on_threshold) return {Progress::succeeded, true, {}};
    if (turned_rad_ >= 2 * std::numbers::pi) return {Progress::succeeded, false, {}};
  }
  // Keep a point a quarter turn to the left in front of the robot: a steady turn on the spot.
  blender_.want_face(lps_.to_map({0, 1000}));
  return {};
}

Tick DetectLight::by_camera() {
  if (const std::string fault = camera_->fault(); !fault.empty())
    return {Progress::failed, false, fmt::format("DetectLight({}): {}", room_.name, fault)};
  if (camera_->scan_cycle() != last_image_ && camera_->scan_cycle() != 0) {
    last_image_ = camera_->scan_cycle();
    const LightSeen seen = camera_->light_seen();
    brightest_ = std::max(brightest_, camera_->brightness().value_or(0) / 255);
    agreeing_ = seen == LightSeen::unknown ? 0 : (last_seen_ == seen ? agreeing_ + 1 : 1);
    last_seen_ = seen;
    if (agreeing_ >= tuning_.agreeing_images) return {Progress::succeeded, seen == LightSeen::on, {}};
    if (seen != LightSeen::unknown) return {};  // one more look from here
  }
  // Ambiguous (or no image yet): look elsewhere in the room.
  blender_.want_face(lps_.to_map({0, 1000}));
  return {};
}

}  // namespace tino::behaviors
