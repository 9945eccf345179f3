#pragma once
// Recovery from a jump along a corridor (issue 10 §3: the robot moved a
// metre straight along it). The walls cannot tell: every echo still fits a
// wall where the estimate puts it, so the relocaliser never looks lost. The
// wall ends can: door jambs are seen where the map has wall, and the filter
// rejects those edge crossings (edge_crossings.hpp), which are then kept
// here for a few seconds. When two or more of them fit wall ends after one
// and the same shift along the robot's heading, and no other shift fits as
// many, the estimate is moved by it.

#include <cstdint>
#include <deque>
#include <optional>

#include "geometry/geometry.hpp"
#include "localisation/edge_crossings.hpp"
#include "localisation/wall_ends.hpp"

namespace tino::localisation {

struct AlongRecoveryOptions {
  bool enabled = true;
  std::uint64_t keep_cycles = 80;  // 8 s: the rejected crossings that may agree
  double max_shift_mm = 2000;
  double min_shift_mm = 200;       // a smaller offset is the filter's to correct
  double agree_mm = 80;            // two crossings agree on shifts this close
  double distinct_mm = 250;        // a rival shift this far off with as much support: ambiguous
  int min_support = 3;             // crossings that agree
  double fit_sigmas = 3;           // a crossing fits an end after the shift within this many sigmas
  double sigma_after_mm = 100;     // along the heading, after a shift
  double max_turn_rad = 0.03;      // crossings made turning faster than this per reading are not kept
  double max_heading_change_rad = 0.09;  // 5 degrees: nor those made before a turn
  double max_wall_range_mm = 2500; // nor those of a wall farther than this
};

class AlongRecovery {
 public:
  explicit AlongRecovery(AlongRecoveryOptions options = {}) : options_(options) {}

  // A crossing the filter explained: the estimate is right along its way,
  // and the crossings it could not are noise (a sonar, a stray echo), not a jump.
  void explained() { kept_.clear(); }
  // A crossing the filter could not explain, seen at `cycle`: whether it is kept.
  bool rejected(const EdgeCrossing& crossing, std::uint64_t cycle);
  // The shift (map frame) along the heading of `now` that makes the kept
  // crossings fit wall ends, when one clearly does; the kept ones are then dropped.
  std::optional<geometry::Point> shift(const WallEnds& ends, const geometry::Pose& now, const geometry::Pose& odometry_now,
                                       double distance_scale, double turn_scale, const EdgeOptions& edges,
                                       std::uint64_t cycle);

  const AlongRecoveryOptions& options() const { return options_; }
  std::uint64_t shifts() const { return shifts_; }

 private:
  struct Kept {
    EdgeCrossing crossing;
    std::uint64_t cycle = 0;
  };
  AlongRecoveryOptions options_;
  std::deque<Kept> kept_;
  std::uint64_t shifts_ = 0;
};

}  // namespace tino::localisation
