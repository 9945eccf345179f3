#pragma once
// A (rho, theta) Hough accumulator over 2-D points, rho = x cos(theta) + y sin(theta),
// 0 <= theta < pi. The plumb-line calibration needs the accumulator itself
// (equation 7.3 reads the votes around each peak) and the corridor routine
// uses it on range points, so it is written here rather than taken from
// cv::HoughLines, which only returns the peaks.
#include <opencv2/core.hpp>
#include <vector>

namespace tino::stereo {

struct HoughPeak {
  double rho = 0.0;
  double theta = 0.0;
  double votes = 0.0;
  int rho_bin = 0;
  int theta_bin = 0;
};

class HoughAccumulator {
 public:
  /// rho covers [-rho_max, rho_max] in steps of rho_step; theta covers
  /// [theta_min, theta_min + theta_span) in theta_bins steps (default the whole [0, pi)).
  HoughAccumulator(double rho_max, double rho_step, int theta_bins, double theta_min = 0.0,
                   double theta_span = CV_PI);

  void add(cv::Point2d p, double weight = 1.0);
  /// Zero all votes (reuse without reallocating).
  void clear();
  void add(const std::vector<cv::Point2d>& points) {
    for (const auto& p : points) add(p);
  }

  int rho_bins() const { return rho_bins_; }
  int theta_bins() const { return theta_bins_; }
  double rho_of(int rho_bin) const { return -rho_max_ + (rho_bin + 0.5) * rho_step_; }
  double theta_of(int theta_bin) const { return theta_min_ + theta_bin * theta_step_; }
  double rho_step() const { return rho_step_; }
  double votes(int rho_bin, int theta_bin) const { return cells_[index(rho_bin, theta_bin)]; }
  double total_votes() const { return total_; }

  /// Local maxima with at least min_votes, strongest first; a peak suppresses
  /// weaker ones within +-rho_radius bins and +-theta_radius bins (theta wraps
  /// around with rho changing sign when the span is the whole half-turn).
  std::vector<HoughPeak> peaks(std::size_t max_peaks, double min_votes, int rho_radius,
                               int theta_radius) const;

 private:
  std::size_t index(int rho_bin, int theta_bin) const {
    return static_cast<std::size_t>(theta_bin) * static_cast<std::size_t>(rho_bins_) +
           static_cast<std::size_t>(rho_bin);
  }
  double rho_max_, rho_step_, theta_min_, theta_step_;
  int rho_bins_, theta_bins_;
  bool full_turn_;
  std::vector<double> cos_, sin_;
  std::vector<double> cells_;
  double total_ = 0.0;
};

/// Equation (7.3): chi_hat = sum_j sum_{rho in window_j} (rho_j - rho)^2 HT(rho, theta_j),
/// window_j = rho_j +- window_rho. The distortion measure of the plumb-line method.
double chi_hat(const HoughAccumulator& ht, const std::vector<HoughPeak>& lines, double window_rho);

/// Votes inside those same windows (to turn chi_hat into a mean squared distance).
double votes_in_windows(const HoughAccumulator& ht, const std::vector<HoughPeak>& lines,
                        double window_rho);

}  // namespace tino::stereo
