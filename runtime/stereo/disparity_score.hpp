#pragma once
// Scores a disparity map against ground truth by the criteria of issue 11,
// section 3: pixels are put in bands by their true disparity (far, mid, near:
// the bands each pyramid level is responsible for), and a value counts as
// right when it is within the tolerance of the responsible level's
// resolution (1, 2, 4 px at 320 wide). Gross errors are judged in range,
// since that is what a robot acts on: Z = Tx f / d, so a value is more than
// 25% off in range when |truth / value - 1| > 0.25.
#include <array>
#include <opencv2/core.hpp>
#include <string_view>

namespace tino::stereo {

enum class DisparityBand { far, mid, near };
inline constexpr std::array<DisparityBand, 3> kDisparityBands{DisparityBand::far, DisparityBand::mid,
                                                              DisparityBand::near};
std::string_view band_name(DisparityBand band);

struct ScoreParams {
  /// Band limits and per-band tolerances, in pixels of the scored map.
  float mid_from = 16.0f;   ///< far: truth < mid_from
  float near_from = 32.0f;  ///< near: truth >= near_from
  std::array<float, 3> tolerance{1.0f, 2.0f, 4.0f};
  double gross_range_error = 0.25;
  /// Columns from here on make the "outside the border" figure (the 64-disparity
  /// run cannot match the first 63 + block/2 columns).
  int inner_from_column = 68;

  /// The figures, defined at 320 wide, scaled to a map `width` wide.
  static ScoreParams for_width(int width);
  DisparityBand band_of(float truth) const;
};

/// Counts over the pixels that have ground truth.
struct ScoreCounts {
  long truth = 0;    ///< pixels with ground truth
  long valid = 0;    ///< of those, with a value
  long correct = 0;  ///< with a value within the band's tolerance
  long bad = 0;      ///< with a value beyond it
  long gross = 0;    ///< with a value more than gross_range_error off in range

  /// A1: correct / truth (rejecting a pixel can never raise it).
  double coverage() const { return truth ? static_cast<double>(correct) / truth : 0.0; }
  /// A2: gross / valid.
  double gross_rate() const { return valid ? static_cast<double>(gross) / valid : 0.0; }
  /// A3: bad / valid.
  double bad_rate() const { return valid ? static_cast<double>(bad) / valid : 0.0; }
  double density() const { return truth ? static_cast<double>(valid) / truth : 0.0; }
  ScoreCounts& operator+=(const ScoreCounts& o);
};

struct DisparityScore {
  std::array<ScoreCounts, 3> bands;  ///< indexed by DisparityBand
  ScoreCounts all;
  ScoreCounts inner;  ///< columns >= inner_from_column
  const ScoreCounts& band(DisparityBand b) const { return bands[static_cast<int>(b)]; }
};

/// `disparity` and `truth`: CV_32F of the same size, NaN = none / unknown.
/// Throws std::invalid_argument when they do not match.
DisparityScore score_disparity(const cv::Mat& disparity, const cv::Mat& truth, const ScoreParams& params);

/// Range lines of the issue (median of `line_rows` rows, a majority of them
/// valid, as sample_line): one line per window of `line_rows` rows down the
/// whole map; a column's truth is the median of the window's known truths (a
/// majority of them known). `correct` counts columns within `range_tolerance`
/// of the true range; `truth`, `valid`, `gross` as for maps; `bad` = valid - correct.
DisparityScore score_range_lines(const cv::Mat& disparity, const cv::Mat& truth, const ScoreParams& params,
                                 int line_rows = 5, double range_tolerance = 0.05);

}  // namespace tino::stereo
