#pragma once
// Recovery from a lost estimate (issue 10 §3: a robot moved by a metre, a
// wheel that slipped). The filter tracks: once the robot is far from its
// estimate every echo falls outside the gate and the estimate goes on by
// odometry. The relocaliser watches for that (most echoes rejected, cycle
// after cycle, while the robot moves), then scores poses around the estimate
// against the recent echoes on a likelihood field of the map's walls, and
// resets the filter to the best one only when it explains the echoes clearly
// better than the estimate does, with a covariance as wide as the poses that
// explain them about as well (along a corridor, that is its length).

#include <cstdint>
#include <deque>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "behaviors/lps.hpp"
#include "localisation/distance_field.hpp"
#include "localisation/map_walls.hpp"

namespace tino::localisation {

struct RelocaliserOptions {
  bool enabled = true;
  // Lost: over the last `lost_window_cycles`, at least `lost_min_echoes`
  // fresh echoes and under `lost_inlier_share` of them near a wall where the
  // estimate puts them, while the robot travelled `lost_min_travel_mm` or
  // turned `lost_min_turn_rad`. Not the filter's rejections: it rejects most
  // echoes in ordinary runs (slanted walls, corners, door gaps: 96% of a
  // window's echoes at times in PATROL), while almost every echo still lies
  // near some wall of the map.
  // And the filter itself used at most `lost_max_used_share` of them: an
  // obstacle the map does not know (a box across a corridor) makes the
  // echoes ahead misfit, but the walls beside it still pass the filter's gate.
  std::uint64_t lost_window_cycles = 20;   // 2 s
  int lost_min_echoes = 30;
  double lost_inlier_share = 0.4;
  double lost_max_used_share = 0.1;
  double lost_min_travel_mm = 150;
  double lost_min_turn_rad = 0.3;
  std::uint64_t retry_cycles = 10;         // between two searches that found nothing better

  // The search: a grid of poses around the estimate, then a finer one around its best.
  std::uint64_t search_window_cycles = 15; // the echoes scored: the last 1.5 s
  double search_radius_mm = 1500;
  double search_step_mm = 100;
  double search_half_turn_rad = 0.524;     // 30 degrees
  double search_step_rad = 0.087;          // 5 degrees
  double min_clearance_mm = 200;           // a candidate closer to a wall is inside it
  double beam_half_width_rad = 0.22;       // an echo may come from anywhere in the lobe
  double field_cell_mm = 50;
  double cost_cap_mm = 400;                // an echo farther from every wall is an outlier
  double inlier_mm = 120;

  // Accepted only when clearly better than the estimate.
  double min_inlier_share = 0.7;
  double min_inlier_gain = 0.3;            // over the estimate's share
  double max_cost_ratio = 0.5;
  // The spread of poses within this factor of the best cost is the reset's covariance.
  double near_best_cost_factor = 1.25;
  double near_best_margin_mm2 = 2500;      // and within (50 mm)^2 of it
  double min_sigma_mm = 60;
  double min_sigma_rad = 0.03;

  // Poses scored per cycle: a search is spread over cycles so that none of
  // them is late (about 1.2 us a pose for 50 echoes in Release: 0.5 ms).
  int poses_per_cycle = 400;
};

// A fresh echo of the recent past, in the frame of the current estimate.
struct RecentEcho {
  map::Point sensor;
  double beam_rad = 0;
  double range_mm = 0;
};

struct Relocalisation {
  geometry::Pose pose;
  Eigen::Matrix3d covariance;         // x, y, theta
  double inlier_share = 0;            // of the echoes, at the new pose
  double estimate_inlier_share = 0;   // at the estimate it replaces
  int candidates = 0;                 // poses scored
};

class Relocaliser {
 public:
  explicit Relocaliser(RelocaliserOptions options = {}) : options_(options) {}

  // Each cycle, with the cycle's fresh echoes in the estimate's frame and the
  // odometry's step: whether the estimate looks lost and a search is due.
  bool lost(const WallMap& walls, const geometry::Pose& estimate, const std::vector<RecentEcho>& fresh,
            int echoes_used, double distance_mm, double turn_rad);
  // The best pose around `estimate` for `echoes`, when it is clearly better
  // than `estimate`. Detection starts again afterwards either way. All at once:
  // begin_search and search_step spread the same work over cycles.
  std::optional<Relocalisation> search(const WallMap& walls, const geometry::Pose& estimate,
                                       const std::vector<RecentEcho>& echoes);
  void begin_search(const WallMap& walls, const geometry::Pose& estimate, std::vector<RecentEcho> echoes);
  bool searching() const { return search_.has_value(); }
  // Scores up to `poses` more poses of the search under way. When that ends
  // it, the search's outcome, else nothing (`searching()` says which).
  std::optional<Relocalisation> search_step(int poses);
  // The estimate the search under way started from (its result is relative to it).
  const geometry::Pose& search_origin() const { return search_->estimate; }

  const RelocaliserOptions& options() const { return options_; }
  std::uint64_t searches() const { return searches_; }
  std::uint64_t relocalisations() const { return relocalisations_; }
  // The lowest share of echoes near a wall over a full window in which the
  // robot moved: how near the run came to looking lost (tests, tuning); 1 before any.
  double lowest_inlier_share() const { return lowest_inlier_share_; }

 private:
  struct Sample {
    int echoes = 0, inliers = 0, used = 0;
    double travel_mm = 0, turn_rad = 0;
  };
  struct Score {
    double cost = 0;  // mean squared distance of the echoes to the walls, capped
    int inliers = 0;  // echoes near a wall
    double inlier_share = 0;
  };
  struct Candidate {
    geometry::Pose pose;
    Score score;
  };
  // A grid of poses round `centre`, heading by heading: the beams' ends turn
  // once per heading, then move with the position.
  struct Grid {
    geometry::Pose centre;
    int steps = 0, turns = 0;
    double step_mm = 0, step_rad = 0;
  };
  struct Search {
    geometry::Pose estimate;
    std::vector<RecentEcho> echoes;
    Grid grid;
    bool fine = false;           // the second grid, round the coarse best
    int heading = 0, cell = 0;   // the next pose to score: heading from -turns, cell row by row
    std::vector<map::Point> ends;  // of the current heading
    std::vector<Candidate> scored;
    std::size_t coarse_count = 0;
    double best_cost = std::numeric_limits<double>::infinity();  // so far
  };
  static constexpr std::size_t kRays = 3;  // the beam's axis and edges
  // Where each echo's rays end, relative to the robot's position, at `heading_rad`.
  std::vector<map::Point> beam_ends(double heading_rad, const std::vector<RecentEcho>& echoes) const;
  // How well echoes ending at `ends` (from beam_ends) fit a robot at `at`.
  Score score(map::Point at, const std::vector<map::Point>& ends) const;
  // The same, given up (an infinite cost) once the cost is sure to exceed `max_cost`.
  Score score_within(map::Point at, const std::vector<map::Point>& ends, double max_cost) const;
  const DistanceField& field(const WallMap& walls);
  // Scores poses of the current grid until `poses` are scored or it is done: whether it is.
  bool scan(int& poses);
  std::optional<Relocalisation> conclude();

  RelocaliserOptions options_;
  std::optional<DistanceField> field_;  // built at the first cycle
  std::optional<Search> search_;
  std::deque<Sample> window_;
  std::uint64_t wait_cycles_ = 0;
  std::uint64_t searches_ = 0, relocalisations_ = 0;
  double lowest_inlier_share_ = 1;
};

}  // namespace tino::localisation
