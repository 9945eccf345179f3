#pragma once
// Sonar by ray casting: each transducer casts a fan of rays across its beam;
// a ray that meets a surface at a steep incidence returns no echo with a
// probability that grows with the angle (the specular reflection that makes
// sonar unreliable, thesis section 8.1.2); the nearest echoing ray gives the
// range, plus Gaussian noise. A seed makes a run repeatable.

#include <cstdint>
#include <random>
#include <vector>

#include "geometry/geometry.hpp"
#include "pioneer/robot_params.hpp"
#include "sim/diff_drive.hpp"
#include "sim/world.hpp"

namespace tino::sim {

struct SonarOptions {
  double beam_half_width_deg = 12.5;  // Polaroid 6500: about 25 degrees of main lobe
  int rays_per_beam = 7;
  double noise_sigma_mm = 10;         // plus noise_sigma_fraction of the range
  double noise_sigma_fraction = 0.01;
  double specular_start_deg = 25;     // below this incidence every ray echoes
  double specular_full_deg = 55;      // above this only `residual_echo` of them do
  double residual_echo = 0.05;        // a wall's; a smooth panel's is 0
  double min_range_mm = 100;
};

class SonarModel {
 public:
  SonarModel(pioneer::RobotParams params, SonarOptions options, std::uint64_t seed);
  // One range per transducer (mm); the maximum range when no echo returns.
  std::vector<double> read(const World& world, const geometry::Pose& robot);
  // Probability that a ray at this incidence echoes back from a wall, or
  // from a smooth panel (RayHit::smooth).
  double echo_probability(double incidence_rad, bool smooth = false) const;
  const SonarOptions& options() const { return options_; }

 private:
  pioneer::RobotParams params_;
  SonarOptions options_;
  std::mt19937_64 rng_;
};

}  // namespace tino::sim
