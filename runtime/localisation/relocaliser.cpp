#include "localisation/relocaliser.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace tino::localisation {

const DistanceField& Relocaliser::field(const WallMap& walls) {
  if (!field_) field_.emplace(walls, options_.field_cell_mm, options_.cost_cap_mm);
  return *field_;
}

bool Relocaliser::lost(const WallMap& walls, const geometry::Pose& estimate, const std::vector<RecentEcho>& fresh,
                       int echoes_used, double distance_mm, double turn_rad) {
  if (!options_.enabled) return false;
  field(walls);
  const Score fit = score(estimate.point(), beam_ends(estimate.th_rad, fresh));
  window_.push_back({static_cast<int>(fresh.size()), fit.inliers, echoes_used, std::abs(distance_mm), std::abs(turn_rad)});
  if (window_.size() > options_.lost_window_cycles) window_.pop_front();
  if (wait_cycles_ > 0) {
    --wait_cycles_;
    return false;
  }
  if (window_.size() < options_.lost_window_cycles) return false;
  Sample total;
  for (const auto& each : window_) {
    total.echoes += each.echoes;
    total.inliers += each.inliers;
    total.used += each.used;
    total.travel_mm += each.travel_mm;
    total.turn_rad += each.turn_rad;
  }
  // Standing still, the same few echoes are seen over and over: that is one
  // observation, not a sustained one.
  if (total.travel_mm < options_.lost_min_travel_mm && total.turn_rad < options_.lost_min_turn_rad) return false;
  if (total.echoes < options_.lost_min_echoes) return false;
  const double share = static_cast<double>(total.inliers) / total.echoes;
  lowest_inlier_share_ = std::min(lowest_inlier_share_, share);
  return share < options_.lost_inlier_share && total.used <= options_.lost_max_used_share * total.echoes;
}

std::vector<map::Point> Relocaliser::beam_ends(double heading_rad, const std::vector<RecentEcho>& echoes) const {
  const double c = std::cos(heading_rad), s = std::sin(heading_rad);
  // A Polaroid reports the nearest echo anywhere in its lobe: the reading fits
  // a pose if a wall lies at its range along the axis or either edge.
  const std::array<double, kRays> offsets{-options_.beam_half_width_rad, 0.0, options_.beam_half_width_rad};
  std::vector<map::Point> ends;
  ends.reserve(echoes.size() * kRays);
  for (const auto& echo : echoes) {
    const map::Point sensor{c * echo.sensor.x - s * echo.sensor.y, s * echo.sensor.x + c * echo.sensor.y};
    for (const double offset : offsets) {
      const double angle = heading_rad + echo.beam_rad + offset;
      ends.push_back({sensor.x + echo.range_mm * std::cos(angle), sensor.y + echo.range_mm * std::sin(angle)});
    }
  }
  return ends;
}

Relocaliser::Score Relocaliser::score(map::Point at, const std::vector<map::Point>& ends) const {
  Score result;
  for (std::size_t i = 0; i < ends.size(); i += kRays) {
    double misfit = options_.cost_cap_mm;
    for (std::size_t ray = i; ray < i + kRays; ++ray)
      misfit = std::min(misfit, field_->distance({at.x + ends[ray].x, at.y + ends[ray].y}));
    result.cost += misfit * misfit;
    if (misfit < options_.inlier_mm) ++result.inliers;
  }
  const double n = static_cast<double>(std::max<std::size_t>(ends.size() / kRays, 1));
  result.cost /= n;
  result.inlier_share = result.inliers / n;
  return result;
}

std::optional<Relocalisation> Relocaliser::search(const WallMap& walls, const geometry::Pose& estimate,
                                                  const std::vector<RecentEcho>& echoes) {
  ++searches_;
  wait_cycles_ = options_.retry_cycles;
  if (echoes.empty()) return std::nullopt;
  field(walls);

  struct Candidate {
    geometry::Pose pose;
    Score score;
  };
  std::vector<Candidate> scored;
  auto grid = [&](const geometry::Pose& centre, double radius_mm, double step_mm, double half_turn_rad, double step_rad) {
    const int steps = static_cast<int>(std::round(radius_mm / step_mm));
    const int turns = static_cast<int>(std::round(half_turn_rad / step_rad));
    // Heading by heading: the beams' ends turn once, then move with the position.
    for (int k = -turns; k <= turns; ++k) {
      const double heading = geometry::normalise_angle(centre.th_rad + k * step_rad);
      const auto ends = beam_ends(heading, echoes);
      for (int i = -steps; i <= steps; ++i) {
        for (int j = -steps; j <= steps; ++j) {
          const map::Point at{centre.x_mm + i * step_mm, centre.y_mm + j * step_mm};
          if (field_->distance(at) < options_.min_clearance_mm) continue;
          scored.push_back({{at.x, at.y, heading}, score(at, ends)});
        }
      }
    }
  };
  auto better = [](const Candidate& a, const Candidate& b) { return a.score.cost < b.score.cost; };

  grid(estimate, options_.search_radius_mm, options_.search_step_mm, options_.search_half_turn_rad, options_.search_step_rad);
  if (scored.empty()) return std::nullopt;
  const Candidate coarse = *std::min_element(scored.begin(), scored.end(), better);
  const std::size_t coarse_count = scored.size();
  grid(coarse.pose, options_.search_step_mm, options_.search_step_mm / 4, options_.search_step_rad, options_.search_step_rad / 4);
  const Candidate best = *std::min_element(scored.begin(), scored.end(), better);
  const Score current = score(estimate.point(), beam_ends(estimate.th_rad, echoes));

  if (best.score.inlier_share < options_.min_inlier_share ||
      best.score.inlier_share < current.inlier_share + options_.min_inlier_gain ||
      best.score.cost > options_.max_cost_ratio * current.cost)
    return std::nullopt;

  // The covariance: how far the coarse poses that explain the echoes about as
  // well as the best lie from it, plus the grid's own resolution.
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  int near_best = 0;
  for (std::size_t i = 0; i < coarse_count; ++i) {
    const auto& candidate = scored[i];
    // Along a corridor many poses explain the echoes as well: the spread says how far the search can tell.
    if (candidate.score.cost > options_.near_best_cost_factor * best.score.cost + options_.near_best_margin_mm2) continue;
    const Eigen::Vector3d d(candidate.pose.x_mm - best.pose.x_mm, candidate.pose.y_mm - best.pose.y_mm,
                            geometry::normalise_angle(candidate.pose.th_rad - best.pose.th_rad));
    spread += d * d.transpose();
    ++near_best;
  }
  if (near_best > 0) spread /= near_best;
  spread(0, 0) += options_.min_sigma_mm * options_.min_sigma_mm;
  spread(1, 1) += options_.min_sigma_mm * options_.min_sigma_mm;
  spread(2, 2) += options_.min_sigma_rad * options_.min_sigma_rad;

  ++relocalisations_;
  window_.clear();
  return Relocalisation{best.pose, spread, best.score.inlier_share, current.inlier_share, static_cast<int>(scored.size())};
}

}  // namespace tino::localisation
