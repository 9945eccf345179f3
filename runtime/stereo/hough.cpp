#include "stereo/hough.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tino::stereo {

HoughAccumulator::HoughAccumulator(double rho_max, double rho_step, int theta_bins,
                                   double theta_min, double theta_span)
    : rho_max_(rho_max),
      rho_step_(rho_step),
      theta_min_(theta_min),
      theta_step_(theta_span / theta_bins),
      rho_bins_(static_cast<int>(std::ceil(2.0 * rho_max / rho_step))),
      theta_bins_(theta_bins),
      full_turn_(std::abs(theta_span - CV_PI) < 1e-9) {
  if (!(rho_max > 0) || !(rho_step > 0) || theta_bins <= 0 || !(theta_span > 0))
    throw std::invalid_argument("hough accumulator needs positive rho_max, rho_step and theta bins");
  cos_.resize(theta_bins_);
  sin_.resize(theta_bins_);
  for (int t = 0; t < theta_bins_; ++t) {
    cos_[t] = std::cos(theta_of(t));
    sin_[t] = std::sin(theta_of(t));
  }
  cells_.assign(static_cast<std::size_t>(rho_bins_) * theta_bins_, 0.0);
}

void HoughAccumulator::add(cv::Point2d p, double weight) {
  // The plumb-line search spends most of its time here: no floor(), no division.
  const double inv_step = 1.0 / rho_step_;
  const double limit = static_cast<double>(rho_bins_);
  double* row = cells_.data();
  for (int t = 0; t < theta_bins_; ++t, row += rho_bins_) {
    const double v = (p.x * cos_[t] + p.y * sin_[t] + rho_max_) * inv_step;
    if (v >= 0.0 && v < limit) row[static_cast<int>(v)] += weight;
  }
  total_ += weight;
}

void HoughAccumulator::clear() {
  std::fill(cells_.begin(), cells_.end(), 0.0);
  total_ = 0.0;
}

std::vector<HoughPeak> HoughAccumulator::peaks(std::size_t max_peaks, double min_votes,
                                               int rho_radius, int theta_radius) const {
  std::vector<HoughPeak> candidates;
  for (int t = 0; t < theta_bins_; ++t)
    for (int r = 0; r < rho_bins_; ++r) {
      const double v = cells_[index(r, t)];
      if (v >= min_votes) candidates.push_back({rho_of(r), theta_of(t), v, r, t});
    }
  std::sort(candidates.begin(), candidates.end(),
            [](const HoughPeak& a, const HoughPeak& b) { return a.votes > b.votes; });
  std::vector<HoughPeak> kept;
  auto near = [&](const HoughPeak& a, const HoughPeak& b) {
    int dt = std::abs(a.theta_bin - b.theta_bin);
    if (std::abs(a.rho_bin - b.rho_bin) <= rho_radius && dt <= theta_radius) return true;
    if (full_turn_ && theta_bins_ - dt <= theta_radius) {
      // Across the theta = 0 / pi seam the same line has the opposite rho.
      const int mirrored = rho_bins_ - 1 - b.rho_bin;
      return std::abs(a.rho_bin - mirrored) <= rho_radius;
    }
    return false;
  };
  for (const auto& c : candidates) {
    if (kept.size() >= max_peaks) break;
    if (std::none_of(kept.begin(), kept.end(), [&](const HoughPeak& k) { return near(k, c); }))
      kept.push_back(c);
  }
  return kept;
}

namespace {
template <class F>
void for_window(const HoughAccumulator& ht, const HoughPeak& line, double window_rho, F f) {
  const int radius = static_cast<int>(std::ceil(window_rho / ht.rho_step()));
  for (int r = std::max(0, line.rho_bin - radius);
       r <= std::min(ht.rho_bins() - 1, line.rho_bin + radius); ++r)
    f(ht.rho_of(r), ht.votes(r, line.theta_bin));
}
}  // namespace

double chi_hat(const HoughAccumulator& ht, const std::vector<HoughPeak>& lines, double window_rho) {
  double chi = 0.0;
  for (const auto& line : lines)
    for_window(ht, line, window_rho, [&](double rho, double votes) {
      const double d = line.rho - rho;
      chi += d * d * votes;
    });
  return chi;
}

double votes_in_windows(const HoughAccumulator& ht, const std::vector<HoughPeak>& lines,
                        double window_rho) {
  double n = 0.0;
  for (const auto& line : lines)
    for_window(ht, line, window_rho, [&](double, double votes) { n += votes; });
  return n;
}

}  // namespace tino::stereo
