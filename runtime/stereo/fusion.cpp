#include "stereo/fusion.hpp"

#include <cmath>
#include <fmt/format.h>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "stereo/types.hpp"

namespace tino::stereo {

void FusionParams::validate() const {
  if (!(fine_agreement >= 0.0f) || !(coarse_agreement >= 0.0f))
    throw std::invalid_argument(fmt::format("fusion agreements must be >= 0 (got {} and {})", fine_agreement,
                                            coarse_agreement));
  if (rule == FusionRule::thresholds && (!(low_threshold > mid_threshold) || !(mid_threshold >= 0.0f)))
    throw std::invalid_argument(fmt::format("fusion thresholds must satisfy low ({}) > mid ({}) >= 0",
                                            low_threshold, mid_threshold));
}

namespace {

bool agree(float a, float b, float tolerance) { return std::abs(a - b) <= tolerance; }  // false if either is NaN

struct Tops {
  float full, half;  // largest value (full-width pixels) each level reports inside its range
};

float consistent_value(float f, float h, float q, Tops top, const FusionParams& p) {
  const bool f_inside = f < top.full;  // NaN compares false
  const bool h_inside = h < top.half;
  if (f_inside && agree(f, h, p.fine_agreement)) return f;
  if (h_inside && agree(h, q, p.coarse_agreement)) return h;
  if (f_inside && agree(f, q, p.coarse_agreement)) return f;
  if (agree(h, q, p.coarse_agreement)) return q;
  if (!is_valid(q) && h >= top.full) return h;
  if (!is_valid(h) && !is_valid(q)) return f;
  return kInvalid;
}

float threshold_value(float f, float h, float q, const FusionParams& p) {
  // NaN compares false, so an invalid coarse value falls through to the finer level.
  if (q > p.low_threshold) return q;
  if (h > p.mid_threshold) return h;
  return f;
}

}  // namespace

void fuse_levels(const std::array<cv::Mat, 3>& levels, const std::array<int, 3>& num_disparities,
                 const FusionParams& params, cv::Mat& out) {
  const cv::Mat &full = levels[0], &half = levels[1], &quarter = levels[2];
  for (const auto& m : levels)
    if (m.type() != CV_32F || m.rows != full.rows)
      throw std::invalid_argument("fusion: three CV_32F level maps with the same rows are needed");
  const int w = full.cols;
  if (half.cols != w / 2 || quarter.cols != w / 4 || w % 4 != 0)
    throw std::invalid_argument(fmt::format("fusion: level widths {}, {}, {} are not w, w/2, w/4 of a multiple of 4",
                                            w, half.cols, quarter.cols));
  const Tops top{static_cast<float>(num_disparities[0] - 1), 2.0f * static_cast<float>(num_disparities[1] - 1)};
  out.create(full.size(), CV_32F);
  for (int r = 0; r < full.rows; ++r) {
    const float* fr = full.ptr<float>(r);
    const float* hr = half.ptr<float>(r);
    const float* qr = quarter.ptr<float>(r);
    float* o = out.ptr<float>(r);
    for (int c = 0; c < w; ++c) {
      const float f = fr[c], h = 2.0f * hr[c / 2], q = 4.0f * qr[c / 4];  // NaN * k stays NaN
      o[c] = params.rule == FusionRule::consistency ? consistent_value(f, h, q, top, params)
                                                    : threshold_value(f, h, q, params);
    }
  }
}

cv::Mat to_full_width(const cv::Mat& level_map, int level, int full_width) {
  cv::Mat out;
  cv::resize(level_map, out, cv::Size(full_width, level_map.rows), 0, 0, cv::INTER_NEAREST);
  out *= static_cast<double>(1 << level);
  return out;
}

}  // namespace tino::stereo
