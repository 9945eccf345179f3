// The fusion rules and the pyramid's halving against plain restatements of
// what they are documented to do (fusion.hpp, multires.hpp), on random maps:
// the vector paths must not change a single value.
#include <doctest/doctest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "stereo/fusion.hpp"
#include "stereo/multires.hpp"

using namespace tino::stereo;

namespace {

// Random disparities of a level with range `nd`, a third invalid, some at the range's top.
cv::Mat random_level(int rows, int cols, int nd, std::mt19937& rng) {
  std::uniform_real_distribution<float> value(0.0f, static_cast<float>(nd - 1));
  std::uniform_int_distribution<int> kind(0, 5);
  cv::Mat m(rows, cols, CV_32F);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const int k = kind(rng);
      m.at<float>(r, c) = k < 2 ? kInvalid : k == 2 ? static_cast<float>(nd - 1) : value(rng);
    }
  return m;
}

bool same(float a, float b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

// fusion.hpp's seven steps, one by one.
float documented_consistency(float f, float h, float q, float f_top, float h_top, const FusionParams& p) {
  const bool fv = !std::isnan(f), hv = !std::isnan(h), qv = !std::isnan(q);
  if (fv && f < f_top && hv && std::abs(f - h) <= p.fine_agreement) return f;
  if (hv && h < h_top && qv && std::abs(h - q) <= p.coarse_agreement) return h;
  if (fv && f < f_top && qv && std::abs(f - q) <= p.coarse_agreement) return f;
  if (hv && qv && std::abs(h - q) <= p.coarse_agreement) return q;
  if (hv && !qv && h >= f_top) return h;
  if (!hv && !qv) return f;
  return std::nanf("");
}

float documented_thresholds(float f, float h, float q, const FusionParams& p) {
  if (!std::isnan(q) && q > p.low_threshold) return q;
  if (!std::isnan(h) && h > p.mid_threshold) return h;
  return f;
}

}  // namespace

TEST_CASE("fusion: both rules give, at every column, what their documentation says") {
  std::mt19937 rng(11);
  for (const int width : {320, 328, 100}) {  // 328 and 100: columns past the last block of 16
    // Coarse levels with a narrow range so that many values agree across levels.
    const std::array<int, 3> nd{16, 32, 16};
    const std::array<cv::Mat, 3> levels{random_level(7, width, nd[0], rng), random_level(7, width / 2, nd[1], rng),
                                        random_level(7, width / 4, nd[2], rng)};
    for (const auto rule : {FusionRule::consistency, FusionRule::thresholds}) {
      FusionParams p;
      p.rule = rule;
      p.coarse_agreement = 6.0f;  // wide, so that every step is reached
      cv::Mat fused;
      fuse_levels(levels, nd, p, fused);
      REQUIRE(fused.cols == width);
      int mismatches = 0, valid = 0;
      for (int r = 0; r < fused.rows; ++r)
        for (int c = 0; c < width; ++c) {
          const float f = levels[0].at<float>(r, c), h = 2 * levels[1].at<float>(r, c / 2),
                      q = 4 * levels[2].at<float>(r, c / 4);
          const float expected = rule == FusionRule::consistency ? documented_consistency(f, h, q, 15.0f, 62.0f, p)
                                                                 : documented_thresholds(f, h, q, p);
          mismatches += !same(fused.at<float>(r, c), expected);
          valid += !std::isnan(expected);
        }
      CHECK(mismatches == 0);
      CHECK(valid > width);  // the random maps exercise more than the "no value" step
    }
  }
  cv::Mat out;
  const cv::Mat full(4, 64, CV_32F, cv::Scalar(1)), half(4, 32, CV_32F, cv::Scalar(1)), wrong(4, 20, CV_32F);
  CHECK_THROWS_AS(fuse_levels({full, half, wrong}, {16, 32, 16}, {}, out), std::invalid_argument);
  CHECK_THROWS_AS(fuse_levels({full, half, cv::Mat(4, 16, CV_8U)}, {16, 32, 16}, {}, out), std::invalid_argument);
}

TEST_CASE("fusion: a level expanded to full width keeps NaN and scales the rest") {
  cv::Mat level(1, 2, CV_32F);
  level.at<float>(0, 0) = 3.5f;
  level.at<float>(0, 1) = kInvalid;
  const cv::Mat wide = to_full_width(level, 2, 8);
  REQUIRE(wide.cols == 8);
  for (int c = 0; c < 4; ++c) CHECK(wide.at<float>(0, c) == 14.0f);
  for (int c = 4; c < 8; ++c) CHECK(std::isnan(wide.at<float>(0, c)));
}

TEST_CASE("halving the width gives what cv::resize gives at a factor of 2") {
  std::mt19937 rng(5);
  for (const int width : {320, 160, 86}) {
    cv::Mat image(9, width, CV_8U);
    cv::randu(image, 0, 256);
    cv::Mat ours, theirs;
    halve_width(image, ours);
    cv::resize(image, theirs, cv::Size(width / 2, image.rows), 0, 0, cv::INTER_LINEAR);
    CHECK(cv::countNonZero(ours != theirs) == 0);
  }
  cv::Mat out;
  CHECK_THROWS_AS(halve_width(cv::Mat(4, 7, CV_8U), out), std::invalid_argument);
  CHECK_THROWS_AS(halve_width(cv::Mat(4, 8, CV_8UC3), out), std::invalid_argument);
}
