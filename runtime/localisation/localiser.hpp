#pragma once
// Localisation against the map (thesis 3.2.2, "artifact updating"): each
// cycle the odometry moves the estimate (pose_filter.hpp), then every fresh
// sonar echo is matched to the map wall it can only have come from and
// corrects the estimate through the beam model (beam_model.hpp). Optionally
// (off by default, measured worse: docs/localisation.md) wall segments
// extracted from the last two seconds of echoes (wall_extraction.hpp) are
// matched to the map's lines and correct it too. When the echoes stop
// fitting the map where the estimate puts them, the relocaliser
// (relocaliser.hpp) searches the poses around it and may reset the filter.
// The LPS is then relocated to the estimate, so behaviors, doors and their
// approach points all come from the corrected pose.

#include <cstdint>
#include <deque>
#include <optional>

#include "behaviors/lps.hpp"
#include "geometry/geometry.hpp"
#include "localisation/along_recovery.hpp"
#include "localisation/edge_crossings.hpp"
#include "localisation/map_walls.hpp"
#include "localisation/pose_filter.hpp"
#include "localisation/relocaliser.hpp"
#include "localisation/wall_ends.hpp"
#include "localisation/wall_extraction.hpp"
#include "map/map.hpp"

namespace tino::localisation {

struct LocaliserOptions {
  bool enabled = true;

  // Each echo against the wall in its beam (beam_model.hpp).
  bool echo_updates = true;
  double beam_half_width_rad = 0.22;    // 12.5 degrees
  double max_incidence_rad = 0.44;      // 25 degrees: beyond, a wall may not echo (specular)
  double certain_echo_rad = 0.35;       // 20 degrees: a wall met squarer than this always echoes
  double corner_margin_mm = 100;        // echoes this near a wall's end are not used
  double echo_sigma_mm = 20;            // an echo's range error: this plus
  double echo_sigma_fraction = 0.02;    // this fraction of the range
  double beam_edge_sigma_rad = 0.035;   // 2 degrees: how well the beam's edge is known
  double echo_gate_mahalanobis2 = 6.63; // chi-square, 1 degree of freedom, 99%

  // Wall segments against the map's lines (wall_extraction.hpp).
  bool segment_updates = false;         // see docs/localisation.md: measured worse
  std::uint64_t window_cycles = 20;     // the echoes one extraction uses: 2 s
  std::uint64_t update_every = 2;       // cycles between extractions
  double min_travel_mm = 20;            // between two extractions, or a turn of:
  double min_turn_rad = 0.02;           // standing still, the same echoes say nothing new
  double min_overlap_mm = 200;          // of a seen wall with its map wall (or half its length)
  double gate_mahalanobis2 = 9.21;      // chi-square, 2 degrees of freedom, 99%
  ExtractionOptions extraction;

  // A beam's edge crossing a wall's end: the along-corridor observation (edge_crossings.hpp).
  EdgeOptions edges;
  // A jump along a corridor, from crossings the filter rejected (along_recovery.hpp).
  AlongRecoveryOptions along;

  FilterOptions filter;
  // Recovery when the estimate is lost (relocaliser.hpp).
  RelocaliserOptions relocaliser;
};

// What the last cycle did, for logs and tests.
struct LocaliserStep {
  int walls_seen = 0;
  int walls_matched = 0;
  int walls_rejected = 0;   // outside every gate, or ambiguous
  int echoes_used = 0;
  int echoes_rejected = 0;  // no wall in the beam at that range, or outside the gate
  int edges_used = 0;       // a beam's edge crossing a wall's end, matched to the map's
  int edges_rejected = 0;   // no wall end fits it, or two do
  std::optional<map::Point> shifted;  // the along-corridor recovery moved the estimate by this
  bool searched = false;    // a search for a lost estimate scored poses in this cycle (it spans several)
  std::optional<Relocalisation> relocalised;  // the search's pose, when the filter was reset to it
};

class Localiser {
 public:
  explicit Localiser(const map::Map& map, LocaliserOptions options = {});

  // One cycle, after the LPS took the robot's state: the pose the LPS should
  // take. The first call starts the estimate at the LPS's pose.
  geometry::Pose update(const behaviors::Lps& lps);

  bool enabled() const { return options_.enabled; }
  // Switching off leaves the LPS on odometry from where it is; switching on
  // again starts a new estimate there.
  void set_enabled(bool on);

  // Nothing before the first update.
  const std::optional<PoseFilter>& filter() const { return filter_; }
  const LocaliserStep& last_step() const { return last_step_; }
  std::uint64_t corrections() const { return corrections_; }
  const Relocaliser& relocaliser() const { return relocaliser_; }
  const AlongRecovery& along_recovery() const { return along_; }
  std::uint64_t edge_corrections() const { return edge_corrections_; }

 private:
  struct Echo {
    EchoPoint point;  // map frame, as placed by the estimate of its cycle
    std::uint64_t cycle = 0;
  };
  void remember_echoes(const behaviors::Lps& lps);
  void correct_from_walls(std::uint64_t cycle);
  void correct_from_echoes(const behaviors::Lps& lps);
  void correct_from_edges(const behaviors::Lps& lps);
  void relocalise(std::uint64_t cycle);
  // The rigid motion from the estimate `before` to the current one, applied to the echoes.
  void move_echoes(const geometry::Pose& before);

  WallMap walls_;
  WallEnds ends_;
  LocaliserOptions options_;
  std::optional<PoseFilter> filter_;
  geometry::Pose last_odometry_;
  std::deque<Echo> echoes_;
  double travel_since_extraction_mm_ = 0, turn_since_extraction_rad_ = 0;
  std::uint64_t last_extraction_ = 0;
  Relocaliser relocaliser_;
  EdgeTracker edge_tracker_;
  AlongRecovery along_;
  LocaliserStep last_step_;
  std::uint64_t corrections_ = 0, edge_corrections_ = 0;
  double max_range_mm_ = 5000;
};

}  // namespace tino::localisation
