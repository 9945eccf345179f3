#pragma once
// The pose estimate: an extended Kalman filter over the robot's map pose and
// the odometry's two scale factors (distance and turn). Odometry predicts;
// a wall seen by the sonars and matched to the map's corrects. Systematic
// odometry errors (a wheel diameter, the wheel base) are what drifts a
// Pioneer, so the filter learns them: after a few corrected turns, a turn of
// the wheels is turned into the right angle before any wall is seen again.

#include <functional>
#include <optional>

#include <Eigen/Core>
#include <Eigen/LU>

#include "behaviors/lps.hpp"
#include "geometry/geometry.hpp"
#include "localisation/map_walls.hpp"

namespace tino::localisation {

struct FilterOptions {
  double start_sigma_mm = 30;
  double start_sigma_rad = 0.01;       // about half a degree
  double scale_sigma = 0.06;           // each scale factor, at the start
  // Random odometry noise on top of the scale errors the filter learns:
  // variance per millimetre travelled and per radian turned.
  double distance_var_per_mm = 1.0;    // 32 mm (1 sigma) over 1 m
  double turn_var_per_rad = 4e-4;      // 1.1 degrees over a half turn
  double heading_var_per_mm = 2e-7;    // 0.8 degrees over 1 m
  double scale_drift_var = 1e-8;       // per cycle: the scales may change slowly
};

// A measurement against its prediction from the state: the innovation
// (observed - predicted), its covariance H P H' + R, the Jacobian H and the
// Mahalanobis distance that gates it.
template <int N>
struct Innovation {
  Eigen::Matrix<double, N, 1> innovation;
  Eigen::Matrix<double, N, N> covariance;
  Eigen::Matrix<double, N, 5> jacobian;
  double mahalanobis2 = 0;
};
using LineInnovation = Innovation<2>;   // a wall segment: (alpha, r) in the robot's frame
using RangeInnovation = Innovation<1>;  // one sonar echo: its range


class PoseFilter {
 public:
  using State = Eigen::Matrix<double, 5, 1>;        // x, y, theta, distance scale, turn scale
  using Covariance = Eigen::Matrix<double, 5, 5>;
  // One sonar reading, in the robot's frame.
  struct SonarReading {
    map::Point sensor;
    double axis_rad = 0;
    double range_mm = 0;
  };

  PoseFilter(geometry::Pose start, FilterOptions options = {});

  // The wheels report `distance_mm` along their mean heading and `turn_rad`.
  void predict(double distance_mm, double turn_rad);
  // `observed` is a line in the robot's frame with covariance `noise`
  // ((alpha, r) order), `wall` the map line it is taken for.
  LineInnovation innovation(const Line& observed, const Eigen::Matrix2d& noise, const Line& wall) const;
  // `reading` taken for an echo from `wall` (beam_model.hpp) with variance
  // `noise`; nothing when the wall is not in the beam.
  std::optional<RangeInnovation> innovation(const SonarReading& reading, double half_width_rad, double noise,
                                            const map::Segment& wall) const;
  // A measurement `observed` of any function of the pose (its Jacobian by
  // central differences), with variance `noise`; nothing when `predict` has
  // no value at the estimate or next to it.
  std::optional<RangeInnovation> innovation(const std::function<std::optional<double>(const geometry::Pose&)>& predict,
                                            double observed, double noise) const;
  template <int N>
  void correct(const Innovation<N>& innovation);
  // The pose moved by `by` (map frame) with `added` to its position's
  // covariance: a correction found outside the filter (along_recovery.hpp).
  void shift_pose(map::Point by, const Eigen::Matrix2d& added);
  // A relocalisation: the pose is `pose` with `covariance` (x, y, theta) and
  // independent of the odometry scales, which keep what they have learnt.
  void reset_pose(geometry::Pose pose, const Eigen::Matrix3d& covariance);

  geometry::Pose pose() const { return {state_(0), state_(1), state_(2)}; }
  const State& state() const { return state_; }
  const Covariance& covariance() const { return covariance_; }
  // One standard deviation of the position (the larger axis, mm) and the heading (rad).
  double position_sigma_mm() const;
  double heading_sigma_rad() const { return std::sqrt(covariance_(2, 2)); }

 private:
  FilterOptions options_;
  State state_;
  Covariance covariance_;
};

template <int N>
void PoseFilter::correct(const Innovation<N>& measured) {
  const Eigen::Matrix<double, 5, N> gain =
      covariance_ * measured.jacobian.transpose() * measured.covariance.inverse();
  state_ += gain * measured.innovation;
  state_(2) = geometry::normalise_angle(state_(2));
  // Joseph's form keeps the covariance symmetric and positive.
  const Covariance keep = Covariance::Identity() - gain * measured.jacobian;
  const Eigen::Matrix<double, N, N> noise =
      measured.covariance - measured.jacobian * covariance_ * measured.jacobian.transpose();
  covariance_ = keep * covariance_ * keep.transpose() + gain * noise * gain.transpose();
}

}  // namespace tino::localisation
