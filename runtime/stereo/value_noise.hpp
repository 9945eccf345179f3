#pragma once
// The texture both renderers paint walls with (synthetic_scene.cpp for the unit
// tests and the benchmark, the simulator's camera for tino-sim): band-limited
// value noise, and the grey levels of a wall's paint. One definition, so that
// the two renderers' walls look alike to the block matcher and the lights'
// thresholds.
#include <cstdint>

namespace tino::stereo {

/// A wall's grey level is kWallGreyBase + kWallGreyContrast * noise (noise in
/// [0, 1]), times the wall's albedo and its light.
inline constexpr double kWallGreyBase = 40.0;
inline constexpr double kWallGreyContrast = 180.0;

/// A uniform value in [0, 1] for the lattice point (i, j) of the texture `seed`.
double lattice_value(unsigned seed, std::int64_t i, std::int64_t j);

/// Value noise at (u, v), in lattice cells: the lattice values blended by a
/// smoothstep, in [0, 1]. With periods > 0 it repeats every period_u x
/// period_v cells (a tile that wraps without a seam).
double value_noise(unsigned seed, double u, double v, std::int64_t period_u = 0, std::int64_t period_v = 0);

}  // namespace tino::stereo
