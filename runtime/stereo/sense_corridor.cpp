#include "stereo/sensing.hpp"

#include <cmath>

#include "stereo/hough.hpp"

namespace tino::stereo {

std::vector<cv::Point2d> panorama_points(const std::vector<RangeLine>& lines, double max_range) {
  std::vector<cv::Point2d> pts;
  for (const auto& line : lines)
    for (const auto& s : line.samples)
      if (s.valid && s.distance <= max_range) pts.emplace_back(s.x, s.y);
  return pts;
}

namespace {
// Mean rho of the points near a line: the accumulator's bin is only the first guess.
double refine_rho(const std::vector<cv::Point2d>& pts, double theta, double rho, double gate) {
  const double c = std::cos(theta), s = std::sin(theta);
  double sum = 0.0;
  int n = 0;
  for (const auto& p : pts) {
    const double r = p.x * c + p.y * s;
    if (std::abs(r - rho) <= gate) {
      sum += r;
      ++n;
    }
  }
  return n ? sum / n : rho;
}
}  // namespace

std::optional<CorridorEstimate> sense_corridor(const std::vector<cv::Point2d>& pts,
                                               const CorridorSensingParams& params) {
  if (pts.size() < static_cast<std::size_t>(2 * params.min_votes)) return std::nullopt;
  HoughAccumulator ht(params.max_range_m, params.rho_step_m, params.theta_bins);
  ht.add(pts);
  const auto peaks = ht.peaks(params.candidate_lines, params.min_votes, 3, 3);
  std::optional<CorridorEstimate> best;
  double best_score = 0.0;
  for (std::size_t i = 0; i < peaks.size(); ++i)
    for (std::size_t j = i + 1; j < peaks.size(); ++j) {
      double ti = peaks[i].theta, ri = peaks[i].rho, tj = peaks[j].theta, rj = peaks[j].rho;
      // Put both lines on one theta (a line at theta near pi is the same as theta - pi, -rho).
      if (std::abs(ti - tj) > CV_PI / 2) {
        if (tj > ti) {
          tj -= CV_PI;
          rj = -rj;
        } else {
          ti -= CV_PI;
          ri = -ri;
        }
      }
      if (std::abs(ti - tj) > params.parallel_tolerance_rad) continue;
      if (ri * rj >= 0.0) continue;  // both on one side of the robot: not a corridor around it
      const double theta = 0.5 * (ti + tj);
      const double gate = 2.0 * params.rho_step_m;
      ri = refine_rho(pts, theta, ri, gate);
      rj = refine_rho(pts, theta, rj, gate);
      const double width = std::abs(ri - rj);
      if (width < params.min_width_m || width > params.max_width_m) continue;
      const double score = std::min(peaks[i].votes, peaks[j].votes);
      if (score <= best_score) continue;
      best_score = score;
      CorridorEstimate est;
      est.width_m = width;
      double axis = theta + CV_PI / 2;  // the walls' direction
      while (axis > CV_PI / 2) axis -= CV_PI;
      while (axis <= -CV_PI / 2) axis += CV_PI;
      est.orientation_rad = axis;
      // Signed offsets along the left normal of the axis.
      const cv::Point2d left_normal{-std::sin(axis), std::cos(axis)};
      const cv::Point2d n{std::cos(theta), std::sin(theta)};
      const double sign = (left_normal.dot(n) >= 0) ? 1.0 : -1.0;
      const double oi = sign * ri, oj = sign * rj;
      const bool i_left = oi > oj;
      est.left_wall_m = i_left ? oi : oj;
      est.right_wall_m = i_left ? oj : oi;
      est.left_votes = static_cast<int>(i_left ? peaks[i].votes : peaks[j].votes);
      est.right_votes = static_cast<int>(i_left ? peaks[j].votes : peaks[i].votes);
      best = est;
    }
  return best;
}

}  // namespace tino::stereo
