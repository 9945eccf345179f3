#include "stereo/triangulation.hpp"

#include <cmath>
#include <stdexcept>

namespace tino::stereo {

void StereoGeometry::validate() const {
  if (!(focal_px > 0.0)) throw std::invalid_argument("stereo geometry: focal length must be > 0");
  if (!(baseline_m > 0.0)) throw std::invalid_argument("stereo geometry: baseline must be > 0");
  if (!(min_disparity > 0.0))
    throw std::invalid_argument("stereo geometry: min_disparity must be > 0");
}

double disparity_for_depth(const StereoGeometry& g, double z) {
  return g.baseline_m * g.focal_px / z + g.disparity_offset;
}

RangeLine triangulate(const DisparityLine& line, const StereoGeometry& g) {
  g.validate();
  RangeLine out;
  out.samples.resize(line.disparity.size());
  const double c = std::cos(g.mount_pan), s = std::sin(g.mount_pan);
  for (std::size_t i = 0; i < line.disparity.size(); ++i) {
    RangeSample& sample = out.samples[i];
    sample.column = static_cast<int>(i);
    // The camera's lateral axis points right in the image; the robot's y points left.
    const double lateral = -(static_cast<double>(i) - g.centre_x) / g.focal_px;
    sample.angle = g.mount_pan + std::atan(lateral);
    const float d = line.disparity[i];
    if (!is_valid(d)) continue;
    const double dp = d - g.disparity_offset;
    if (dp < g.min_disparity) continue;
    const double z = g.baseline_m * g.focal_px / dp;
    const double xc = z, yc = lateral * z;  // camera frame, x forward, y left
    sample.x = g.mount_x + c * xc - s * yc;
    sample.y = g.mount_y + s * xc + c * yc;
    sample.angle = std::atan2(sample.y, sample.x);
    sample.distance = std::hypot(sample.x, sample.y);
    sample.valid = true;
  }
  return out;
}

}  // namespace tino::stereo
