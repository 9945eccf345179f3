#pragma once
// External calibration of the stereo head (section 7.3.3) and the refinement
// from a straight surface (section 7.4). All work on undistorted images.
#include <opencv2/core.hpp>

#include "stereo/calibration_file.hpp"
#include "stereo/frame_source.hpp"
#include "stereo/lens.hpp"
#include "stereo/multires.hpp"

namespace tino::stereo {

struct AlignmentSearch {
  double max_shift_px = 4.0, shift_step_px = 0.25;
  double max_psi_rad = 0.02, psi_step_rad = 0.0025;
  LevelParams level{32, 9};
};

struct AlignmentResult {
  ImageAlignment alignment;
  double valid_fraction = 0.0;       ///< of the disparity map at the chosen alignment
  double valid_fraction_raw = 0.0;   ///< at no correction
};

/// Delta_Ty, then psi, chosen where the disparity map is most uniform: the
/// largest share of pixels StereoBM accepts (misaligned rows give noise that
/// its texture and uniqueness tests reject).
AlignmentResult estimate_alignment(const cv::Mat& left, const cv::Mat& right_undistorted,
                                   const MultiresParams& common = {}, const AlignmentSearch& search = {});

/// Delta_Tx: the disparity of a far object (region `far_region` of the left
/// image), which should be zero; subtracted before triangulation. Found with
/// a matcher that also searches negative disparities. When the far object's
/// distance is roughly known, its true disparity (baseline_x_focal / distance)
/// is discounted. nullopt if no match.
std::optional<double> estimate_disparity_offset(const cv::Mat& left, const cv::Mat& right,
                                                cv::Rect far_region, int block_size = 9,
                                                double far_distance_m = 0.0,
                                                double baseline_x_focal = 0.0);

struct StraightSurfaceResult {
  double k1_scale = 1.0;        ///< factor applied to both cameras' k1
  double residual_before_m = 0.0, residual_after_m = 0.0;  ///< rms distance of the range points to their line
};

/// Section 7.4's refinement: scale both lenses' k1 so that the range line of a
/// straight surface (a wall, a door) seen in `frame` is straightest. Updates
/// `calibration` in place. Throws std::invalid_argument if too few readings.
StraightSurfaceResult refine_from_straight_surface(const StereoFrame& frame, StereoCalibration& calibration,
                                                   double scale_range = 0.3);

}  // namespace tino::stereo
