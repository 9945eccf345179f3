#include "stereo/head_pose.hpp"

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "stereo/types.hpp"

namespace tino::stereo {
namespace {

struct RowDisparity {
  double row, disparity;  // row relative to the principal row
};

struct Line {
  double slope = 0, at_centre = 0;
  double at(double row) const { return slope * row + at_centre; }
};

// Least squares over the points within `band` of `line`; false if fewer than 2.
bool refit(const std::vector<RowDisparity>& points, double band, Line& line, int& inliers) {
  double n = 0, sy = 0, sd = 0, syy = 0, syd = 0;
  for (const auto& p : points) {
    if (std::abs(p.disparity - line.at(p.row)) > band) continue;
    n += 1, sy += p.row, sd += p.disparity, syy += p.row * p.row, syd += p.row * p.disparity;
  }
  const double det = n * syy - sy * sy;
  if (n < 2 || std::abs(det) < 1e-9) return false;
  line.slope = (n * syd - sy * sd) / det;
  line.at_centre = (sd - line.slope * sy) / n;
  inliers = static_cast<int>(n);
  return true;
}

}  // namespace

std::optional<HeadPose> estimate_head_pose_from_floor(const cv::Mat& disparity, const StereoGeometry& geometry,
                                                      double centre_y, const HeadPoseParams& params) {
  if (disparity.type() != CV_32F) throw std::invalid_argument("head pose: a CV_32F disparity map is needed");
  geometry.validate();
  std::vector<RowDisparity> points;
  for (int r = std::max(0, static_cast<int>(std::ceil(centre_y))); r < disparity.rows; ++r) {
    const float* row = disparity.ptr<float>(r);
    for (int c = 0; c < disparity.cols; c += std::max(1, params.column_stride))
      if (is_valid(row[c])) points.push_back({r - centre_y, row[c] - geometry.disparity_offset});
  }
  if (static_cast<int>(points.size()) < params.min_floor_pixels) return std::nullopt;

  // A floor's slope: Tx cos(tau) / h, for heights in the admitted range (cos(tau) ~ 1).
  const double min_slope = geometry.baseline_m / params.max_height_m;
  const double max_slope = geometry.baseline_m / params.min_height_m;
  std::mt19937 rng(params.seed);
  std::uniform_int_distribution<std::size_t> pick(0, points.size() - 1);
  Line best;
  int best_count = 0;
  for (int i = 0; i < params.ransac_iterations; ++i) {
    const RowDisparity& p = points[pick(rng)];
    const RowDisparity& q = points[pick(rng)];
    if (std::abs(p.row - q.row) < 8) continue;  // too close to tell a slope
    Line line;
    line.slope = (q.disparity - p.disparity) / (q.row - p.row);
    line.at_centre = p.disparity - line.slope * p.row;
    if (line.slope < min_slope || line.slope > max_slope) continue;
    int count = 0;
    for (const auto& point : points) count += std::abs(point.disparity - line.at(point.row)) <= params.inlier_px;
    if (count > best_count) best_count = count, best = line;
  }
  if (best_count < params.min_floor_pixels) return std::nullopt;
  // Two least-squares refits in the band: the sampled line is only as good as its two points.
  int inliers = best_count;
  for (int k = 0; k < 2; ++k)
    if (!refit(points, params.inlier_px, best, inliers)) return std::nullopt;
  if (best.slope < min_slope || best.slope > max_slope || inliers < params.min_floor_pixels) return std::nullopt;

  HeadPose pose;
  pose.tilt_rad = std::atan2(best.at_centre, best.slope * geometry.focal_px);
  pose.height_m = geometry.baseline_m * std::cos(pose.tilt_rad) / best.slope;
  pose.floor_pixels = inliers;
  pose.slope_px_per_row = best.slope;
  pose.disparity_at_centre_px = best.at_centre;
  return pose;
}

}  // namespace tino::stereo
