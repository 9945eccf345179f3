#pragma once
// A SAD block matcher with StereoBM's algorithm (x-Sobel prefilter clipped at
// 31, sum of absolute differences over a block, texture and uniqueness tests,
// sub-pixel by an equiangular fit, optional left-right check and speckle
// filter) written for the small images of the multiresolution pipeline:
// every buffer is kept from call to call, nothing is threaded, the block
// sums of a pixel's disparities slide along the row in SIMD registers
// (OpenCV's universal intrinsics), and accepting or rejecting a match takes
// no data-dependent branch. A 320x24 band at 16 disparities costs about
// 60 us against StereoBM's 110 (docs/stereo.md); at 64 disparities the two
// are equal. It can also reject matches at the top of the search range,
// which StereoBM reports as disparity num_disparities - 1: there the true
// disparity is usually beyond the range.
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace tino::stereo {

struct LevelParams;
struct MultiresParams;

class SadBlockMatcher {
 public:
  /// num_disparities: positive multiple of 16 up to 64; block_size odd, 5..21
  /// (costs of up to 441 differences of at most 62 stay within 15 bits). Throws std::invalid_argument.
  SadBlockMatcher(const LevelParams& level, const MultiresParams& common);
  /// left/right CV_8UC1 of the same size. `out`: CV_32F disparities in pixels,
  /// NaN where no match was accepted (as BlockMatcher::compute).
  void compute(const cv::Mat& left, const cv::Mat& right, cv::Mat& out);

 private:
  void prefilter(const cv::Mat& image, cv::Mat& out, bool mirrored);
  void match_row(int width, int16_t* disparity_row);

  int num_disparities_, block_size_, texture_threshold_, uniqueness_ratio_;
  int speckle_window_, speckle_range_, left_right_max_diff_;
  bool reject_range_end_;
  cv::Mat left_filtered_, right_flipped_;  ///< prefiltered; the right image mirrored
  cv::Mat raw_;                            ///< 1/16-px map, only for the speckle filter
  std::vector<uint8_t> filter_row_;        ///< one prefiltered row before mirroring
  std::vector<int16_t> row_;               ///< one matched row in 1/16 px
  std::vector<uint16_t> column_sums_;     ///< [x][d] over the block's rows
  std::vector<uint16_t> texture_columns_;  ///< per x, over the block's rows (at most 31 x 31)
  std::vector<uint16_t> right_best_cost_; ///< left-right check, per right column
  std::vector<int16_t> right_best_disparity_;
  cv::Mat speckle_buffer_;
};

}  // namespace tino::stereo
