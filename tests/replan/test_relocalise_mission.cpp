// Issue 10 §3's fourth check: the simulator moves the robot a metre mid-run
// (SIM_SET_POSE; the odometry does not notice). The localiser finds itself
// lost, relocalises (runtime/localisation/relocaliser.hpp), the KA state
// follows the corrected pose, and the mission reaches its goal; all checked
// against the simulator's truth.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include <time.h>

#include "geometry/geometry.hpp"
#include "monitored_run.hpp"

namespace tino::generated::office { const char* knowledge(); }

using namespace tino;
using activity::Outcome;

namespace {

// The thread's own CPU time: other processes taking the core do not count.
double cpu_us() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) * 1e6 + static_cast<double>(now.tv_nsec) / 1e3;
}

double error_mm(const sim::Simulation& simulation, const robot::Controller& controller) {
  const auto& truth = simulation.truth().pose;
  const auto estimate = controller.lps().pose();
  return std::hypot(truth.x_mm - estimate.x_mm, truth.y_mm - estimate.y_mm);
}

struct Disturbed {
  test::MonitoredRun run;
  double error_after_jump_mm = 0;       // the first cycle after the jump
  std::uint64_t recovered_cycle = 0;     // the first cycle within 300 mm again (0: never)
  double worst_after_recovery_mm = 0;    // from then to the end
  std::uint64_t relocalisations = 0, searches = 0, along_shifts = 0;
  std::optional<localisation::Relocalisation> first;  // the first reset
  // CPU time of each cycle (simulator step and controller), with and without a search.
  std::vector<double> ordinary_us, search_us;
  double first_us = 0;
};

// Room12 with both doors open; at `jump_cycle` the robot is put `dx`, `dy`
// from where it truly is, its heading turned by `dth_deg`.
Disturbed run_disturbed(std::uint64_t jump_cycle, double dx, double dy, int dth_deg) {
  test::RunSetup setup{&test::office_map(), tino::generated::office::knowledge(), "COND_PLAN_FOR_Room12"};
  setup.scenario.doors = {{"Door4", true}, {"Door8", true}};
  Disturbed result;
  double cycle_start_us = 0;
  setup.before_cycle = [&](std::uint64_t cycle, sim::Simulation& simulation) {
    cycle_start_us = cpu_us();
    if (cycle != jump_cycle) return;
    const auto& now = simulation.truth().pose;
    simulation.set_true_pose({static_cast<std::int32_t>(std::lround(now.x_mm + dx)),
                              static_cast<std::int32_t>(std::lround(now.y_mm + dy)),
                              static_cast<std::int32_t>(std::lround(geometry::rad_to_deg(now.th_rad))) + dth_deg});
  };
  setup.after_cycle = [&](std::uint64_t cycle, const sim::Simulation& simulation, const robot::Controller& controller) {
    const double spent_us = cpu_us() - cycle_start_us;
    // The first cycle also plans and builds the relocaliser's distance field.
    if (cycle == 0) result.first_us = spent_us;
    else (controller.localiser().last_step().searched ? result.search_us : result.ordinary_us).push_back(spent_us);
    if (cycle < jump_cycle) return;
    const double error = error_mm(simulation, controller);
    if (cycle == jump_cycle) result.error_after_jump_mm = error;
    if (result.recovered_cycle == 0 && cycle > jump_cycle && error < 300) result.recovered_cycle = cycle;
    if (result.recovered_cycle != 0) result.worst_after_recovery_mm = std::max(result.worst_after_recovery_mm, error);
    const auto& step = controller.localiser().last_step();
    if (step.relocalised && !result.first) result.first = step.relocalised;
    const auto& relocaliser = controller.localiser().relocaliser();
    result.relocalisations = relocaliser.relocalisations();
    result.searches = relocaliser.searches();
    result.along_shifts = controller.localiser().along_recovery().shifts();
  };
  result.run = test::run_monitored(std::move(setup));
  return result;
}

// The mission's end by the simulator's truth, and the KA state agreeing with
// it: it knew Room12 at the end, where the robot truly is.
void check_in_room12(const test::MonitoredRun& run) {
  CHECK(run.outcome == Outcome::succeeded);
  CHECK(test::inside(*test::office_map().find_room("Room12"), run.truth, 300));
  CHECK(run.printed("knows Room12"));
}

}  // namespace

TEST_CASE("office Room12: the robot moved a metre in Corridor1 relocalises, the KA state follows, it reaches Room12") {
  // At 4 s the robot drives west along Corridor1 from RobotHome; it is put
  // 800 mm farther west and 600 mm north, across the corridor.
  const auto disturbed = run_disturbed(40, -800, 600, 0);
  const auto& run = disturbed.run;
  INFO(run.transcript());
  MESSAGE("searches ", disturbed.searches, ", relocalisations ", disturbed.relocalisations, ", recovered at cycle ",
       disturbed.recovered_cycle, ", worst after ", disturbed.worst_after_recovery_mm, " mm");
  auto ordinary = disturbed.ordinary_us;
  std::sort(ordinary.begin(), ordinary.end());
  auto searching = disturbed.search_us;
  std::sort(searching.begin(), searching.end());
  MESSAGE("CPU per cycle: the first ", disturbed.first_us, " us, then median ", ordinary[ordinary.size() / 2],
          " us, max ", ordinary.back(), " us; the search spread over ", searching.size(), " cycles, median ",
          searching.empty() ? 0.0 : searching[searching.size() / 2], " us, max ", searching.empty() ? 0.0 : searching.back(), " us");
  // Spread over cycles: a search is many cycles, not one.
  CHECK(searching.size() > 10);
  CHECK(disturbed.error_after_jump_mm > 900);  // the jump was not noticed by the odometry
  REQUIRE(disturbed.first);
  // The reset's covariance says what the echoes could not tell: where along
  // the corridor the robot is (x), not across it (y).
  const double along_sigma = std::sqrt(disturbed.first->covariance(0, 0));
  const double across_sigma = std::sqrt(disturbed.first->covariance(1, 1));
  MESSAGE("first reset: ", disturbed.first->estimate_inlier_share, " of the echoes near a wall at the estimate, ",
          disturbed.first->inlier_share, " at the new pose; sigma ", along_sigma, " mm along, ", across_sigma, " mm across");
  CHECK(disturbed.first->estimate_inlier_share < 0.4);
  CHECK(disturbed.first->inlier_share > 0.7);
  CHECK(along_sigma > across_sigma);
  REQUIRE(disturbed.recovered_cycle > 0);
  CHECK(disturbed.recovered_cycle < 40 + 60);  // within 6 s of the jump
  CHECK(disturbed.worst_after_recovery_mm < 300);
  check_in_room12(run);
}

TEST_CASE("office Room12: the robot moved 850 mm and turned 15 degrees at 12 s relocalises and reaches Room12") {
  const auto disturbed = run_disturbed(120, 600, 600, -15);
  const auto& run = disturbed.run;
  INFO(run.transcript());
  MESSAGE("searches ", disturbed.searches, ", relocalisations ", disturbed.relocalisations, ", recovered at cycle ",
          disturbed.recovered_cycle, ", worst after ", disturbed.worst_after_recovery_mm, " mm");
  CHECK(disturbed.error_after_jump_mm > 800);
  CHECK(disturbed.relocalisations >= 1);
  REQUIRE(disturbed.recovered_cycle > 0);
  CHECK(disturbed.recovered_cycle < 120 + 60);
  CHECK(disturbed.worst_after_recovery_mm < 300);
  check_in_room12(run);
}

TEST_CASE("office Room12: the robot moved a metre straight along Corridor1 is found by the door jambs, and reaches Room12") {
  // At 2.5 s the robot drives west along Corridor1; it is put a metre farther
  // west. Every echo still fits a wall (the relocaliser sees nothing wrong):
  // the jambs of the doors it passes are seen a metre from where the
  // estimate expects them, and agree on the shift (along_recovery.hpp).
  const auto disturbed = run_disturbed(25, -1000, 0, 0);
  const auto& run = disturbed.run;
  INFO(run.transcript());
  MESSAGE("searches ", disturbed.searches, ", along shifts ", disturbed.along_shifts, ", recovered at cycle ",
          disturbed.recovered_cycle, ", worst after ", disturbed.worst_after_recovery_mm, " mm");
  CHECK(disturbed.error_after_jump_mm > 900);
  CHECK(disturbed.along_shifts >= 1);
  REQUIRE(disturbed.recovered_cycle > 0);
  CHECK(disturbed.recovered_cycle < 25 + 100);  // within 10 s of the jump
  CHECK(disturbed.worst_after_recovery_mm < 300);
  check_in_room12(run);
}
