#pragma once
// StereoBM's output convention, shared by both matchers: CV_16S disparities in
// 1/16 px, anything below 0 (minDisparity) meaning "no match".
#include <opencv2/core.hpp>

namespace tino::stereo {

/// CV_16S 1/16-px disparities to CV_32F pixels, NaN where negative; `out` is
/// reused when sized. Vectorised: at 320x120 a plain loop cost a tenth of the matcher.
void fixed_point_to_pixels(const cv::Mat& raw, cv::Mat& out);

}  // namespace tino::stereo
