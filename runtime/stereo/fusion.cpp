#include "stereo/fusion.hpp"

#include <cmath>
#include <fmt/format.h>
#include <opencv2/core/hal/intrin.hpp>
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

// The same two rules on 4 columns at once, branch free: the rules are applied
// from the last to the first, each overriding the value chosen so far.
struct VectorRule {
  cv::v_float32x4 top_full, top_half, fine, coarse, low, mid, none;

  explicit VectorRule(Tops top, const FusionParams& p)
      : top_full(cv::v_setall_f32(top.full)),
        top_half(cv::v_setall_f32(top.half)),
        fine(cv::v_setall_f32(p.fine_agreement)),
        coarse(cv::v_setall_f32(p.coarse_agreement)),
        low(cv::v_setall_f32(p.low_threshold)),
        mid(cv::v_setall_f32(p.mid_threshold)),
        none(cv::v_setall_f32(kInvalid)) {}

  cv::v_float32x4 consistent(cv::v_float32x4 f, cv::v_float32x4 h, cv::v_float32x4 q) const {
    const cv::v_float32x4 h_none = h != h, q_none = q != q;  // NaN
    const cv::v_float32x4 f_inside = f < top_full;
    const cv::v_float32x4 hq = cv::v_absdiff(h, q) <= coarse;
    cv::v_float32x4 v = cv::v_select(h_none & q_none, f, none);
    v = cv::v_select(q_none & (h >= top_full), h, v);
    v = cv::v_select(hq, q, v);
    v = cv::v_select(f_inside & (cv::v_absdiff(f, q) <= coarse), f, v);
    v = cv::v_select((h < top_half) & hq, h, v);
    return cv::v_select(f_inside & (cv::v_absdiff(f, h) <= fine), f, v);
  }
  cv::v_float32x4 thresholds(cv::v_float32x4 f, cv::v_float32x4 h, cv::v_float32x4 q) const {
    return cv::v_select(q > low, q, cv::v_select(h > mid, h, f));
  }
};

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
  const bool consistency = params.rule == FusionRule::consistency;
  const VectorRule rule(top, params);
  const cv::v_float32x4 two = cv::v_setall_f32(2.0f), four = cv::v_setall_f32(4.0f);
  out.create(full.size(), CV_32F);
  for (int r = 0; r < full.rows; ++r) {
    const float* fr = full.ptr<float>(r);
    const float* hr = half.ptr<float>(r);
    const float* qr = quarter.ptr<float>(r);
    float* o = out.ptr<float>(r);
    int c = 0;
    // 16 full-width columns = 8 half-width = 4 quarter-width: replicate the
    // coarse values in registers (zip with themselves) instead of expanding maps.
    for (; c + 16 <= w; c += 16) {
      cv::v_float32x4 q01, q23, q[4], h03, h47, h[4];
      const cv::v_float32x4 qv = cv::v_load(qr + c / 4) * four;
      cv::v_zip(qv, qv, q01, q23);
      cv::v_zip(q01, q01, q[0], q[1]);
      cv::v_zip(q23, q23, q[2], q[3]);
      h03 = cv::v_load(hr + c / 2) * two;
      h47 = cv::v_load(hr + c / 2 + 4) * two;
      cv::v_zip(h03, h03, h[0], h[1]);
      cv::v_zip(h47, h47, h[2], h[3]);
      for (int k = 0; k < 4; ++k) {
        const cv::v_float32x4 f = cv::v_load(fr + c + 4 * k);
        cv::v_store(o + c + 4 * k, consistency ? rule.consistent(f, h[k], q[k]) : rule.thresholds(f, h[k], q[k]));
      }
    }
    for (; c < w; ++c) {
      const float f = fr[c], h = 2.0f * hr[c / 2], q = 4.0f * qr[c / 4];  // NaN * k stays NaN
      o[c] = consistency ? consistent_value(f, h, q, top, params) : threshold_value(f, h, q, params);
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
