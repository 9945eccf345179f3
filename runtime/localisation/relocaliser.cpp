#include "localisation/relocaliser.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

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
  return score_within(at, ends, std::numeric_limits<double>::infinity());
}

Relocaliser::Score Relocaliser::score_within(map::Point at, const std::vector<map::Point>& ends, double max_cost) const {
  Score result;
  const double n_echoes = static_cast<double>(std::max<std::size_t>(ends.size() / kRays, 1));
  const double max_total = max_cost * n_echoes;
  for (std::size_t i = 0; i < ends.size(); i += kRays) {
    double misfit = options_.cost_cap_mm;
    for (std::size_t ray = i; ray < i + kRays; ++ray)
      misfit = std::min(misfit, field_->distance({at.x + ends[ray].x, at.y + ends[ray].y}));
    result.cost += misfit * misfit;
    if (misfit < options_.inlier_mm) ++result.inliers;
    if (result.cost > max_total) return {std::numeric_limits<double>::infinity(), 0, 0};
  }
  const double n = static_cast<double>(std::max<std::size_t>(ends.size() / kRays, 1));
  result.cost /= n;
  result.inlier_share = result.inliers / n;
  return result;
}

std::optional<Relocalisation> Relocaliser::search(const WallMap& walls, const geometry::Pose& estimate,
                                                  const std::vector<RecentEcho>& echoes) {
  begin_search(walls, estimate, echoes);
  std::optional<Relocalisation> found;
  while (searching()) found = search_step(std::numeric_limits<int>::max());
  return found;
}

void Relocaliser::begin_search(const WallMap& walls, const geometry::Pose& estimate, std::vector<RecentEcho> echoes) {
  ++searches_;
  wait_cycles_ = options_.retry_cycles;
  field(walls);
  search_.emplace();
  search_->estimate = estimate;
  search_->echoes = std::move(echoes);
  search_->grid = {estimate, static_cast<int>(std::round(options_.search_radius_mm / options_.search_step_mm)),
                   static_cast<int>(std::round(options_.search_half_turn_rad / options_.search_step_rad)),
                   options_.search_step_mm, options_.search_step_rad};
  search_->heading = -search_->grid.turns;
}

bool Relocaliser::scan(int& poses) {
  Search& search = *search_;
  const Grid& grid = search.grid;
  const int side = 2 * grid.steps + 1;
  while (search.heading <= grid.turns) {
    if (search.cell == 0) {
      search.ends = beam_ends(geometry::normalise_angle(grid.centre.th_rad + search.heading * grid.step_rad), search.echoes);
    }
    const double heading = geometry::normalise_angle(grid.centre.th_rad + search.heading * grid.step_rad);
    for (; search.cell < side * side; ++search.cell) {
      if (poses <= 0) return false;
      const int i = search.cell / side - grid.steps, j = search.cell % side - grid.steps;
      const map::Point at{grid.centre.x_mm + i * grid.step_mm, grid.centre.y_mm + j * grid.step_mm};
      if (field_->distance(at) < options_.min_clearance_mm) continue;
      // A pose that cannot be the best, nor near enough to it to widen the
      // covariance, need not be scored to the end: most poses of a search are such.
      const double bound = options_.near_best_cost_factor * search.best_cost + options_.near_best_margin_mm2;
      const Score fit = score_within(at, search.ends, bound);
      search.best_cost = std::min(search.best_cost, fit.cost);
      search.scored.push_back({{at.x, at.y, heading}, fit});
      --poses;
    }
    search.cell = 0;
    ++search.heading;
  }
  return true;
}

std::optional<Relocalisation> Relocaliser::search_step(int poses) {
  if (!search_) return std::nullopt;
  if (search_->echoes.empty()) {
    search_.reset();
    return std::nullopt;
  }
  auto better = [](const Candidate& a, const Candidate& b) { return a.score.cost < b.score.cost; };
  while (poses > 0) {
    if (!scan(poses)) return std::nullopt;
    if (search_->fine) return conclude();
    if (search_->scored.empty()) {
      search_.reset();
      return std::nullopt;
    }
    // The coarse grid is done: a finer one round its best.
    const Candidate coarse = *std::min_element(search_->scored.begin(), search_->scored.end(), better);
    search_->coarse_count = search_->scored.size();
    search_->fine = true;
    search_->grid = {coarse.pose, 4, 4, options_.search_step_mm / 4, options_.search_step_rad / 4};
    search_->heading = -search_->grid.turns;
    search_->cell = 0;
  }
  return std::nullopt;
}

std::optional<Relocalisation> Relocaliser::conclude() {
  const Search search = std::move(*search_);
  search_.reset();
  const auto& scored = search.scored;
  const std::size_t coarse_count = search.coarse_count;
  const auto& estimate = search.estimate;
  const auto& echoes = search.echoes;
  auto better = [](const Candidate& a, const Candidate& b) { return a.score.cost < b.score.cost; };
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
