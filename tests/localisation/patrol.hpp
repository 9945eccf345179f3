#pragma once
// PATROL of the office (thesis 8.2) in lock-step with the simulator: the
// generated surveillance plans COND_PLAN_FOR_Room11, 12, 13 and 10 one after
// the other, from inside Room10, for a number of rounds, with the simulator's
// odometry errors; the estimate is compared with the simulator's truth at
// every cycle. Shared by the acceptance tests and the benchmark.

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "map/map.hpp"

namespace tino::test {

struct PatrolOptions {
  double distance_error = 0;   // tino-sim's --odometry-error
  double turn_error = 0;       // tino-sim's --odometry-turn-error
  bool localisation = true;
  bool echo_updates = true, segment_updates = false;
  int rounds = 3;
  std::uint64_t seed = 5;
  std::uint64_t max_cycles_per_plan = 3000;
  // Time the localisation step on its own (a shadow LPS and localiser fed
  // the same states): for the benchmark, twice the localisation work.
  bool time_localisation = false;
};

struct ErrorSample {
  double time_s = 0;
  double position_mm = 0;      // |estimate - truth|
  double heading_rad = 0;      // |estimate - truth|, wrapped
};

struct PatrolRun {
  std::vector<std::string> plans_succeeded;
  std::string failure;         // the plan and step that failed, if one did
  std::vector<ErrorSample> errors;  // one per cycle
  std::uint64_t corrections = 0;
  // The relocaliser (runtime/localisation/relocaliser.hpp): searches, resets,
  // and the lowest share of echoes near a wall over its window.
  std::uint64_t relocaliser_searches = 0, relocalisations = 0;
  double lowest_inlier_share = 1;
  // The CPU time of each controller cycle and (with time_localisation) of
  // the localisation step in it, the thread's own, so that other processes
  // taking the core do not count; and the wall time of each cycle.
  std::vector<std::chrono::nanoseconds> cycle_times, localisation_times, cycle_wall_times;
  bool completed(int rounds) const { return failure.empty() && plans_succeeded.size() == 4u * rounds; }
  double max_position_mm() const;
  double max_heading_rad() const;
};

PatrolRun run_patrol(const map::Map& office, const PatrolOptions& options);

const map::Map& office_map();

}  // namespace tino::test
