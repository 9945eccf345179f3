#pragma once
// The aloe ground truth as a disparity map of the 320-wide pair
// (tests/data/stereo/aloeGT_320.png holds full-size, 1282-wide, pixels; 0 = unknown),
// and the plain bad-pixel rates the matcher tests compare two matchers by.
#include <cmath>
#include <opencv2/core.hpp>

#include "stereo/types.hpp"
#include "test_data.hpp"

namespace tino::stereo::testing {

inline constexpr double kAloeScale = 320.0 / 1282.0;

/// CV_32F, 320-wide pixels, NaN where the truth is unknown.
inline cv::Mat aloe_truth() {
  const cv::Mat gt = load_grey("aloeGT_320.png");
  cv::Mat truth(gt.size(), CV_32F);
  for (int r = 0; r < gt.rows; ++r)
    for (int c = 0; c < gt.cols; ++c) {
      const int g = gt.at<uchar>(r, c);
      truth.at<float>(r, c) = g == 0 ? kInvalid : static_cast<float>(g * kAloeScale);
    }
  return truth;
}

struct Score {
  double bad1 = 0, bad2 = 0;  // among valid estimates with known ground truth
  double density = 0;         // valid estimates / known ground truth
  double near_density = 0;    // same, where the true disparity exceeds near_px (near objects)
};

/// `scale` turns ground-truth values (aloeGT_320.png) into the map's pixels.
inline Score score(const cv::Mat& disparity, const cv::Mat& gt_full_px, double scale, double near_px) {
  Score s;
  long known = 0, valid = 0, bad1 = 0, bad2 = 0, near_known = 0, near_valid = 0;
  for (int r = 0; r < disparity.rows; ++r)
    for (int c = 0; c < disparity.cols; ++c) {
      const int g = gt_full_px.at<uchar>(r, c);
      if (g == 0) continue;
      const double truth = g * scale;
      const float d = disparity.at<float>(r, c);
      ++known;
      const bool is_near = truth > near_px;
      near_known += is_near;
      if (!is_valid(d)) continue;
      ++valid;
      near_valid += is_near;
      const double e = std::abs(d - truth);
      bad1 += e > 1.0;
      bad2 += e > 2.0;
    }
  s.bad1 = static_cast<double>(bad1) / static_cast<double>(valid);
  s.bad2 = static_cast<double>(bad2) / static_cast<double>(valid);
  s.density = static_cast<double>(valid) / static_cast<double>(known);
  s.near_density = static_cast<double>(near_valid) / static_cast<double>(near_known);
  return s;
}

}  // namespace tino::stereo::testing
