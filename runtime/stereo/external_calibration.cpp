#include "stereo/external_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

#include "stereo/range_sensor.hpp"

namespace tino::stereo {
namespace {

double valid_share(const cv::Mat& left, const cv::Mat& right, ImageAlignment a, const MultiresParams& common,
                   const LevelParams& level) {
  const RemapTables t = make_remap_tables(LensParams::ideal(right.cols, right.rows), right.size(), a);
  const cv::Mat d = match_stereo_bm(left, t.apply(right), level, common);
  int valid = 0;
  for (int r = 0; r < d.rows; ++r)
    for (int c = level.num_disparities + level.block_size; c < d.cols; ++c) valid += is_valid(d.at<float>(r, c));
  const int area = d.rows * std::max(1, d.cols - level.num_disparities - level.block_size);
  return static_cast<double>(valid) / area;
}

}  // namespace

AlignmentResult estimate_alignment(const cv::Mat& left, const cv::Mat& right, const MultiresParams& common,
                                   const AlignmentSearch& s) {
  if (left.empty() || left.size() != right.size())
    throw std::invalid_argument("alignment needs two images of the same size");
  AlignmentResult result;
  result.valid_fraction_raw = valid_share(left, right, {}, common, s.level);
  ImageAlignment best{};
  // A correction must beat no correction clearly: the share is noisy at the 0.1% level.
  constexpr double kMargin = 0.003;
  double best_share = result.valid_fraction_raw + kMargin;
  for (double dy = -s.max_shift_px; dy <= s.max_shift_px + 1e-9; dy += s.shift_step_px) {
    const double share = valid_share(left, right, {dy, 0.0}, common, s.level);
    if (share > best_share) {
      best_share = share;
      best = {dy, 0.0};
    }
  }
  best_share += kMargin;
  for (double psi = -s.max_psi_rad; psi <= s.max_psi_rad + 1e-12; psi += s.psi_step_rad) {
    const double share = valid_share(left, right, {best.delta_ty, psi}, common, s.level);
    if (share > best_share) {
      best_share = share;
      best.psi = psi;
    }
  }
  result.alignment = best;
  result.valid_fraction = valid_share(left, right, best, common, s.level);
  return result;
}

std::optional<double> estimate_disparity_offset(const cv::Mat& left, const cv::Mat& right, cv::Rect far,
                                                int block_size, double far_distance_m,
                                                double baseline_x_focal) {
  auto bm = cv::StereoBM::create(32, block_size);
  bm->setMinDisparity(-16);
  cv::Mat raw;
  bm->compute(left, right, raw);
  far &= cv::Rect(0, 0, raw.cols, raw.rows);
  std::vector<float> values;
  for (int r = far.y; r < far.y + far.height; ++r)
    for (int c = far.x; c < far.x + far.width; ++c) {
      const short v = raw.at<short>(r, c);
      if (v > (-16 - 1) * 16) values.push_back(v / 16.0f);
    }
  if (values.size() < 10) return std::nullopt;
  auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  const double known = far_distance_m > 0.0 ? baseline_x_focal / far_distance_m : 0.0;
  return *mid - known;
}

namespace {
double straightness_rms(const RangeLine& line, int* count) {
  std::vector<cv::Point2f> pts;
  for (const auto& s : line.samples)
    if (s.valid) pts.emplace_back(static_cast<float>(s.x), static_cast<float>(s.y));
  *count = static_cast<int>(pts.size());
  if (pts.size() < 10) return std::numeric_limits<double>::infinity();
  cv::Vec4f l;
  cv::fitLine(pts, l, cv::DIST_HUBER, 0, 0.01, 0.01);
  // Robust: the median squared distance, so that a few mismatches do not steer the refinement.
  std::vector<double> d2;
  for (const auto& p : pts) {
    const double d = (p.x - l[2]) * l[1] - (p.y - l[3]) * l[0];
    d2.push_back(d * d);
  }
  std::nth_element(d2.begin(), d2.begin() + static_cast<std::ptrdiff_t>(d2.size() / 2), d2.end());
  return std::sqrt(d2[d2.size() / 2]);
}
}  // namespace

StraightSurfaceResult refine_from_straight_surface(const StereoFrame& frame, StereoCalibration& calibration,
                                                   double scale_range) {
  const StereoCalibration base = calibration;
  auto residual = [&](double scale) {
    StereoCalibration c = base;
    c.left.k1 *= scale;
    c.right.k1 *= scale;
    int n = 0;
    const double r = straightness_rms(StereoRangeSensor(c).process(frame).range, &n);
    return r;
  };
  StraightSurfaceResult result;
  result.residual_before_m = residual(1.0);
  if (!std::isfinite(result.residual_before_m))
    throw std::invalid_argument("straight-surface refinement: too few range readings");
  // Golden-section search over the common scale of k1.
  double a = 1.0 - scale_range, b = 1.0 + scale_range;
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = residual(x1), f2 = residual(x2);
  for (int it = 0; it < 14; ++it) {
    if (f1 < f2) {
      b = x2; x2 = x1; f2 = f1; x1 = b - g * (b - a); f1 = residual(x1);
    } else {
      a = x1; x1 = x2; f1 = f2; x2 = a + g * (b - a); f2 = residual(x2);
    }
  }
  const double scale = f1 < f2 ? x1 : x2;
  const double after = std::min(f1, f2);
  if (after < result.residual_before_m) {
    result.k1_scale = scale;
    result.residual_after_m = after;
    calibration.left.k1 *= scale;
    calibration.right.k1 *= scale;
  } else {
    result.residual_after_m = result.residual_before_m;
  }
  return result;
}

}  // namespace tino::stereo
