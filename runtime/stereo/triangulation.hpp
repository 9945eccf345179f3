#pragma once
// Triangulation Z = Tx f / d' (section 7.3.3) of a fused disparity line into a
// range line in the robot frame.
#include "stereo/types.hpp"

namespace tino::stereo {

/// Geometry of the aligned, undistorted stereo head, and its pose on the robot.
struct StereoGeometry {
  double focal_px = 0.0;     ///< f, in pixels of the full-width image
  double baseline_m = 0.0;   ///< Tx
  double centre_x = 0.0;     ///< principal point column of the rectified images ((w-1)/2 after make_remap_tables)
  double disparity_offset = 0.0;  ///< delta_Tx: disparity of a point at infinity (d' = d - offset)
  double min_disparity = 0.5;     ///< d' below this is "too far to tell", kept invalid
  /// Left camera's optical centre in the robot frame and its pan (0 = looking along x).
  double mount_x = 0.0, mount_y = 0.0, mount_pan = 0.0;

  /// Throws std::invalid_argument if f or Tx are not positive.
  void validate() const;
};

/// One sample per column; invalid disparities stay invalid.
RangeLine triangulate(const DisparityLine& line, const StereoGeometry& geometry);

/// The disparity (full-width pixels) a point at depth z metres would have.
double disparity_for_depth(const StereoGeometry& geometry, double z);

}  // namespace tino::stereo
