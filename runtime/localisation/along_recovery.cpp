#include "localisation/along_recovery.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tino::localisation {

bool AlongRecovery::rejected(const EdgeCrossing& crossing, std::uint64_t cycle) {
  // Turning on the spot sweeps the lobe's edges across every end in reach: only
  // a crossing made driving says where the robot is along its way.
  const double turn = std::abs(geometry::normalise_angle(crossing.after.th_rad - crossing.before.th_rad));
  // A far wall's crossing is weak evidence and costs as much to try.
  if (!options_.enabled || turn > options_.max_turn_rad || crossing.wall_range_mm > options_.max_wall_range_mm) return false;
  kept_.push_back({crossing, cycle});
  return true;
}

std::optional<geometry::Point> AlongRecovery::shift(const WallEnds& ends, const geometry::Pose& now,
                                                    const geometry::Pose& odometry_now, double distance_scale,
                                                    double turn_scale, const EdgeOptions& edges, std::uint64_t cycle) {
  while (!kept_.empty() && kept_.front().cycle + options_.keep_cycles <= cycle) kept_.pop_front();
  // A shift along the heading means something only for crossings made on a
  // straight run to here: one made before a turn is dropped.
  std::erase_if(kept_, [&](const Kept& kept) {
    return std::abs(geometry::normalise_angle(kept.crossing.before.th_rad - odometry_now.th_rad)) > options_.max_heading_change_rad;
  });
  if (static_cast<int>(kept_.size()) < options_.min_support) return std::nullopt;
  const geometry::Point heading{std::cos(now.th_rad), std::sin(now.th_rad)};
  auto moved = [&](double by) {
    return geometry::Pose{now.x_mm + by * heading.x, now.y_mm + by * heading.y, now.th_rad};
  };

  // Each kept crossing against each end near where it was made.
  struct Candidate {
    std::size_t crossing;
    double shift_mm;
  };
  std::vector<Candidate> candidates;
  constexpr double kProbeMm = 100;
  for (std::size_t i = 0; i < kept_.size(); ++i) {
    const auto& crossing = kept_[i].crossing;
    const geometry::Pose then = pose_at(now, odometry_now, crossing.after, distance_scale, turn_scale);
    for (const auto* end : ends.near({then.x_mm, then.y_mm}, crossing.wall_range_mm + 500 + options_.max_shift_mm)) {
      // The shift that puts the end on either edge of the lobe (a translation
      // moves the end linearly across an edge ray), then the fit checked there.
      for (const int side : {1, -1}) {
        const double here = outside_mm(now, odometry_now, distance_scale, turn_scale, crossing, *end, edges.beam_half_width_rad, side);
        const double there = outside_mm(moved(kProbeMm), odometry_now, distance_scale, turn_scale, crossing, *end,
                                        edges.beam_half_width_rad, side);
        if (here == there) continue;
        const double by = -here * kProbeMm / (there - here);
        if (std::abs(by) > options_.max_shift_mm) continue;
        const auto fit = crossing_fit(moved(by), odometry_now, distance_scale, turn_scale, crossing, *end, edges);
        if (!fit || std::abs(fit->outside_mm) > options_.fit_sigmas * std::sqrt(fit->variance_mm2)) continue;
        candidates.push_back({i, by});
      }
    }
  }
  // The support of a shift: how many distinct crossings fit after it.
  auto support = [&](double by, double* mean) {
    std::vector<bool> counted(kept_.size(), false);
    int count = 0;
    double sum = 0;
    for (const auto& candidate : candidates) {
      if (std::abs(candidate.shift_mm - by) > options_.agree_mm || counted[candidate.crossing]) continue;
      counted[candidate.crossing] = true;
      ++count;
      sum += candidate.shift_mm;
    }
    if (mean && count > 0) *mean = sum / count;
    return count;
  };
  int best = 0;
  double best_shift = 0;
  for (const auto& candidate : candidates) {
    double mean = 0;
    const int count = support(candidate.shift_mm, &mean);
    if (count > best || (count == best && std::abs(mean) < std::abs(best_shift))) best = count, best_shift = mean;
  }
  if (best < options_.min_support || std::abs(best_shift) < options_.min_shift_mm) return std::nullopt;
  for (const auto& candidate : candidates)
    if (std::abs(candidate.shift_mm - best_shift) > options_.distinct_mm && support(candidate.shift_mm, nullptr) >= best)
      return std::nullopt;
  kept_.clear();
  ++shifts_;
  return geometry::Point{best_shift * heading.x, best_shift * heading.y};
}

}  // namespace tino::localisation
