#pragma once
// The stereo head's height above the floor and its tilt, from the floor seen
// in one disparity map (the head's pose in the external calibration of section
// 7.3.3). For rectified cameras tilted down by tau at height h above a flat
// floor, a floor point seen at row y has disparity
//   d = (Tx cos(tau) / h) (y - cy) + Tx f sin(tau) / h,
// a line in (y, d) whatever the column ("v-disparity"): its slope a and its
// value b at the principal row give tan(tau) = b / (a f) and h = Tx cos(tau) / a.
#include <opencv2/core.hpp>
#include <optional>

#include "stereo/triangulation.hpp"

namespace tino::stereo {

struct HeadPoseParams {
  double inlier_px = 0.4;       ///< RANSAC band around the floor's disparity line
  int ransac_iterations = 400;
  int column_stride = 2;        ///< pixels used: every n-th column of the rows below the principal row
  double min_height_m = 0.05, max_height_m = 3.0;  ///< slopes outside these heights are not a floor
  int min_floor_pixels = 300;
  unsigned seed = 1;
};

struct HeadPose {
  double height_m = 0.0;
  double tilt_rad = 0.0;        ///< downward positive
  int floor_pixels = 0;         ///< the inliers of the fitted line
  double slope_px_per_row = 0.0, disparity_at_centre_px = 0.0;  ///< a and b above
};

/// From a disparity map (CV_32F, full-width pixels, NaN = none) of rectified
/// images whose principal row is `centre_y`, with the floor in view below it.
/// `geometry.disparity_offset` is subtracted first. nullopt when no line with
/// a floor's slope gathers min_floor_pixels. Throws std::invalid_argument on a
/// map of another type or a non-positive focal length or baseline.
std::optional<HeadPose> estimate_head_pose_from_floor(const cv::Mat& disparity, const StereoGeometry& geometry,
                                                      double centre_y, const HeadPoseParams& params = {});

}  // namespace tino::stereo
