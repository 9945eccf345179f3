#include "stereo/disparity_score.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>
#include <vector>

#include "stereo/multires.hpp"
#include "stereo/types.hpp"

namespace tino::stereo {

std::string_view band_name(DisparityBand band) {
  switch (band) {
    case DisparityBand::far: return "far";
    case DisparityBand::mid: return "mid";
    case DisparityBand::near: return "near";
  }
  return "?";
}

ScoreParams ScoreParams::for_width(int width) {
  ScoreParams p;
  const float k = static_cast<float>(width) / 320.0f;
  p.mid_from *= k;
  p.near_from *= k;
  for (auto& t : p.tolerance) t *= k;
  p.inner_from_column = static_cast<int>(std::lround(p.inner_from_column * k));
  return p;
}

DisparityBand ScoreParams::band_of(float truth) const {
  if (truth < mid_from) return DisparityBand::far;
  return truth < near_from ? DisparityBand::mid : DisparityBand::near;
}

ScoreCounts& ScoreCounts::operator+=(const ScoreCounts& o) {
  truth += o.truth;
  valid += o.valid;
  correct += o.correct;
  bad += o.bad;
  gross += o.gross;
  return *this;
}

namespace {

void check_pair(const cv::Mat& disparity, const cv::Mat& truth) {
  if (disparity.type() != CV_32F || truth.type() != CV_32F || disparity.size() != truth.size())
    throw std::invalid_argument(fmt::format("score: a disparity map {}x{} and a truth {}x{}, both 32-bit float, "
                                            "are needed",
                                            disparity.cols, disparity.rows, truth.cols, truth.rows));
}

bool gross(float value, float truth, double limit) { return std::abs(truth / value - 1.0) > limit; }

}  // namespace

DisparityScore score_disparity(const cv::Mat& disparity, const cv::Mat& truth, const ScoreParams& params) {
  check_pair(disparity, truth);
  DisparityScore score;
  for (int r = 0; r < truth.rows; ++r) {
    const float* d = disparity.ptr<float>(r);
    const float* t = truth.ptr<float>(r);
    for (int c = 0; c < truth.cols; ++c) {
      if (!is_valid(t[c]) || t[c] <= 0.0f) continue;
      const auto band = params.band_of(t[c]);
      ScoreCounts one;
      one.truth = 1;
      if (is_valid(d[c])) {
        one.valid = 1;
        const bool within = std::abs(d[c] - t[c]) <= params.tolerance[static_cast<int>(band)];
        one.correct = within;
        one.bad = !within;
        one.gross = gross(d[c], t[c], params.gross_range_error);
      }
      score.bands[static_cast<int>(band)] += one;
      score.all += one;
      if (c >= params.inner_from_column) score.inner += one;
    }
  }
  return score;
}

DisparityScore score_range_lines(const cv::Mat& disparity, const cv::Mat& truth, const ScoreParams& params,
                                 int line_rows, double range_tolerance) {
  check_pair(disparity, truth);
  if (line_rows < 1) throw std::invalid_argument("score: line_rows must be at least 1");
  DisparityScore score;
  std::vector<float> known;
  for (int r0 = 0; r0 + line_rows <= truth.rows; r0 += line_rows) {
    const cv::Rect window(0, r0, truth.cols, line_rows);
    const DisparityLine line = sample_line(disparity(window), line_rows);
    for (int c = 0; c < truth.cols; ++c) {
      known.clear();
      for (int r = r0; r < r0 + line_rows; ++r)
        if (const float t = truth.at<float>(r, c); is_valid(t) && t > 0.0f) known.push_back(t);
      if (known.empty() || known.size() * 2 < static_cast<std::size_t>(line_rows)) continue;
      const auto mid = known.begin() + static_cast<std::ptrdiff_t>(known.size() / 2);
      std::nth_element(known.begin(), mid, known.end());
      const float t = *mid;
      const float d = line.disparity[c];
      ScoreCounts one;
      one.truth = 1;
      if (is_valid(d)) {
        one.valid = 1;
        one.correct = !gross(d, t, range_tolerance);
        one.bad = !one.correct;
        one.gross = gross(d, t, params.gross_range_error);
      }
      const auto band = params.band_of(t);
      score.bands[static_cast<int>(band)] += one;
      score.all += one;
      if (c >= params.inner_from_column) score.inner += one;
    }
  }
  return score;
}

}  // namespace tino::stereo
