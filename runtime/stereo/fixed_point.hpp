#pragma once
// StereoBM's output convention, shared by both matchers: CV_16S disparities in
// 1/16 px, anything below 0 (minDisparity) meaning "no match".
#include <cstdint>
#include <opencv2/core.hpp>

namespace tino::stereo {

/// One row of `count` 1/16-px disparities to pixels, NaN where negative.
void fixed_point_row_to_pixels(const int16_t* raw, int count, float* out);

/// CV_16S 1/16-px disparities to CV_32F pixels, NaN where negative; `out` is
/// reused when sized. Vectorised: at 320x120 a plain loop cost a tenth of the matcher.
void fixed_point_to_pixels(const cv::Mat& raw, cv::Mat& out);

}  // namespace tino::stereo
