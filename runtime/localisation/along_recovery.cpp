#include "localisation/along_recovery.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tino::localisation {

void AlongRecovery::rejected(const EdgeCrossing& crossing, std::uint64_t cycle) {
  // Turning on the spot sweeps the lobe's edges across every end in reach: only
  // a crossing made driving says where the robot is along its way.
  const double turn = std::abs(geometry::normalise_angle(crossing.after.th_rad - crossing.before.th_rad));
  if (options_.enabled && turn < options_.max_turn_rad) kept_.push_back({crossing, cycle});
}

std::optional<geometry::Point> AlongRecovery::shift(const WallEnds& ends, const geometry::Pose& now,
                                                    const geometry::Pose& odometry_now, double distance_scale,
                                                    double turn_scale, const EdgeOptions& edges, double range_mm,
                                                    std::uint64_t cycle) {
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

  // Each kept crossing against each end near its way: the shift that puts the
  // end on the lobe's edge (the fit is close to linear in the shift).
  struct Candidate {
    std::size_t crossing;
    double shift_mm;
  };
  std::vector<Candidate> candidates;
  const auto nearby = ends.near({now.x_mm, now.y_mm}, range_mm + options_.max_shift_mm + 5000);
  constexpr double kProbeMm = 100;
  for (std::size_t i = 0; i < kept_.size(); ++i) {
    const auto& crossing = kept_[i].crossing;
    for (const auto* end : nearby) {
      const auto at0 = crossing_fit(now, odometry_now, distance_scale, turn_scale, crossing, *end, edges);
      const auto at1 = crossing_fit(moved(kProbeMm), odometry_now, distance_scale, turn_scale, crossing, *end, edges);
      if (!at0 || !at1 || at1->outside_mm == at0->outside_mm) continue;
      const double by = -at0->outside_mm * kProbeMm / (at1->outside_mm - at0->outside_mm);
      if (std::abs(by) > options_.max_shift_mm) continue;
      const auto there = crossing_fit(moved(by), odometry_now, distance_scale, turn_scale, crossing, *end, edges);
      if (!there || std::abs(there->outside_mm) > options_.fit_sigmas * std::sqrt(there->variance_mm2)) continue;
      candidates.push_back({i, by});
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
