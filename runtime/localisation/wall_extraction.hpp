#pragma once
// Wall segments from sonar echoes (the thesis's "linear surfaces", section
// 3.2.2): a deterministic RANSAC over the echo points, refitted by total least
// squares and split where the wall has a gap.
//
// A Polaroid sonar reports the nearest echo anywhere in its 25 degree beam and
// the LPS places it on the beam's axis: an echo from a wall is placed right
// only when the wall's normal lies inside the beam (then the range is the
// perpendicular distance). Points from a sonar looking at the wall at a slant
// sit hundreds of millimetres in front of it, on a line parallel to it, so a
// point belongs to a candidate line only if its beam contains the line's normal.
// Even then the axis is up to a half beam off the normal: the echo came from
// the normal's foot, and the line is fitted to the feet, not to the points on
// the axes (which lie on an arc, and tilt a short wall by several degrees).

#include <cstdint>
#include <span>
#include <vector>

#include "localisation/map_walls.hpp"
#include "map/map.hpp"

namespace tino::localisation {

// An echo in one frame (the robot's, when the localiser extracts).
struct EchoPoint {
  map::Point where;      // placed on the beam's axis at the measured range
  map::Point sensor;     // the transducer
  double beam_rad = 0;   // direction of the beam's axis
};

struct ExtractionOptions {
  double inlier_mm = 50;             // distance from the line, plus
  double inlier_fraction = 0.05;     // this fraction of the range (a point on the axis, off the normal)
  double beam_half_width_rad = 0.22; // 12.5 degrees: the Polaroid 6500's main lobe
  double beam_margin_rad = 0.09;     // the normal may be this much outside the lobe
  int min_points = 5;
  double min_length_mm = 250;
  double max_gap_mm = 600;           // larger gaps split a wall (a door's gap is 900 mm)
  int iterations = 80;               // RANSAC draws per wall
  int max_walls = 6;
  double sigma_mm = 15;              // a point's error across the wall: this plus
  double sigma_fraction = 0.02;      // this fraction of its range (axis placement)
  std::uint64_t seed = 1;            // the draws are repeatable
};

struct WallSegment {
  Line line;                   // in the frame of the points
  map::Point a, b;             // the extreme inliers projected on the line
  int points = 0;
  // Covariance of the fit's (alpha, r).
  double var_alpha = 0, cov_alpha_r = 0, var_r = 0;
  double length() const;
};

std::vector<WallSegment> extract_walls(std::span<const EchoPoint> echoes, const ExtractionOptions& options = {});

}  // namespace tino::localisation
