#include "stereo/fixed_point.hpp"

#include <opencv2/core/hal/intrin.hpp>
#include <stdexcept>

#include "stereo/types.hpp"

namespace tino::stereo {

void fixed_point_row_to_pixels(const int16_t* src, int count, float* dst) {
  const cv::v_float32x4 sixteenth = cv::v_setall_f32(1.0f / 16.0f), none = cv::v_setall_f32(kInvalid);
  const cv::v_int32x4 zero = cv::v_setzero_s32();
  int c = 0;
  for (; c + 8 <= count; c += 8) {
    cv::v_int32x4 lo, hi;
    cv::v_expand(cv::v_load(src + c), lo, hi);
    // x / 16 and x * (1/16) are the same float: 1/16 is exact.
    cv::v_store(dst + c, cv::v_select(cv::v_reinterpret_as_f32(lo < zero), none, cv::v_cvt_f32(lo) * sixteenth));
    cv::v_store(dst + c + 4, cv::v_select(cv::v_reinterpret_as_f32(hi < zero), none, cv::v_cvt_f32(hi) * sixteenth));
  }
  for (; c < count; ++c) dst[c] = src[c] < 0 ? kInvalid : src[c] / 16.0f;
}

void fixed_point_to_pixels(const cv::Mat& raw, cv::Mat& out) {
  if (raw.type() != CV_16SC1) throw std::invalid_argument("fixed_point_to_pixels: a CV_16S map is needed");
  out.create(raw.size(), CV_32F);
  for (int r = 0; r < raw.rows; ++r) fixed_point_row_to_pixels(raw.ptr<int16_t>(r), raw.cols, out.ptr<float>(r));
}

}  // namespace tino::stereo
