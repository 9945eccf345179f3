#include "behaviors/sense_door_stereo.hpp"

#include <cmath>

#include <fmt/format.h>

namespace tino::behaviors {

using executor::Progress;
using executor::Tick;

SenseDoorStereo::SenseDoorStereo(const Lps& lps, FuzzyBlender& blender, const StereoHead* head, const map::Door& door,
                                 StereoDoorTuning tuning)
    : lps_(lps), blender_(blender), head_(head), door_(door), tuning_(tuning) {}

Tick SenseDoorStereo::step() {
  auto failed = [&](std::string why) { return Tick{Progress::failed, false, fmt::format("SenseDoorStereo({}): {}", door_.name, why)}; };
  if (!head_) return failed("this robot has no stereo head (tino-robot --camera, tino-sim --camera-port)");
  if (const std::string fault = head_->fault(); !fault.empty()) return failed(fault);
  if (++steps_ > tuning_.max_cycles) {
    return failed(last_ ? fmt::format("no {} range lines agreed in {} s (last: {} of {} columns beyond, {} on the door line)",
                                      tuning_.agreeing_scans, tuning_.max_cycles / 10, last_->beyond, last_->columns,
                                      last_->on_line)
                        : fmt::format("no range line in {} s", tuning_.max_cycles / 10));
  }
  const map::Point gap = door_.gap.midpoint();
  if (const double away = lps_.distance_to(gap); away > tuning_.max_distance_mm)
    return failed(fmt::format("the door is {:.0f} mm away: too far to sense", away));
  // Face the gap, then read only when standing still and from a new range line.
  if (std::abs(lps_.bearing_to(gap)) > tuning_.facing_rad) {
    agreeing_ = 0;
    blender_.want_face(gap);
    return {};
  }
  if (std::abs(lps_.vel_mm_s()) > 30 || head_->scan_cycle() == last_scan_ ||
      head_->scan_cycle() + 1 < lps_.cycle())  // a stale line, from before the robot stood still
    return {};
  last_scan_ = head_->scan_cycle();
  const DoorwayLook look = head_->look_through(lps_.to_robot(door_.gap.a), lps_.to_robot(door_.gap.b));
  agreeing_ = (last_ && look.seen == last_->seen && look.seen != DoorSeen::unknown) ? agreeing_ + 1
              : look.seen != DoorSeen::unknown                                     ? 1
                                                                                   : 0;
  last_ = look;
  if (agreeing_ >= tuning_.agreeing_scans) return {Progress::succeeded, look.seen == DoorSeen::open, {}};
  return {};
}

}  // namespace tino::behaviors
