#include "patrol.hpp"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "activity/scripted_executor.hpp"
#include "geometry/geometry.hpp"
#include "localisation/localiser.hpp"
#include "mission/lockstep.hpp"
#include "robot/controller.hpp"
#include "robot/pioneer_adapter.hpp"
#include "sim/simulation.hpp"
#include "surveillance_activities.hpp"

namespace tino::test {

namespace {

using clock_type = std::chrono::steady_clock;

std::chrono::nanoseconds thread_cpu_time() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return std::chrono::seconds(now.tv_sec) + std::chrono::nanoseconds(now.tv_nsec);
}

// After EnterD2: a metre into Room10, facing into it. PATROL's first plan
// starts here (COND_PLAN_FOR_Room11 plans from Room10) and every round ends here.
constexpr geometry::Pose kInRoom10{8950, 10000, std::numbers::pi / 2};

activity::Activity plan(int index) {
  namespace plans = generated::surveillance;
  switch (index % 4) {
    case 0: return plans::COND_PLAN_FOR_Room11();
    case 1: return plans::COND_PLAN_FOR_Room12();
    case 2: return plans::COND_PLAN_FOR_Room13();
    default: return plans::COND_PLAN_FOR_Room10();
  }
}

}  // namespace

const map::Map& office_map() {
  static const map::Map map = map::load_map(TINO_SOURCE_DIR "/kb/office.map");
  return map;
}

double PatrolRun::max_position_mm() const {
  double worst = 0;
  for (const auto& e : errors) worst = std::max(worst, e.position_mm);
  return worst;
}

double PatrolRun::max_heading_rad() const {
  double worst = 0;
  for (const auto& e : errors) worst = std::max(worst, e.heading_rad);
  return worst;
}

PatrolRun run_patrol(const map::Map& office, const PatrolOptions& options) {
  sim::SimulationOptions sim_options;
  sim_options.seed = options.seed;
  sim_options.start = kInRoom10;
  sim_options.odometry_distance_error = options.distance_error;
  sim_options.odometry_turn_error = options.turn_error;
  sim::Simulation simulation(sim::World(office), *pioneer::find_robot_params("pion1m"), {}, sim_options);
  LockStep lockstep(simulation);
  localisation::LocaliserOptions localiser_options;
  localiser_options.enabled = options.localisation;
  localiser_options.echo_updates = options.echo_updates;
  localiser_options.segment_updates = options.segment_updates;
  robot::Controller controller(office, robot::body_of(simulation.params()), kInRoom10);
  // The localiser is a value: replacing it before the first cycle configures it.
  controller.localiser() = localisation::Localiser(office, localiser_options);

  // A shadow of the controller's LPS and localiser, fed the same states: the
  // same computation, timed on its own.
  behaviors::Lps shadow_lps(office, robot::body_of(simulation.params()), kInRoom10);
  localisation::Localiser shadow(office, localiser_options);

  PatrolRun run;
  for (int index = 0; index < 4 * options.rounds && run.failure.empty(); ++index) {
    controller.start(plan(index));
    std::uint64_t cycles = 0;
    while (controller.running() && cycles++ < options.max_cycles_per_plan) {
      const auto& state = lockstep.advance();
      const auto begin = clock_type::now();
      const auto cpu_begin = thread_cpu_time();
      const auto command = controller.cycle(state);
      run.cycle_times.push_back(thread_cpu_time() - cpu_begin);
      run.cycle_wall_times.push_back(clock_type::now() - begin);
      lockstep.command(command);

      if (options.time_localisation) {
        shadow_lps.update(state);
        const auto shadow_begin = thread_cpu_time();
        if (shadow.enabled()) shadow_lps.relocate(shadow.update(shadow_lps));
        run.localisation_times.push_back(thread_cpu_time() - shadow_begin);
      }

      const auto& truth = simulation.truth().pose;
      const auto& estimate = controller.lps().pose();
      run.errors.push_back({simulation.time_s(), std::hypot(estimate.x_mm - truth.x_mm, estimate.y_mm - truth.y_mm),
                            std::abs(geometry::normalise_angle(estimate.th_rad - truth.th_rad))});
    }
    const auto& trace = controller.executor().trace();
    if (controller.running()) {
      controller.stop_all();
      run.failure = fmt::format("round {}, plan {}: still running after {} cycles", index / 4 + 1, index % 4,
                                cycles - 1);
    } else if (controller.executor().outcome() != activity::Outcome::succeeded) {
      run.failure = fmt::format("round {}, plan {}: {} after {}", index / 4 + 1, index % 4,
                                activity::to_string(controller.executor().outcome()),
                                trace.empty() ? std::string("nothing") : describe(trace.back()));
    } else {
      run.plans_succeeded.push_back(fmt::format("round {}: {} steps", index / 4 + 1, trace.size()));
    }
  }
  lockstep.command({});
  run.corrections = controller.localiser().corrections();
  const auto& relocaliser = controller.localiser().relocaliser();
  run.relocaliser_searches = relocaliser.searches();
  run.relocalisations = relocaliser.relocalisations();
  run.lowest_inlier_share = relocaliser.lowest_inlier_share();
  return run;
}

}  // namespace tino::test
