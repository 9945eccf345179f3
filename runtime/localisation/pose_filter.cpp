#include "localisation/pose_filter.hpp"

#include <cmath>
#include <numbers>

#include <array>

#include <Eigen/Eigenvalues>

#include "geometry/geometry.hpp"
#include "localisation/beam_model.hpp"

namespace tino::localisation {

PoseFilter::PoseFilter(geometry::Pose start, FilterOptions options) : options_(options) {
  state_ << start.x_mm, start.y_mm, geometry::normalise_angle(start.th_rad), 1, 1;
  covariance_.setZero();
  covariance_.diagonal() << std::pow(options_.start_sigma_mm, 2), std::pow(options_.start_sigma_mm, 2),
      std::pow(options_.start_sigma_rad, 2), std::pow(options_.scale_sigma, 2), std::pow(options_.scale_sigma, 2);
}

void PoseFilter::predict(double distance_mm, double turn_rad) {
  const double theta = state_(2), distance_scale = state_(3), turn_scale = state_(4);
  const double distance = distance_scale * distance_mm, turn = turn_scale * turn_rad;
  const double mid = theta + turn / 2;
  const double c = std::cos(mid), s = std::sin(mid);
  state_(0) += distance * c;
  state_(1) += distance * s;
  state_(2) = geometry::normalise_angle(theta + turn);

  // Jacobians of the motion with respect to the state and to the wheels' readings.
  Covariance f = Covariance::Identity();
  f(0, 2) = -distance * s;
  f(1, 2) = distance * c;
  f(0, 3) = distance_mm * c;
  f(1, 3) = distance_mm * s;
  f(0, 4) = -distance * s * turn_rad / 2;
  f(1, 4) = distance * c * turn_rad / 2;
  f(2, 4) = turn_rad;
  Eigen::Matrix<double, 5, 2> g = Eigen::Matrix<double, 5, 2>::Zero();
  g(0, 0) = distance_scale * c;
  g(1, 0) = distance_scale * s;
  g(0, 1) = -distance * s * turn_scale / 2;
  g(1, 1) = distance * c * turn_scale / 2;
  g(2, 1) = turn_scale;
  Eigen::Matrix2d wheels = Eigen::Matrix2d::Zero();
  wheels(0, 0) = options_.distance_var_per_mm * std::abs(distance_mm);
  wheels(1, 1) = options_.turn_var_per_rad * std::abs(turn_rad) + options_.heading_var_per_mm * std::abs(distance_mm);
  covariance_ = f * covariance_ * f.transpose() + g * wheels * g.transpose();
  covariance_(3, 3) += options_.scale_drift_var;
  covariance_(4, 4) += options_.scale_drift_var;
}

LineInnovation PoseFilter::innovation(const Line& observed, const Eigen::Matrix2d& noise, const Line& wall) const {
  const double c = std::cos(wall.alpha_rad), s = std::sin(wall.alpha_rad);
  // The map line in the robot's frame; its normal is flipped when the robot
  // stands on the far side of the origin's foot, so that r stays positive.
  double alpha = wall.alpha_rad - state_(2);
  double r = wall.r_mm - (state_(0) * c + state_(1) * s);
  double sign = 1;
  if (r < 0) {
    alpha += std::numbers::pi;
    r = -r;
    sign = -1;
  }
  LineInnovation result;
  result.jacobian.setZero();
  result.jacobian(0, 2) = -1;
  result.jacobian(1, 0) = -sign * c;
  result.jacobian(1, 1) = -sign * s;
  result.innovation << geometry::normalise_angle(observed.alpha_rad - alpha), observed.r_mm - r;
  result.covariance = result.jacobian * covariance_ * result.jacobian.transpose() + noise;
  result.mahalanobis2 = result.innovation.dot(result.covariance.inverse() * result.innovation);
  return result;
}

std::optional<RangeInnovation> PoseFilter::innovation(const SonarReading& reading, double half_width_rad,
                                                      double noise, const map::Segment& wall) const {
  // The prediction captures one reference, so that std::function keeps it
  // in place: this runs for every echo of every cycle, and must not allocate.
  const struct Beam {
    const SonarReading& reading;
    double half_width_rad;
    const map::Segment& wall;
  } beam{reading, half_width_rad, wall};
  const auto predict_range = [&beam](const geometry::Pose& at) -> std::optional<double> {
    const double c = std::cos(at.th_rad), s = std::sin(at.th_rad);
    const map::Point sensor{at.x_mm + c * beam.reading.sensor.x - s * beam.reading.sensor.y,
                            at.y_mm + s * beam.reading.sensor.x + c * beam.reading.sensor.y};
    const auto seen = expected_return(sensor, at.th_rad + beam.reading.axis_rad, beam.half_width_rad, beam.wall);
    return seen ? std::optional(seen->range_mm) : std::nullopt;
  };
  return innovation(predict_range, reading.range_mm, noise);
}

std::optional<RangeInnovation> PoseFilter::innovation(
    const std::function<std::optional<double>(const geometry::Pose&)>& predict, double observed, double noise) const {
  const geometry::Pose at = pose();
  const auto predicted = predict(at);
  if (!predicted) return std::nullopt;
  // The beam model has corners (where the normal leaves the beam): a central
  // difference over a small step is its derivative almost everywhere.
  constexpr double kStepMm = 1, kStepRad = 1e-3;
  RangeInnovation result;
  result.jacobian.setZero();
  const std::array<std::pair<int, double>, 3> steps{{{0, kStepMm}, {1, kStepMm}, {2, kStepRad}}};
  for (const auto& [index, step] : steps) {
    double plus[3] = {at.x_mm, at.y_mm, at.th_rad}, minus[3] = {at.x_mm, at.y_mm, at.th_rad};
    plus[index] += step;
    minus[index] -= step;
    const auto up = predict({plus[0], plus[1], plus[2]}), down = predict({minus[0], minus[1], minus[2]});
    if (!up || !down) return std::nullopt;  // at the edge of what it predicts (a wall leaving the beam): no derivative to trust
    result.jacobian(0, index) = (*up - *down) / (2 * step);
  }
  result.innovation(0) = observed - *predicted;
  result.covariance = result.jacobian * covariance_ * result.jacobian.transpose();
  result.covariance(0, 0) += noise;
  result.mahalanobis2 = result.innovation(0) * result.innovation(0) / result.covariance(0, 0);
  return result;
}

void PoseFilter::shift_pose(map::Point by, const Eigen::Matrix2d& added) {
  state_(0) += by.x;
  state_(1) += by.y;
  covariance_.topLeftCorner<2, 2>() += added;
}

void PoseFilter::reset_pose(geometry::Pose pose, const Eigen::Matrix3d& covariance) {
  state_(0) = pose.x_mm;
  state_(1) = pose.y_mm;
  state_(2) = geometry::normalise_angle(pose.th_rad);
  covariance_.topRightCorner<3, 2>().setZero();
  covariance_.bottomLeftCorner<2, 3>().setZero();
  covariance_.topLeftCorner<3, 3>() = covariance;
}

double PoseFilter::position_sigma_mm() const {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> axes(covariance_.topLeftCorner<2, 2>());
  return std::sqrt(axes.eigenvalues().maxCoeff());
}

}  // namespace tino::localisation
