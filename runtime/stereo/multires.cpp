#include "stereo/multires.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

#include "stereo/fixed_point.hpp"
#include "stereo/types.hpp"

namespace tino::stereo {

void MultiresParams::validate() const {
  for (std::size_t i = 0; i < levels.size(); ++i) {
    const auto& l = levels[i];
    if (l.num_disparities <= 0 || l.num_disparities % 16 != 0)
      throw std::invalid_argument(fmt::format(
          "level {}: num_disparities {} is not a positive multiple of 16 (StereoBM's rule)", i,
          l.num_disparities));
    if (l.block_size < 5 || l.block_size > 255 || l.block_size % 2 == 0)
      throw std::invalid_argument(
          fmt::format("level {}: block_size {} must be odd and in 5..255", i, l.block_size));
  }
  if (matcher == Matcher::sad)
    for (std::size_t i = 0; i < levels.size(); ++i)
      if (levels[i].num_disparities > 64 || levels[i].block_size > 21)
        throw std::invalid_argument(fmt::format(
            "level {}: the SAD matcher takes up to 64 disparities and blocks up to 21 (got {} and {})", i,
            levels[i].num_disparities, levels[i].block_size));
  fusion.validate();
  if (line_rows < 1) throw std::invalid_argument("line_rows must be at least 1");
  if (band_rows < 0) throw std::invalid_argument("band_rows must be >= 0");
}

int MultiresParams::largest_disparity() const {
  int reach = 0;
  for (std::size_t k = 0; k < levels.size(); ++k) reach = std::max(reach, levels[k].num_disparities << k);
  return reach;
}

int MultiresParams::smallest_width() const {
  // Each level's image must hold its search range plus a block.
  int width = 0;
  for (std::size_t k = 0; k < levels.size(); ++k)
    width = std::max(width, (levels[k].num_disparities + levels[k].block_size) << k);
  return (width + 3) / 4 * 4;
}

namespace {
cv::Ptr<cv::StereoBM> make_bm(const LevelParams& level, const MultiresParams& common) {
  auto bm = cv::StereoBM::create(level.num_disparities, level.block_size);
  bm->setTextureThreshold(common.texture_threshold);
  bm->setUniquenessRatio(common.uniqueness_ratio);
  bm->setSpeckleWindowSize(common.speckle_window);
  bm->setSpeckleRange(common.speckle_range);
  bm->setDisp12MaxDiff(common.left_right_max_diff);
  return bm;
}

}  // namespace

cv::Mat match_stereo_bm(const cv::Mat& left, const cv::Mat& right, const LevelParams& level,
                        const MultiresParams& common) {
  cv::Mat raw, out;
  make_bm(level, common)->compute(left, right, raw);
  fixed_point_to_pixels(raw, out);
  return out;
}

BlockMatcher::BlockMatcher(const LevelParams& level, const MultiresParams& common) {
  if (common.matcher == MultiresParams::Matcher::sad) {
    sad_.emplace(level, common);
  } else {
    bm_ = make_bm(level, common);
    // StereoBM reports a minimum at the last disparity without sub-pixel fit.
    if (common.reject_range_end) range_end_raw_ = (level.num_disparities - 1) * 16;
  }
}

void BlockMatcher::compute(const cv::Mat& left, const cv::Mat& right, cv::Mat& out) {
  if (sad_) {
    sad_->compute(left, right, out);
    return;
  }
  bm_->compute(left, right, raw_);
  if (range_end_raw_ >= 0) raw_.setTo(-16, raw_ == range_end_raw_);
  fixed_point_to_pixels(raw_, out);
}

cv::Mat match_disparities(const cv::Mat& left, const cv::Mat& right, const LevelParams& level,
                          const MultiresParams& common) {
  cv::Mat out;
  BlockMatcher(level, common).compute(left, right, out);
  return out;
}

// cv::resize(INTER_LINEAR) samples midway between two columns at an exact
// factor of 2, which is this average; this costs a quarter of it on these small images.
void halve_width(const cv::Mat& img, cv::Mat& out) {
  if (img.type() != CV_8UC1 || img.cols % 2 != 0 || (!img.empty() && img.data == out.data))
    throw std::invalid_argument("halve_width: an 8-bit grey image of even width, not the output itself");
  const int w = img.cols / 2;
  out.create(img.rows, w, CV_8U);
  for (int r = 0; r < img.rows; ++r) {
    const uchar* in = img.ptr(r);
    uchar* o = out.ptr(r);
    int x = 0;
    for (; x + 16 <= w; x += 16) {
      cv::v_uint8x16 even, odd;
      cv::v_load_deinterleave(in + 2 * x, even, odd);
      cv::v_uint16x8 e0, e1, o0, o1;
      cv::v_expand(even, e0, e1);
      cv::v_expand(odd, o0, o1);
      cv::v_store(o + x, cv::v_rshr_pack<1>(e0 + o0, e1 + o1));  // (a + b + 1) >> 1
    }
    for (; x < w; ++x) o[x] = static_cast<uchar>((in[2 * x] + in[2 * x + 1] + 1) / 2);
  }
}

DisparityLine sample_line(const cv::Mat& map, int rows) {
  DisparityLine line;
  line.image_width = map.cols;
  line.disparity.assign(map.cols, kInvalid);
  const int r0 = std::max(0, map.rows / 2 - rows / 2);
  const int r1 = std::min(map.rows, r0 + rows);
  const std::size_t n_rows = static_cast<std::size_t>(std::max(0, r1 - r0));
  // A handful of rows: their values fit on the stack, and an insertion sort
  // beats nth_element and its allocations (this runs once per frame per column).
  constexpr std::size_t kStackRows = 16;
  std::array<float, kStackRows> stack_values{};
  std::vector<float> heap_values(n_rows > kStackRows ? n_rows : 0);
  float* values = n_rows > kStackRows ? heap_values.data() : stack_values.data();
  for (int c = 0; c < map.cols; ++c) {
    std::size_t n = 0;
    for (int r = r0; r < r1; ++r) {
      const float v = map.ptr<float>(r)[c];
      if (!is_valid(v)) continue;
      std::size_t i = n++;
      for (; i > 0 && values[i - 1] > v; --i) values[i] = values[i - 1];
      values[i] = v;
    }
    // A majority of the rows must agree on a match, so one stray row does not make a reading.
    if (n == 0 || n * 2 < n_rows) continue;
    line.disparity[c] = values[n / 2];
  }
  return line;
}

namespace {
const MultiresParams& validated(const MultiresParams& p) {
  p.validate();
  return p;
}
}  // namespace

MultiresStereo::MultiresStereo(MultiresParams params)
    : params_(validated(params)),
      matchers_{BlockMatcher(params_.levels[0], params_), BlockMatcher(params_.levels[1], params_),
                BlockMatcher(params_.levels[2], params_)} {}

MultiresResult MultiresStereo::compute(const cv::Mat& left, const cv::Mat& right) {
  MultiresResult result;
  compute_into(left, right, result);
  return result;
}

void MultiresStereo::compute_into(const cv::Mat& left_in, const cv::Mat& right_in, MultiresResult& result) {
  if (left_in.empty() || right_in.empty()) throw std::invalid_argument("empty stereo image");
  if (left_in.size() != right_in.size())
    throw std::invalid_argument(fmt::format("stereo images differ in size: {}x{} and {}x{}",
                                            left_in.cols, left_in.rows, right_in.cols,
                                            right_in.rows));
  if (left_in.type() != CV_8UC1 || right_in.type() != CV_8UC1)
    throw std::invalid_argument("stereo images must be 8-bit grey");
  const int needed = params_.smallest_width();
  if (left_in.cols < needed || left_in.cols % 4 != 0)
    throw std::invalid_argument(fmt::format(
        "image width {} must be a multiple of 4 and at least {} for these levels", left_in.cols,
        needed));
  cv::Mat left = left_in, right = right_in;
  if (params_.band_rows > 0 && params_.band_rows < left_in.rows) {
    const cv::Rect band(0, (left_in.rows - params_.band_rows) / 2, left_in.cols, params_.band_rows);
    left = left_in(band);
    right = right_in(band);
  }

  left_levels_[0] = left;
  right_levels_[0] = right;
  for (int level = 0; level < 3; ++level) {
    if (level > 0) {
      halve_width(left_levels_[level - 1], left_levels_[level]);
      halve_width(right_levels_[level - 1], right_levels_[level]);
    }
    matchers_[level].compute(left_levels_[level], right_levels_[level], result.level_maps[level]);
  }
  // Rows nearer the edge than every level's half block have no value at any
  // level, so no fused value either: on the 24-row band a third of the rows.
  int border = left.rows;
  for (const auto& level : params_.levels) border = std::min(border, level.block_size / 2);
  const cv::Range inner(std::min(border, left.rows), std::max(border, left.rows - border));
  result.fused.create(left.size(), CV_32F);
  for (int r = 0; r < left.rows; ++r)
    if (r < inner.start || r >= inner.end) std::fill_n(result.fused.ptr<float>(r), left.cols, kInvalid);
  if (!inner.empty()) {
    const std::array<cv::Mat, 3> inner_maps{result.level_maps[0].rowRange(inner), result.level_maps[1].rowRange(inner),
                                            result.level_maps[2].rowRange(inner)};
    cv::Mat fused_inner = result.fused.rowRange(inner);
    fuse_levels(inner_maps,
                {params_.levels[0].num_disparities, params_.levels[1].num_disparities, params_.levels[2].num_disparities},
                params_.fusion, fused_inner);
  }
  result.fused_line = sample_line(result.fused, params_.line_rows);
}

}  // namespace tino::stereo
