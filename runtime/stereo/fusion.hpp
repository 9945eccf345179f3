#pragma once
// Fusion of the three levels of the multiresolution correspondence (section
// 7.2) into one full-width disparity map.
//
// Two rules. `thresholds` is the thesis's: the quarter-width value when it
// exceeds low_threshold, else the half-width one above mid_threshold, else the
// full-width one. On aloe it costs most of the accuracy (issue 11, section 3):
// a coarse level wins wherever it reports a large value, right or not, and a
// fine level is taken outside its range, where it can only report a wrong one.
//
// `consistency` (the default) trusts a level only inside its own range and
// only where the levels do not contradict each other:
//   1. the full-width value f, if below the top of its range and the
//      half-width value h agrees within fine_agreement;
//   2. else h, if below the top of its range and the quarter-width value q
//      agrees within coarse_agreement;
//   3. else f, if below its top and q agrees within coarse_agreement;
//   4. else q, if h agrees with it (h at the top of its range: q goes further);
//   5. else h alone (q invalid) if it lies beyond f's reach, where f cannot
//      contradict it;
//   6. else f alone (h and q invalid);
//   7. else no value.
// The finest confirmed level wins because it is the most precise (1, 2, 4 px
// at full width). A value at the top of a level's range is not trusted: there
// the matcher usually reports a true disparity beyond the range.
#include <array>
#include <opencv2/core.hpp>

namespace tino::stereo {

enum class FusionRule { consistency, thresholds };

struct FusionParams {
  FusionRule rule = FusionRule::consistency;
  /// Consistency: largest |f - h| and |h - q|, |f - q| (full-width pixels) for
  /// two levels to agree; 1 px is half a pixel at half width, 4 px one at quarter width.
  float fine_agreement = 1.0f;
  float coarse_agreement = 4.0f;
  /// Thresholds (full-width pixels), used by the `thresholds` rule only.
  float low_threshold = 30.0f;
  float mid_threshold = 15.0f;

  /// Throws std::invalid_argument with a readable reason.
  void validate() const;
};

/// `levels[k]`: the map of level k at its own resolution (width w / 2^k, the
/// same rows), CV_32F in that level's pixels, NaN = invalid. `num_disparities[k]`:
/// the level's search range. `out`: CV_32F, w wide, full-width pixels, NaN
/// where no value is taken (reused when sized). Throws std::invalid_argument
/// when the widths or rows do not fit.
void fuse_levels(const std::array<cv::Mat, 3>& levels, const std::array<int, 3>& num_disparities,
                 const FusionParams& params, cv::Mat& out);

/// A level's map replicated to `full_width` columns and scaled to full-width
/// pixels (NaN stays NaN): for scoring and display, not needed by the fusion.
cv::Mat to_full_width(const cv::Mat& level_map, int level, int full_width);

}  // namespace tino::stereo
