#include "localisation/wall_extraction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <random>

#include "behaviors/lps.hpp"
#include "geometry/geometry.hpp"

namespace tino::localisation {

namespace {

// An echo with what every candidate line needs of it, computed once.
struct Echo {
  const EchoPoint* source;
  double range, beam_x, beam_y;
};

// A candidate line with its normal, computed once.
struct Candidate {
  Line line;
  double nx, ny;
  explicit Candidate(Line l) : line(l), nx(std::cos(l.alpha_rad)), ny(std::sin(l.alpha_rad)) {}
  double distance(map::Point p) const { return p.x * nx + p.y * ny - line.r_mm; }
};

// The unit vector from the echo's sensor towards the candidate line, along its normal.
std::pair<double, double> towards(const Echo& echo, const Candidate& candidate) {
  return candidate.distance(echo.source->sensor) > 0 ? std::pair{-candidate.nx, -candidate.ny}
                                                     : std::pair{candidate.nx, candidate.ny};
}

bool fits(const Echo& echo, const Candidate& candidate, const ExtractionOptions& options, double cos_lobe) {
  if (std::abs(candidate.distance(echo.source->where)) > options.inlier_mm + options.inlier_fraction * echo.range)
    return false;
  const auto [tx, ty] = towards(echo, candidate);
  return echo.beam_x * tx + echo.beam_y * ty >= cos_lobe;
}

// Where the echo came from if the candidate is the wall: the normal's foot.
map::Point foot(const Echo& echo, const Candidate& candidate) {
  const auto [tx, ty] = towards(echo, candidate);
  return {echo.source->sensor.x + echo.range * tx, echo.source->sensor.y + echo.range * ty};
}

struct Fit {
  Line line;
  map::Point centroid;
  double along_spread2 = 0;  // sum of squared positions along the line
};

// Total least squares: the line through the centroid along the scatter's
// principal axis.
Fit fit_line(const std::vector<map::Point>& points) {
  double cx = 0, cy = 0;
  for (const auto& p : points) cx += p.x, cy += p.y;
  cx /= static_cast<double>(points.size());
  cy /= static_cast<double>(points.size());
  double sxx = 0, syy = 0, sxy = 0;
  for (const auto& p : points) {
    const double dx = p.x - cx, dy = p.y - cy;
    sxx += dx * dx, syy += dy * dy, sxy += dx * dy;
  }
  const double direction = 0.5 * std::atan2(2 * sxy, sxx - syy);
  double alpha = direction + std::numbers::pi / 2;
  double r = cx * std::cos(alpha) + cy * std::sin(alpha);
  if (r < 0) alpha += std::numbers::pi, r = -r;
  Fit fit{{geometry::normalise_angle(alpha), r}, {cx, cy}, 0};
  const double ux = std::cos(direction), uy = std::sin(direction);
  for (const auto& p : points) {
    const double t = (p.x - cx) * ux + (p.y - cy) * uy;
    fit.along_spread2 += t * t;
  }
  return fit;
}

// Refits a candidate on the feet of its echoes: the feet depend on the line's
// normal, so a few rounds; each moves the normal by a fraction of the last.
Fit fit_feet(const std::vector<const Echo*>& echoes, Line line) {
  Fit fit;
  std::vector<map::Point> feet(echoes.size());
  for (int round = 0; round < 3; ++round) {
    const Candidate candidate(line);
    for (std::size_t i = 0; i < echoes.size(); ++i) feet[i] = foot(*echoes[i], candidate);
    fit = fit_line(feet);
    line = fit.line;
  }
  return fit;
}

}  // namespace

double WallSegment::length() const { return std::hypot(b.x - a.x, b.y - a.y); }

std::vector<WallSegment> extract_walls(std::span<const EchoPoint> echoes, const ExtractionOptions& options) {
  std::vector<Echo> all;
  all.reserve(echoes.size());
  for (const auto& echo : echoes)
    all.push_back({&echo, std::hypot(echo.where.x - echo.sensor.x, echo.where.y - echo.sensor.y),
                   std::cos(echo.beam_rad), std::sin(echo.beam_rad)});
  std::vector<const Echo*> pool;
  pool.reserve(all.size());
  for (const auto& echo : all) pool.push_back(&echo);
  const double cos_lobe = std::cos(options.beam_half_width_rad + options.beam_margin_rad);
  std::mt19937_64 draws(options.seed);
  std::vector<WallSegment> walls;

  for (int attempt = 0; attempt < options.max_walls && static_cast<int>(pool.size()) >= options.min_points; ++attempt) {
    std::uniform_int_distribution<std::size_t> pick(0, pool.size() - 1);
    std::optional<Candidate> best;
    int best_count = 0;
    for (int i = 0; i < options.iterations; ++i) {
      const map::Point p = pool[pick(draws)]->source->where, q = pool[pick(draws)]->source->where;
      if (std::hypot(p.x - q.x, p.y - q.y) < options.min_length_mm / 2) continue;
      const Candidate candidate(line_through(p, q));
      const int count = static_cast<int>(std::count_if(
          pool.begin(), pool.end(), [&](const Echo* e) { return fits(*e, candidate, options, cos_lobe); }));
      if (count > best_count) best_count = count, best = candidate;
    }
    if (best_count < options.min_points) break;

    // Refit on the inliers' feet, then take the inliers of the refitted line.
    std::vector<const Echo*> inliers;
    for (const auto* e : pool)
      if (fits(*e, *best, options, cos_lobe)) inliers.push_back(e);
    const Candidate refined(fit_feet(inliers, best->line).line);
    inliers.clear();
    for (const auto* e : pool)
      if (fits(*e, refined, options, cos_lobe)) inliers.push_back(e);
    std::erase_if(pool, [&](const Echo* e) { return fits(*e, refined, options, cos_lobe); });
    if (static_cast<int>(inliers.size()) < options.min_points) continue;

    // Split along the line where the feet leave a gap: a wall on either side
    // of a door is two walls of the map.
    const double ux = -refined.ny, uy = refined.nx;
    auto along = [&](const Echo* e) {
      const map::Point f = foot(*e, refined);
      return f.x * ux + f.y * uy;
    };
    std::sort(inliers.begin(), inliers.end(), [&](auto* l, auto* r) { return along(l) < along(r); });
    std::size_t begin = 0;
    for (std::size_t i = 1; i <= inliers.size(); ++i) {
      if (i < inliers.size() && along(inliers[i]) - along(inliers[i - 1]) <= options.max_gap_mm) continue;
      const std::vector<const Echo*> run(inliers.begin() + static_cast<std::ptrdiff_t>(begin),
                                         inliers.begin() + static_cast<std::ptrdiff_t>(i));
      begin = i;
      if (static_cast<int>(run.size()) < options.min_points) continue;
      const Fit fit = fit_feet(run, refined.line);
      const Candidate fitted(fit.line);
      double range = 0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (const auto* e : run) {
        range += e->range;
        const map::Point f = foot(*e, fitted);
        const double t = -f.x * fitted.ny + f.y * fitted.nx;
        lo = std::min(lo, t), hi = std::max(hi, t);
      }
      if (hi - lo < options.min_length_mm) continue;
      range /= static_cast<double>(run.size());
      const double sigma = options.sigma_mm + options.sigma_fraction * range;
      const double n = static_cast<double>(run.size());
      WallSegment wall;
      wall.line = fit.line;
      wall.points = static_cast<int>(run.size());
      const map::Point base{fitted.nx * fit.line.r_mm, fitted.ny * fit.line.r_mm};
      wall.a = {base.x - lo * fitted.ny, base.y + lo * fitted.nx};
      wall.b = {base.x - hi * fitted.ny, base.y + hi * fitted.nx};
      // r is measured at the origin's foot: the centroid's place along the
      // line couples it to the angle.
      const double lever = -fit.centroid.x * fitted.ny + fit.centroid.y * fitted.nx;
      wall.var_alpha = sigma * sigma / std::max(fit.along_spread2, 1.0);
      wall.cov_alpha_r = lever * wall.var_alpha;
      wall.var_r = sigma * sigma / n + lever * lever * wall.var_alpha;
      walls.push_back(wall);
    }
  }
  return walls;
}

}  // namespace tino::localisation
