#include "localisation/localiser.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/geometry.hpp"
#include "localisation/beam_model.hpp"

namespace tino::localisation {

namespace {

map::Point compose(const geometry::Pose& pose, map::Point local) {
  const double c = std::cos(pose.th_rad), s = std::sin(pose.th_rad);
  return {pose.x_mm + c * local.x - s * local.y, pose.y_mm + s * local.x + c * local.y};
}

map::Point relative(const geometry::Pose& pose, map::Point p) {
  const double dx = p.x - pose.x_mm, dy = p.y - pose.y_mm;
  const double c = std::cos(pose.th_rad), s = std::sin(pose.th_rad);
  return {c * dx + s * dy, -s * dx + c * dy};
}

// How much of the segment a-b lies alongside the map wall (mm).
double overlap(map::Point a, map::Point b, const map::Segment& wall) {
  const double length = wall.length();
  const double ux = (wall.b.x - wall.a.x) / length, uy = (wall.b.y - wall.a.y) / length;
  const double ta = (a.x - wall.a.x) * ux + (a.y - wall.a.y) * uy;
  const double tb = (b.x - wall.a.x) * ux + (b.y - wall.a.y) * uy;
  return std::min(std::max(ta, tb), length) - std::max(std::min(ta, tb), 0.0);
}

// Whether the straight path from the sensor to `where` on `target` crosses no
// other wall and no door's gap: through a gap, open or closed, part of the
// beam is cut off by the jambs, and its echo is not the model's.
bool visible(map::Point sensor, map::Point where, const MapWall& target, const std::vector<const MapWall*>& walls) {
  auto side = [](map::Point a, map::Point b, map::Point p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
  };
  for (const auto* wall : walls) {
    if (wall == &target) continue;
    const auto& w = wall->segment;
    const double s1 = side(w.a, w.b, sensor), s2 = side(w.a, w.b, where);
    const double s3 = side(sensor, where, w.a), s4 = side(sensor, where, w.b);
    // Strictly on both sides: touching at a corner does not hide.
    if (s1 * s2 < -1e-6 && s3 * s4 < -1e-6) return false;
  }
  return true;
}

}  // namespace

Localiser::Localiser(const map::Map& map, LocaliserOptions options)
    : walls_(map), ends_(walls_), options_(options), relocaliser_(options.relocaliser), along_(options.along) {}

void Localiser::set_enabled(bool on) {
  if (on && !options_.enabled) {
    filter_.reset();
    echoes_.clear();
    relocaliser_ = Relocaliser(options_.relocaliser);
    edge_tracker_ = {};
    along_ = AlongRecovery(options_.along);
  }
  options_.enabled = on;
}

geometry::Pose Localiser::update(const behaviors::Lps& lps) {
  last_step_ = {};
  if (!options_.enabled) return lps.pose();
  const geometry::Pose& odometry = lps.odometry();
  if (!filter_) {
    filter_.emplace(lps.pose(), options_.filter);
    last_odometry_ = odometry;
    last_extraction_ = lps.cycle();
    max_range_mm_ = lps.body().max_sonar_range_mm;
  }
  // The wheels' step as the sim and a Pioneer integrate it: a distance along
  // the mean heading and a turn.
  const double turn = geometry::normalise_angle(odometry.th_rad - last_odometry_.th_rad);
  const double mid = last_odometry_.th_rad + turn / 2;
  const double distance = (odometry.x_mm - last_odometry_.x_mm) * std::cos(mid) +
                          (odometry.y_mm - last_odometry_.y_mm) * std::sin(mid);
  last_odometry_ = odometry;
  filter_->predict(distance, turn);
  travel_since_extraction_mm_ += std::abs(distance);
  turn_since_extraction_rad_ += std::abs(turn);

  const geometry::Pose before_echoes = filter_->pose();
  if (options_.echo_updates) correct_from_echoes(lps);
  if (options_.edges.enabled) correct_from_edges(lps);
  if (relocaliser_.options().enabled) {
    std::vector<RecentEcho> fresh;
    for (const auto& sonar : lps.sonars())
      if (sonar.echo && sonar.fresh) fresh.push_back({{sonar.sensor.x, sonar.sensor.y}, sonar.heading_rad, sonar.range_mm});
    const bool lost = relocaliser_.lost(walls_, filter_->pose(), fresh, last_step_.echoes_used, distance, turn);
    if (relocaliser_.searching() || lost) relocalise(lps.cycle());
  }
  move_echoes(before_echoes);
  remember_echoes(lps);
  if (options_.segment_updates && lps.cycle() >= last_extraction_ + options_.update_every &&
      (travel_since_extraction_mm_ >= options_.min_travel_mm || turn_since_extraction_rad_ >= options_.min_turn_rad)) {
    correct_from_walls(lps.cycle());
  }
  return filter_->pose();
}

void Localiser::remember_echoes(const behaviors::Lps& lps) {
  const geometry::Pose pose = filter_->pose();
  for (const auto& sonar : lps.sonars()) {
    if (!sonar.echo || !sonar.fresh) continue;
    const behaviors::Local hit = sonar.hit();
    echoes_.push_back({{compose(pose, {hit.x, hit.y}), compose(pose, {sonar.sensor.x, sonar.sensor.y}),
                        geometry::normalise_angle(pose.th_rad + sonar.heading_rad)},
                       lps.cycle()});
  }
  while (!echoes_.empty() && echoes_.front().cycle + options_.window_cycles <= lps.cycle()) echoes_.pop_front();
}

void Localiser::correct_from_echoes(const behaviors::Lps& lps) {
  for (const auto& sonar : lps.sonars()) {
    if (!sonar.echo || !sonar.fresh) continue;
    const geometry::Pose pose = filter_->pose();
    const map::Point sensor = compose(pose, {sonar.sensor.x, sonar.sensor.y});
    const double axis = pose.th_rad + sonar.heading_rad;
    // The wall whose expected return is nearest the reading; a wall that
    // cannot have been missed vetoes a reading from beyond it.
    const MapWall* best = nullptr;
    double best_error = std::numeric_limits<double>::infinity();
    bool contradicted = false;
    const double sigma = options_.echo_sigma_mm + options_.echo_sigma_fraction * sonar.range_mm;
    const auto nearby = walls_.near(pose.point(), max_range_mm_);
    for (const auto* wall : nearby) {
      // A door's gap is a wall only when the door is closed, which the
      // localiser does not know: an echo through an open gap would be taken
      // for one from the door's own jambs.
      if (wall->door) continue;
      const auto expected = expected_return(sensor, axis, options_.beam_half_width_rad, wall->segment);
      if (!expected || expected->incidence_rad > options_.max_incidence_rad) continue;
      // A wall's end is a corner or a jamb, where walls meet and a beam
      // grazing one is echoed by the other: the model of one wall is wrong there.
      if (expected->from_end_mm < options_.corner_margin_mm) continue;
      if (!visible(sensor, expected->where, *wall, nearby)) continue;
      const double error = std::abs(sonar.range_mm - expected->range_mm);
      if (error < best_error) best_error = error, best = wall;
      if (expected->incidence_rad < options_.certain_echo_rad &&
          expected->range_mm < sonar.range_mm - 3 * sigma)
        contradicted = true;
    }
    if (!best || contradicted) {
      ++last_step_.echoes_rejected;
      continue;
    }
    auto innovation = filter_->innovation(
        PoseFilter::SonarReading{{sonar.sensor.x, sonar.sensor.y}, sonar.heading_rad, sonar.range_mm},
        options_.beam_half_width_rad, sigma * sigma, best->segment);
    if (innovation) {
      // Off the normal, the range follows the beam's edge, which is known
      // only so well: that adds to the reading's variance.
      const double edge = innovation->jacobian(0, 2) * options_.beam_edge_sigma_rad;
      const double sensor_lever = std::hypot(sonar.sensor.x, sonar.sensor.y);
      if (std::abs(innovation->jacobian(0, 2)) > 2 * sensor_lever) {
        innovation->covariance(0, 0) += edge * edge;
        innovation->mahalanobis2 = innovation->innovation(0) * innovation->innovation(0) / innovation->covariance(0, 0);
      }
    }
    if (!innovation || innovation->mahalanobis2 > options_.echo_gate_mahalanobis2) {
      ++last_step_.echoes_rejected;
      continue;
    }
    filter_->correct(*innovation);
    ++last_step_.echoes_used;
    ++corrections_;
  }
}

void Localiser::correct_from_edges(const behaviors::Lps& lps) {
  const auto crossings = edge_tracker_.update(lps, options_.edges);
  const geometry::Pose odometry{lps.odometry().x_mm, lps.odometry().y_mm, lps.odometry().th_rad};
  bool kept = false;
  for (const auto& crossing : crossings) {
    const geometry::Pose pose = filter_->pose();
    const double distance_scale = filter_->state()(3), turn_scale = filter_->state()(4);
    const auto fit_at = [&](const WallEnd& end) {
      return [&](const geometry::Pose& at) -> std::optional<double> {
        const auto fit = crossing_fit({at.x_mm, at.y_mm, at.th_rad}, odometry, distance_scale, turn_scale, crossing, end,
                                      options_.edges);
        if (!fit) return std::nullopt;
        return fit->outside_mm;
      };
    };
    // The end whose fit is best; another end elsewhere also in the gate makes it ambiguous.
    std::optional<RangeInnovation> best;
    const WallEnd* best_end = nullptr;
    bool ambiguous = false;
    // The end is at the reading's range on the wall's side: only those near enough are tried.
    for (const auto* end : ends_.near({pose.x_mm, pose.y_mm}, crossing.wall_range_mm + 500)) {
      const auto fit = crossing_fit({pose.x_mm, pose.y_mm, pose.th_rad}, odometry, distance_scale, turn_scale, crossing,
                                    *end, options_.edges);
      if (!fit) continue;
      auto innovation = filter_->innovation(fit_at(*end), 0.0, fit->variance_mm2);
      if (!innovation || innovation->mahalanobis2 > options_.edges.gate_mahalanobis2) continue;
      if (best_end && std::hypot(end->at.x - best_end->at.x, end->at.y - best_end->at.y) > options_.edges.ambiguity_mm)
        ambiguous = true;
      if (!best || innovation->mahalanobis2 < best->mahalanobis2) best = innovation, best_end = end;
    }
    if (!best || ambiguous) {
      ++last_step_.edges_rejected;
      kept = along_.rejected(crossing, lps.cycle()) || kept;
      continue;
    }
    filter_->correct(*best);
    along_.explained();
    ++last_step_.edges_used;
    ++edge_corrections_;
  }
  if (!kept) return;
  const geometry::Pose pose = filter_->pose();
  const auto by = along_.shift(ends_, {pose.x_mm, pose.y_mm, pose.th_rad}, odometry, filter_->state()(3),
                               filter_->state()(4), options_.edges, lps.cycle());
  if (!by) return;
  // What the shift is known to: its sigma along the heading, added to the position's covariance.
  const double c = std::cos(pose.th_rad), s = std::sin(pose.th_rad), sigma = options_.along.sigma_after_mm;
  Eigen::Matrix2d added;
  added << c * c, c * s, c * s, s * s;
  filter_->shift_pose({by->x, by->y}, added * sigma * sigma);
  last_step_.shifted = map::Point{by->x, by->y};
}

void Localiser::relocalise(std::uint64_t cycle) {
  last_step_.searched = true;
  if (!relocaliser_.searching()) {
    const geometry::Pose estimate = filter_->pose();
    const std::uint64_t window = options_.relocaliser.search_window_cycles;
    const std::uint64_t since = cycle > window ? cycle - window : 0;
    std::vector<RecentEcho> recent;
    for (const auto& echo : echoes_) {
      if (echo.cycle <= since) continue;
      const map::Point where = relative(estimate, echo.point.where), sensor = relative(estimate, echo.point.sensor);
      recent.push_back({sensor, geometry::normalise_angle(echo.point.beam_rad - estimate.th_rad),
                        std::hypot(where.x - sensor.x, where.y - sensor.y)});
    }
    relocaliser_.begin_search(walls_, estimate, std::move(recent));
  }
  const geometry::Pose origin = relocaliser_.searching() ? relocaliser_.search_origin() : filter_->pose();
  auto found = relocaliser_.search_step(options_.relocaliser.poses_per_cycle);
  if (!found) return;
  // The search placed the robot as it was when the search began: the
  // estimate's motion since then (odometry and corrections) carries it to now.
  const geometry::Pose now = filter_->pose();
  const map::Point moved = relative(origin, now.point());
  found->pose = {compose(found->pose, moved).x, compose(found->pose, moved).y,
                 geometry::normalise_angle(found->pose.th_rad + now.th_rad - origin.th_rad)};
  last_step_.relocalised = found;
  filter_->reset_pose(found->pose, found->covariance);
}

void Localiser::correct_from_walls(std::uint64_t cycle) {
  last_extraction_ = cycle;
  travel_since_extraction_mm_ = turn_since_extraction_rad_ = 0;
  const geometry::Pose before = filter_->pose();
  std::vector<EchoPoint> local;
  local.reserve(echoes_.size());
  for (const auto& echo : echoes_) {
    const map::Point sensor = relative(before, echo.point.sensor);
    local.push_back({relative(before, echo.point.where), sensor,
                     geometry::normalise_angle(echo.point.beam_rad - before.th_rad)});
  }
  auto extraction = options_.extraction;
  extraction.seed = cycle;  // repeatable, and not the same draws every time
  const auto seen = extract_walls(local, extraction);
  last_step_.walls_seen = static_cast<int>(seen.size());
  const auto nearby = walls_.near(before.point(), max_range_mm_);

  // Each echo is used by window/update_every extractions: count it once.
  const double reuse = static_cast<double>(options_.window_cycles) / static_cast<double>(options_.update_every);
  for (const auto& wall : seen) {
    Eigen::Matrix2d noise;
    noise << wall.var_alpha, wall.cov_alpha_r, wall.cov_alpha_r, wall.var_r;
    noise *= reuse;
    const geometry::Pose pose = filter_->pose();
    const map::Point a = compose(pose, wall.a), b = compose(pose, wall.b);
    std::optional<LineInnovation> best;
    int best_line = -1;
    bool ambiguous = false;
    for (const auto* candidate : nearby) {
      // A closed door continues its jambs' wall: a seen wall may lie along
      // several collinear map walls, and needs to overlap one of them only.
      if (overlap(a, b, candidate->segment) < std::min(options_.min_overlap_mm, wall.length() / 2)) continue;
      auto innovation = filter_->innovation(wall.line, noise, candidate->line);
      if (innovation.mahalanobis2 > options_.gate_mahalanobis2) continue;
      if (best && candidate->line_id != best_line) ambiguous = true;
      if (!best || innovation.mahalanobis2 < best->mahalanobis2) {
        best = innovation;
        best_line = candidate->line_id;
      }
    }
    if (!best || ambiguous) {
      ++last_step_.walls_rejected;
      continue;
    }
    filter_->correct(*best);
    ++last_step_.walls_matched;
    ++corrections_;
  }
  move_echoes(before);
}

void Localiser::move_echoes(const geometry::Pose& before) {
  const geometry::Pose after = filter_->pose();
  if (after.x_mm == before.x_mm && after.y_mm == before.y_mm && after.th_rad == before.th_rad) return;
  for (auto& echo : echoes_) {
    echo.point.where = compose(after, relative(before, echo.point.where));
    echo.point.sensor = compose(after, relative(before, echo.point.sensor));
    echo.point.beam_rad = geometry::normalise_angle(echo.point.beam_rad + after.th_rad - before.th_rad);
  }
}

}  // namespace tino::localisation
