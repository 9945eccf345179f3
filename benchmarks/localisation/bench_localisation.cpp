// Localisation benchmark (issue 10, section 1): three PATROL rounds of the
// office in lock-step with tino-sim's odometry errors, with and without
// localisation. Prints the localisation step's cost per cycle and the whole
// control cycle's (median, p95, max; CPU time of the thread, and the cycle's
// wall time, which on a shared machine includes being preempted), the worst
// error against the simulator's truth, the relocaliser's search (at once,
// and spread over cycles at its budget of poses per cycle), and with --svg writes the
// error-over-time plot: docs/localisation-error.svg is
//   bench_localisation --odometry-error -0.05 --odometry-turn-error -0.05 --svg docs/localisation-error.svg

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <numbers>

#include "geometry/geometry.hpp"
#include "error_plot.hpp"
#include "localisation/beam_model.hpp"
#include "localisation/map_walls.hpp"
#include "localisation/relocaliser.hpp"
#include "patrol.hpp"

namespace {

using namespace tino;

struct Spread {
  double median_us = 0, p95_us = 0, max_us = 0;
  std::size_t at_max = 0, over_1ms = 0;  // the cycle of the maximum; cycles over 1 ms
};

Spread spread(std::vector<std::chrono::nanoseconds> times) {
  if (times.empty()) return {};
  const auto worst = std::max_element(times.begin(), times.end());
  const auto at_max = static_cast<std::size_t>(worst - times.begin());
  const auto over = static_cast<std::size_t>(
      std::count_if(times.begin(), times.end(), [](auto t) { return t > std::chrono::milliseconds(1); }));
  std::sort(times.begin(), times.end());
  auto at = [&](double q) {
    return std::chrono::duration<double, std::micro>(times[static_cast<std::size_t>(q * (times.size() - 1))]).count();
  };
  return {at(0.5), at(0.95), at(1.0), at_max, over};
}

std::chrono::nanoseconds thread_cpu() {
  timespec now{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return std::chrono::seconds(now.tv_sec) + std::chrono::nanoseconds(now.tv_nsec);
}

// Echoes of seven sonars at three poses 100 mm apart along Room12, as the
// last 1.5 s of a drive would leave them (in the frame of the last pose):
// about the 50 echoes of a search in the disturbed missions.
std::vector<localisation::RecentEcho> room12_echoes(const localisation::WallMap& walls, const geometry::Pose& truth) {
  std::vector<localisation::RecentEcho> echoes;
  for (int back = 0; back < 3; ++back) {
    for (const double heading_deg : {90.0, 30.0, 15.0, 0.0, -15.0, -30.0, -90.0}) {
      const double axis = tino::geometry::deg_to_rad(heading_deg);
      const map::Point sensor{100.0 * std::cos(axis) - 100.0 * back, 100.0 * std::sin(axis)};
      const double c = std::cos(truth.th_rad), s = std::sin(truth.th_rad);
      const map::Point at{truth.x_mm + c * sensor.x - s * sensor.y, truth.y_mm + s * sensor.x + c * sensor.y};
      double range = std::numeric_limits<double>::infinity();
      for (const auto& wall : walls.walls()) {
        if (wall.door) continue;
        if (const auto seen = localisation::expected_return(at, truth.th_rad + axis, 0.22, wall.segment))
          range = std::min(range, seen->range_mm);
      }
      if (range < 5000) echoes.push_back({sensor, axis, range});
    }
  }
  return echoes;
}

void print_relocaliser_cost() {
  const localisation::WallMap walls(test::office_map());
  const geometry::Pose truth{12000, 4000, 0.5}, estimate{12700, 4700, 0.25};
  const auto echoes = room12_echoes(walls, truth);
  localisation::Relocaliser at_once;
  (void)at_once.search(walls, estimate, echoes);  // builds the distance field: not the search's cost
  const auto began = thread_cpu();
  const auto found = at_once.search(walls, estimate, echoes);
  const double whole_ms = std::chrono::duration<double, std::milli>(thread_cpu() - began).count();

  localisation::Relocaliser spread_out;
  (void)spread_out.search(walls, estimate, echoes);
  spread_out.begin_search(walls, estimate, echoes);
  std::vector<std::chrono::nanoseconds> steps;
  while (spread_out.searching()) {
    const auto before = thread_cpu();
    (void)spread_out.search_step(spread_out.options().poses_per_cycle);
    steps.push_back(thread_cpu() - before);
  }
  const Spread step = spread(steps);
  fmt::print("relocaliser search, {} echoes, {} poses{}:\n", echoes.size(), found ? found->candidates : 0,
             found ? "" : " (found nothing)");
  fmt::print("  at once: {:.1f} ms of CPU in one cycle\n", whole_ms);
  fmt::print("  spread over {} cycles at {} poses a cycle: median {:.0f} us, max {:.0f} us a cycle (cycle {}), {} over 1 ms\n",
             steps.size(), spread_out.options().poses_per_cycle, step.median_us, step.max_us, step.at_max, step.over_1ms);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Localisation against the map: cost per cycle and error against the simulator's truth");
  test::PatrolOptions options;
  options.distance_error = 0.05;
  options.turn_error = 0.05;
  options.time_localisation = true;
  std::string svg;
  bool trace = false;
  app.add_option("--odometry-error", options.distance_error, "odometry's distance scale error")->capture_default_str();
  app.add_option("--odometry-turn-error", options.turn_error, "odometry's turn scale error")->capture_default_str();
  app.add_option("--rounds", options.rounds, "PATROL rounds")->capture_default_str();
  app.add_option("--seed", options.seed, "the simulator's sonar noise seed")->capture_default_str();
  app.add_option("--svg", svg, "write the error-over-time plot, with and without localisation");
  app.add_flag("--trace", trace, "print the error every second of robot time");
  app.add_option("--echo-updates", options.echo_updates, "correct from each echo")->capture_default_str();
  app.add_option("--segment-updates", options.segment_updates, "correct from wall segments")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  print_relocaliser_cost();

  using tino::geometry::rad_to_deg;

  std::vector<test::PatrolRun> runs;
  for (const bool localisation : {true, false}) {
    auto run_options = options;
    run_options.localisation = localisation;
    auto run = test::run_patrol(test::office_map(), run_options);
    const Spread step = spread(run.localisation_times), cycle = spread(run.cycle_times),
                 wall = spread(run.cycle_wall_times);
    fmt::print("{} localisation, odometry errors {:+.0f}% distance, {:+.0f}% turn, {} rounds:\n",
               localisation ? "with" : "without", options.distance_error * 100, options.turn_error * 100,
               options.rounds);
    fmt::print("  {} ({} plans succeeded), {} cycles ({:.0f} s of robot time), {} corrections\n",
               run.failure.empty() ? "completed" : run.failure, run.plans_succeeded.size(), run.errors.size(),
               tino::geometry::cycles_to_seconds(run.errors.size()), run.corrections);
    fmt::print("  worst error against the truth: {:.0f} mm, {:.2f} deg\n", run.max_position_mm(),
               rad_to_deg(run.max_heading_rad()));
    if (localisation)
      fmt::print("  localisation step, CPU per cycle:   median {:6.1f} us, p95 {:6.1f} us, max {:7.1f} us\n",
                 step.median_us, step.p95_us, step.max_us);
    fmt::print("  whole control cycle, CPU per cycle: median {:6.1f} us, p95 {:6.1f} us, max {:7.1f} us (cycle {}), "
               "{} cycles over 1 ms\n",
               cycle.median_us, cycle.p95_us, cycle.max_us, cycle.at_max, cycle.over_1ms);
    fmt::print("  whole control cycle, wall time:     median {:6.1f} us, p95 {:6.1f} us, max {:7.1f} us\n",
               wall.median_us, wall.p95_us, wall.max_us);
    if (trace)
      for (std::size_t i = 0; i < run.errors.size(); i += 10)
        fmt::print("    {:6.1f} s  {:5.0f} mm  {:5.2f} deg\n", run.errors[i].time_s, run.errors[i].position_mm,
                   rad_to_deg(run.errors[i].heading_rad));
    runs.push_back(std::move(run));
  }
  if (!svg.empty()) {
    test::write_error_plot(svg,
                           fmt::format("PATROL, 3 rounds, odometry {:+.0f}% distance and {:+.0f}% turn",
                                       options.distance_error * 100, options.turn_error * 100),
                           {{"with localisation", runs[0].errors}, {"odometry only", runs[1].errors}});
    fmt::print("wrote {}\n", svg);
  }
  return runs[0].completed(options.rounds) ? 0 : 1;
}
