#pragma once
// The 100-room ring's plan (COND_PLAN_FOR_Room100 from Corridor28, the
// activities tinoc wrote for ring100.kb) run in lock-step with the simulator,
// each cycle's cost timed apart: the simulator's (physics and the sonar's
// rays) and the controller's (LPS, localiser, behaviors, blender). For the
// cost test in test_big_maps.cpp and benchmarks/maps.

#include <string>
#include <vector>

#include "activity/activity.hpp"
#include "map/map.hpp"
#include "sim/simulation.hpp"

namespace tino::test {

// Where the plan starts: the middle of Corridor28, facing along the row.
inline constexpr geometry::Pose kRingStart{139500, 13000, 0};

// The map's RobotHome, in Corridor1 at the top row's far end: from there the
// plan drives the whole 170 m row (the second task of ring100_activities).
inline constexpr geometry::Pose kRingHome{4500, 13000, 0};

// Per cycle, microseconds; and the estimate against the simulator's truth.
struct CycleCosts {
  std::vector<double> simulator_wall_us, simulator_cpu_us;
  std::vector<double> controller_wall_us, controller_cpu_us;
  activity::Outcome outcome = activity::Outcome::stopped;
  double worst_error_mm = 0;  // |estimate - truth|, the worst cycle
  geometry::Pose truth_end;
  std::uint64_t edge_corrections = 0, along_shifts = 0;
};

struct RingRun {
  std::vector<std::string> closed_doors;
  std::string activity = "COND_PLAN_FOR_Room100";  // from Corridor28
  geometry::Pose start = kRingStart;
  std::size_t max_cycles = 4000;
};

CycleCosts run_ring_lockstep(const map::Map& ring100, const RingRun& run);
inline CycleCosts run_ring_lockstep(const map::Map& ring100, const std::vector<std::string>& closed_doors,
                                    std::size_t max_cycles = 4000) {
  return run_ring_lockstep(ring100, RingRun{closed_doors, "COND_PLAN_FOR_Room100", kRingStart, max_cycles});
}

struct CostSummary {
  double mean = 0, median = 0, p99 = 0, max = 0;
};
CostSummary summarise(std::vector<double> us);

}  // namespace tino::test
