#pragma once
// The multiresolution correspondence of section 7.2: the same block matcher
// (cv::StereoBM, Konolige's SAD matcher, or our SadBlockMatcher) runs on the
// full-, half- and quarter-width pairs, and the three maps are fused into one
// full-width map (fusion.hpp: by consistency across the levels, or by the
// thesis's two thresholds).
#include <array>
#include <optional>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "stereo/fusion.hpp"
#include "stereo/sad_matcher.hpp"
#include "stereo/types.hpp"

namespace tino::stereo {

/// Settings of one resolution level. StereoBM only accepts numDisparities in
/// multiples of 16 and odd block sizes >= 5.
struct LevelParams {
  int num_disparities = 16;  ///< search range at this level's own resolution
  int block_size = 9;
};

struct MultiresParams {
  /// Levels 0 (full width), 1 (half width), 2 (quarter width). The thesis used
  /// 24/16/16; StereoBM takes multiples of 16 only. The default 16/32/16 lets
  /// the half level reach as far as the quarter one (64 full-width pixels, the
  /// thesis's nearest range), so that a near value can be confirmed by two
  /// levels (fusion.hpp); the quarter level's larger block (11, 44 full-width
  /// columns) steadies the values that only it and the half level confirm.
  /// Chosen on aloe by the criteria of issue 11 (docs/stereo.md); on a 320x120
  /// frame it costs the same as 16/16/16 (the per-pixel part of a SIMD matcher
  /// dominates), on the 24-row band about 5% more.
  std::array<LevelParams, 3> levels{{{16, 9}, {32, 9}, {16, 11}}};
  FusionParams fusion{};
  /// Rows of the fused map sampled into the disparity line (median of the
  /// valid values per column around the middle row; 1 = the thesis's single line).
  int line_rows = 5;
  /// Rows processed around the middle (the "horizontal portion" of section 7.4);
  /// 0 = the whole image.
  int band_rows = 0;
  int texture_threshold = 10;
  int uniqueness_ratio = 15;
  int speckle_window = 0;
  int speckle_range = 0;
  /// StereoBM's left-right check (pixels at the level's resolution); -1 = off.
  int left_right_max_diff = -1;
  /// Drop matches at the top of a level's search range (disparity
  /// num_disparities - 1): there the true disparity is usually beyond the
  /// range, and the fusion should take the coarser level's value instead.
  bool reject_range_end = false;
  /// The block matcher of every level: OpenCV's StereoBM or our SadBlockMatcher
  /// (the same algorithm and the same disparities, specialised for small
  /// frames; sad_matcher.hpp). SAD by default: the pipeline runs about 1.6x
  /// faster with it (bench_stereo_multires).
  enum class Matcher { stereo_bm, sad };
  Matcher matcher = Matcher::sad;

  /// Largest search range (full-width pixels) of the levels: the nearest range the pyramid sees.
  int largest_disparity() const;
  /// Narrowest image (a multiple of 4) every level can match.
  int smallest_width() const;
  /// Throws std::invalid_argument with a readable reason when StereoBM would refuse them.
  void validate() const;
};

struct MultiresResult {
  /// Each level's map at its own resolution (width w / 2^k) in its own pixels
  /// (CV_32F, NaN = invalid); to_full_width (fusion.hpp) expands one.
  std::array<cv::Mat, 3> level_maps;
  /// The fused map, w wide, in full-width pixels, and its disparity line.
  cv::Mat fused;
  DisparityLine fused_line;
};

/// Runs StereoBM once on a rectified grey pair and returns float disparities
/// (pixels, NaN = invalid). Used for the levels and for the single wide-range reference.
cv::Mat match_stereo_bm(const cv::Mat& left, const cv::Mat& right, const LevelParams& level,
                        const MultiresParams& common);

/// The pyramid's step: the width halved by averaging column pairs (rounded up,
/// as cv::resize INTER_LINEAR at a factor of 2), rows kept. CV_8UC1 of an even width.
void halve_width(const cv::Mat& image, cv::Mat& out);

/// Median of the valid values of `rows` rows around the middle, per column.
DisparityLine sample_line(const cv::Mat& disparity_map, int rows);

/// One block matcher (StereoBM or SadBlockMatcher, as `common.matcher` says)
/// kept across frames with its output buffers: internal buffers are then
/// allocated once, not per frame (fresh buffers cost page faults that, at
/// 320x120, outweigh the matching itself). Not thread-safe: one per thread.
class BlockMatcher {
 public:
  BlockMatcher(const LevelParams& level, const MultiresParams& common);
  /// Float disparities (pixels, NaN = invalid), written into `out` (reused when sized).
  void compute(const cv::Mat& left, const cv::Mat& right, cv::Mat& out);

 private:
  cv::Ptr<cv::StereoBM> bm_;
  std::optional<SadBlockMatcher> sad_;
  cv::Mat raw_;
  int range_end_raw_ = -1;  ///< StereoBM's value at the top of the range, dropped when >= 0
};

/// One run of the matcher `common.matcher` names (the single wide-range reference).
cv::Mat match_disparities(const cv::Mat& left, const cv::Mat& right, const LevelParams& level,
                          const MultiresParams& common);

class MultiresStereo {
 public:
  explicit MultiresStereo(MultiresParams params = {});
  /// left/right: rectified CV_8U grey images of the same size. Throws
  /// std::invalid_argument on empty, mismatched or too-narrow input.
  MultiresResult compute(const cv::Mat& left, const cv::Mat& right);
  /// The same into `out`, whose buffers are reused from frame to frame (the
  /// fast path: no allocation once the sizes are settled).
  void compute_into(const cv::Mat& left, const cv::Mat& right, MultiresResult& out);
  const MultiresParams& params() const { return params_; }

 private:
  MultiresParams params_;
  std::array<BlockMatcher, 3> matchers_;
  std::array<cv::Mat, 3> left_levels_, right_levels_;
};

}  // namespace tino::stereo
