#pragma once
// A sonar's beam running off a wall's end, or onto it: the along-corridor
// observation (issue 10 §1). Beside a wall a side sonar reads the wall; when
// the edge of its lobe passes a door's jamb (or the corner of a side
// opening) the reading jumps to the room beyond, and back when the far jamb
// enters the lobe. A Polaroid reports the nearest echo anywhere in its lobe,
// so the jump happens when the lobe's edge ray crosses the wall's end: where
// that happened says where the robot is along the wall, to the width of one
// cycle's travel, which the walls themselves never say.
//
// `EdgeTracker` finds the jumps in each sonar's readings (confirmed by the
// next one, so that one stray echo is not a door); `crossing_fit` says how
// well a crossing fits one of the map's wall ends (wall_ends.hpp) at a pose.

#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "behaviors/lps.hpp"
#include "geometry/geometry.hpp"
#include "localisation/wall_ends.hpp"

namespace tino::localisation {

struct EdgeOptions {
  bool enabled = true;
  double jump_mm = 600;            // a reading this much longer than the wall's: the beam is off it
  double settle_mm = 150;          // the wall's side confirmed by a reading this close
  double beam_half_width_rad = 0.22;  // 12.5 degrees: where the edge ray is
  double edge_sigma_rad = 0.026;   // 1.5 degrees: how well the edge ray is known
  double floor_sigma_mm = 15;
  double max_incidence_rad = 0.44; // the wall must echo the edge ray (25 degrees, specular beyond)
  double range_tolerance_mm = 100; // the wall's reading against the end's geometry: this plus
  double range_tolerance_fraction = 0.06;
  double gate_mahalanobis2 = 6.63; // chi-square, 1 degree of freedom, 99%
  double ambiguity_mm = 100;       // two ends farther apart than this both in the gate: ambiguous
};

// One confirmed jump of one sonar's reading.
struct EdgeCrossing {
  geometry::Point sensor;          // robot frame
  double axis_rad = 0;             // robot frame
  double wall_range_mm = 0;        // the reading on the wall's side of the jump
  bool opened = false;             // from the wall to beyond its end (false: onto the wall)
  // The odometry at the last reading before the jump and the first after.
  geometry::Pose before, after;
};

class EdgeTracker {
 public:
  // Each cycle: the jumps that the cycle's fresh readings confirmed.
  std::vector<EdgeCrossing> update(const behaviors::Lps& lps, const EdgeOptions& options);

 private:
  struct Reading {
    double range_mm = 0;
    bool echo = false;
    geometry::Pose odometry;
  };
  std::vector<std::deque<Reading>> history_;  // the last three fresh readings of each sonar
};

// The robot's pose when it read `odometry_then`, from its pose `now` and the
// odometry `odometry_now`, with the odometry's scales applied.
geometry::Pose pose_at(const geometry::Pose& now, const geometry::Pose& odometry_now, const geometry::Pose& odometry_then,
                       double distance_scale, double turn_scale);

struct CrossingFit {
  double outside_mm = 0;  // how far the end lies outside the lobe's edge, midway between the two readings (0: fits)
  double variance_mm2 = 0;
};

// How far `end` lies outside the lobe's left (`side` 1) or right (-1) edge,
// midway between the crossing's two readings, whether or not it can be the
// crossing's end.
double outside_mm(const geometry::Pose& now, const geometry::Pose& odometry_now, double distance_scale, double turn_scale,
                  const EdgeCrossing& crossing, const WallEnd& end, double half_width_rad, int side);

// How `crossing` fits `end` with the robot at `now` (odometry `odometry_now`):
// nothing when the end cannot be the crossing's (the wall is not in the beam
// at that range, the wall would not echo the edge ray, the motion crossed the
// edge the other way).
std::optional<CrossingFit> crossing_fit(const geometry::Pose& now, const geometry::Pose& odometry_now, double distance_scale,
                                        double turn_scale, const EdgeCrossing& crossing, const WallEnd& end,
                                        const EdgeOptions& options);

}  // namespace tino::localisation
