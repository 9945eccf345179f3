#include "sim/sonar_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/geometry.hpp"

namespace tino::sim {
namespace {
}

SonarModel::SonarModel(pioneer::RobotParams params, SonarOptions options, std::uint64_t seed)
    : params_(std::move(params)), options_(options), rng_(seed) {}

double SonarModel::echo_probability(double incidence, bool smooth) const {
  const double deg = geometry::rad_to_deg(incidence);
  const double residual = smooth ? 0.0 : options_.residual_echo;
  if (deg <= options_.specular_start_deg) return 1;
  if (deg >= options_.specular_full_deg) return residual;
  const double t = (deg - options_.specular_start_deg) / (options_.specular_full_deg - options_.specular_start_deg);
  return 1 - t * (1 - residual);
}

std::vector<double> SonarModel::read(const World& world, const geometry::Pose& robot) {
  std::vector<double> ranges;
  ranges.reserve(params_.sonars.size());
  std::uniform_real_distribution<double> coin(0, 1);
  std::normal_distribution<double> gauss(0, 1);
  const double c = std::cos(robot.th_rad), s = std::sin(robot.th_rad);
  const double max_range = params_.max_sonar_range_mm;
  const int rays = std::max(1, options_.rays_per_beam);
  for (const auto& sonar : params_.sonars) {
    const Point origin{robot.x_mm + c * sonar.x_mm - s * sonar.y_mm, robot.y_mm + s * sonar.x_mm + c * sonar.y_mm};
    const double axis = robot.th_rad + geometry::deg_to_rad(sonar.heading_deg);
    double best = max_range;
    bool echo = false;
    for (int i = 0; i < rays; ++i) {
      const double offset = rays == 1 ? 0 : (-1 + 2.0 * i / (rays - 1)) * geometry::deg_to_rad(options_.beam_half_width_deg);
      const auto hit = world.cast_ray(origin, axis + offset, max_range);
      // The coin is tossed for every ray, hit or not, so that the random
      // stream (and so a seeded run) does not depend on the geometry.
      const double toss = coin(rng_);
      if (!hit || toss > echo_probability(hit->incidence_rad, hit->smooth)) continue;
      if (hit->distance_mm < best) { best = hit->distance_mm; echo = true; }
    }
    const double noise = gauss(rng_);
    if (echo) best += noise * (options_.noise_sigma_mm + options_.noise_sigma_fraction * best);
    ranges.push_back(std::clamp(best, options_.min_range_mm, max_range));
  }
  return ranges;
}

}  // namespace tino::sim
