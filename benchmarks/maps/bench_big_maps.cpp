// bench_big_maps: what a big generated building costs the simulator and the
// robot's control cycle (docs/from-map.md). Two parts:
//  - the wall queries, with the segment grid (map/segment_grid.hpp) and with
//    a scan of every wall as before it, on rings of 100 and 1,000 rooms, at
//    points along the corridors where the robot drives: a sonar ray (5 m), a
//    clearance (the simulator asks two per 10 ms physics step), the
//    localiser's walls within 5 m (once per control cycle);
//  - the 100-room ring's plan in lock-step with the simulator, each cycle's
//    CPU time, simulator and controller apart.
// Times are the thread's CPU time, so that the machine's other load does not
// count.
#include <fmt/format.h>
#include <time.h>

#include <CLI/CLI.hpp>
#include <functional>
#include <random>

#include "generator/ring_building.hpp"
#include "map/segment_grid.hpp"
#include "ring_lockstep.hpp"
#include "wall_scans.hpp"

using namespace tino;

namespace {

double thread_cpu_us() {
  timespec t{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) / 1e3;
}

// Microseconds per call of `query` on `n` points.
double per_call_us(int n, const std::function<void(int)>& query) {
  const double begin = thread_cpu_us();
  for (int i = 0; i < n; ++i) query(i);
  return (thread_cpu_us() - begin) / n;
}

void wall_queries(int rooms, int n) {
  const map::Map map = map::parse_map(bench::ring_building_map(rooms).map_text);
  const sim::World world(map);
  const localisation::WallMap walls(map);
  const map::Box box = map::SegmentGrid(world.walls()).bounds();
  // Points in the two rows of corridors, headings all round.
  std::mt19937 random(3);
  std::uniform_real_distribution<double> x(box.min.x + 1000, box.max.x - 1000), lane(-800, 800), heading(-3.14159, 3.14159);
  std::vector<map::Point> points;
  std::vector<double> headings;
  for (int i = 0; i < n; ++i) {
    points.push_back({x(random), (i % 2 ? 13000 : 6000) + lane(random)});
    headings.push_back(heading(random));
  }
  double sink = 0;
  const double ray = per_call_us(n, [&](int i) { sink += world.cast_ray(points[i], headings[i], 5000).has_value(); });
  const double ray_scan =
      per_call_us(n, [&](int i) { sink += test::scan_ray(world.walls(), points[i], headings[i], 5000).has_value(); });
  const double clearance = per_call_us(n, [&](int i) { sink += world.clearance(points[i]); });
  const double clearance_scan = per_call_us(n, [&](int i) { sink += test::scan_clearance(world.walls(), points[i]); });
  const double near = per_call_us(n, [&](int i) { sink += static_cast<double>(walls.near(points[i], 5000).size()); });
  const double near_scan =
      per_call_us(n, [&](int i) { sink += static_cast<double>(test::scan_near(walls, points[i], 5000).size()); });
  fmt::print("{:5} rooms, {:5} walls | ray {:6.2f} us (scan {:7.2f}) | clearance {:6.2f} us (scan {:7.2f}) | "
             "walls within 5 m {:6.2f} us (scan {:7.2f}){}\n",
             rooms, world.walls().size(), ray, ray_scan, clearance, clearance_scan, near, near_scan, sink < 0 ? "!" : "");
  // Per 100 ms cycle: 10 physics steps of two clearances, 7 sonars of 7 rays (pion1m); one near() in the controller.
  fmt::print("{:19}  per cycle: simulator {:.0f} us (scan {:.0f}), localiser's walls {:.0f} us (scan {:.0f})\n", "",
             20 * clearance + 49 * ray, 20 * clearance_scan + 49 * ray_scan, near, near_scan);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_big_maps: the simulator's and the controller's costs on generated buildings"};
  int runs = 3, points = 20000;
  app.add_option("--runs", runs, "lock-step runs of the 100-room plan, in each world")->check(CLI::Range(1, 100));
  app.add_option("--points", points, "query points per map")->check(CLI::Range(100, 10000000));
  CLI11_PARSE(app, argc, argv);

  for (const int rooms : {100, 1000}) wall_queries(rooms, points);

  const map::Map ring100 = map::load_map(RING_MAP);
  for (const auto& [world, closed] : std::vector<std::pair<std::string, std::vector<std::string>>>{
           {"Door101 open", {}}, {"Door101 closed", {"Door101"}}}) {
    test::CycleCosts all;
    for (int run = 0; run < runs; ++run) {
      test::CycleCosts costs = test::run_ring_lockstep(ring100, closed);
      all.simulator_cpu_us.insert(all.simulator_cpu_us.end(), costs.simulator_cpu_us.begin(), costs.simulator_cpu_us.end());
      all.controller_cpu_us.insert(all.controller_cpu_us.end(), costs.controller_cpu_us.begin(), costs.controller_cpu_us.end());
      all.outcome = costs.outcome;
    }
    const auto simulator = test::summarise(all.simulator_cpu_us), controller = test::summarise(all.controller_cpu_us);
    fmt::print("ring100 plan, {:14}: {} cycles ({}) | simulator {:.0f} us mean, {:.0f} median, {:.0f} p99, {:.0f} max | "
               "controller {:.0f} us mean, {:.0f} median, {:.0f} p99, {:.0f} max\n",
               world, all.controller_cpu_us.size() / runs, activity::to_string(all.outcome), simulator.mean, simulator.median,
               simulator.p99, simulator.max, controller.mean, controller.median, controller.p99, controller.max);
  }
}
