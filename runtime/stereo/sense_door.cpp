#include "stereo/sensing.hpp"

#include <algorithm>
#include <cmath>

namespace tino::stereo {

DoorReport sense_door_open(const RangeLine& range, const DoorwayGeometry& door,
                           const DoorSensingParams& params) {
  DoorReport report;
  const cv::Point2d e = door.jamb_b - door.jamb_a;
  const double length = std::hypot(e.x, e.y);
  if (length <= 2.0 * params.clearance_m) return report;  // nothing left to look through
  const double u_min = params.clearance_m / length, u_max = 1.0 - u_min;
  for (const auto& s : range.samples) {
    // The ray from the robot along this column's bearing, against the door line.
    const cv::Point2d dir{std::cos(s.angle), std::sin(s.angle)};
    const double denom = dir.x * e.y - dir.y * e.x;
    if (std::abs(denom) < 1e-9) continue;
    const double t = (door.jamb_a.x * e.y - door.jamb_a.y * e.x) / denom;  // along the ray
    const double u = (door.jamb_a.x * dir.y - door.jamb_a.y * dir.x) / denom;  // along the door
    if (t <= 0.0 || u < u_min || u > u_max) continue;
    ++report.columns_in_doorway;
    if (!s.valid) {
      ++report.invalid;
      continue;
    }
    if (s.distance > t + params.beyond_margin_m)
      ++report.beyond;
    else if (std::abs(s.distance - t) <= params.on_line_tolerance_m)
      ++report.on_line;
    else
      ++report.in_front;  // an obstacle before the doorway, or a half-open leaf: no verdict
  }
  const int decided = report.beyond + report.on_line;
  const int seen = decided + report.in_front;
  if (report.columns_in_doorway == 0 || decided < params.min_readings) return report;
  const double coverage = static_cast<double>(seen) / report.columns_in_doorway;
  if (coverage < params.min_coverage) return report;
  const double open_share = static_cast<double>(report.beyond) / seen;
  const double closed_share = static_cast<double>(report.on_line) / seen;
  if (open_share >= params.decision_purity) {
    report.state = DoorState::open;
    report.confidence = open_share * std::min(1.0, coverage);
  } else if (closed_share >= params.decision_purity) {
    report.state = DoorState::closed;
    report.confidence = closed_share * std::min(1.0, coverage);
  } else {
    report.confidence = 0.0;
  }
  return report;
}

}  // namespace tino::stereo
