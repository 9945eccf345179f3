#include "stereo/value_noise.hpp"

#include <cmath>

namespace tino::stereo {

double lattice_value(unsigned seed, std::int64_t i, std::int64_t j) {
  std::uint64_t h = seed * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint64_t>(i) * 0xBF58476D1CE4E5B9ull ^
                    static_cast<std::uint64_t>(j) * 0x94D049BB133111EBull;
  h ^= h >> 31;
  h *= 0xD6E8FEB86659FD93ull;
  h ^= h >> 32;
  return static_cast<double>(h & 0xFFFFFF) / static_cast<double>(0xFFFFFF);
}

double value_noise(unsigned seed, double u, double v, std::int64_t period_u, std::int64_t period_v) {
  const double fu = std::floor(u), fv = std::floor(v);
  const auto i = static_cast<std::int64_t>(fu), j = static_cast<std::int64_t>(fv);
  const double a = u - fu, b = v - fv;
  const double sa = a * a * (3 - 2 * a), sb = b * b * (3 - 2 * b);
  auto wrap = [](std::int64_t k, std::int64_t period) { return period > 0 ? ((k % period) + period) % period : k; };
  auto at = [&](std::int64_t ii, std::int64_t jj) { return lattice_value(seed, wrap(ii, period_u), wrap(jj, period_v)); };
  return (at(i, j) * (1 - sa) + at(i + 1, j) * sa) * (1 - sb) + (at(i, j + 1) * (1 - sa) + at(i + 1, j + 1) * sa) * sb;
}

}  // namespace tino::stereo
