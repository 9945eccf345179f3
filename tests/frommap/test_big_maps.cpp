// Big generated maps in the simulator and the localiser: the segment grid
// (map/segment_grid.hpp) gives the very answers a scan of every wall gives,
// for sonar rays, clearances and the walls near the robot; and what a map of
// 100 rooms costs the simulator's cycle and the robot's control cycle, in
// lock-step on the plan of test_ring_robot.cpp.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "generator/ring_building.hpp"
#include "localisation/map_walls.hpp"
#include "map/segment_grid.hpp"
#include "ring_lockstep.hpp"
#include "sim/world.hpp"
#include "wall_scans.hpp"

using namespace tino;

namespace {

map::Map ring(int rooms) { return map::parse_map(bench::ring_building_map(rooms).map_text); }

}  // namespace

TEST_CASE("segment grid: a box returns every segment whose bounding box meets it, once, in order") {
  const std::vector<map::Segment> segments{{{0, 0}, {10000, 0}}, {{5000, -3000}, {5000, 3000}}, {{20000, 20000}, {20500, 20500}}};
  const map::SegmentGrid grid(segments, 1000);
  CHECK(grid.candidates(map::box_around({4900, 100}, {4900, 100}, 50)) == std::vector<std::uint32_t>{0});
  CHECK(grid.candidates(map::box_around({4900, 100}, {4900, 100}, 200)) == std::vector<std::uint32_t>{0, 1});
  CHECK(grid.candidates(map::box_around({20200, 20100}, {20200, 20100})) == std::vector<std::uint32_t>{2});
  CHECK(grid.candidates(map::box_around({-5000, -5000}, {-4000, -4000})).empty());
  CHECK(grid.candidates({{-1e300, -1e300}, {1e300, 1e300}}) == std::vector<std::uint32_t>{0, 1, 2});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_NOTHROW(grid.candidates({{nan, nan}, {nan, nan}}));
  CHECK(map::SegmentGrid({}, 1000).candidates({{0, 0}, {1, 1}}).empty());
  CHECK_THROWS_AS(map::SegmentGrid(segments, 0), std::invalid_argument);
}

TEST_CASE("the simulator's world on a ring of 300 rooms: rays and clearances are those of a scan of every wall") {
  sim::World world(ring(300));
  world.set_door_open("Door7", false);           // a closed door's gap is a wall: the grid is rebuilt
  world.add_obstacle({{20000, 12500}, {20400, 12900}});
  const auto& walls = world.walls();
  const map::Box bounds = map::SegmentGrid(walls).bounds();
  std::mt19937 random(5);
  std::uniform_real_distribution<double> x(bounds.min.x - 2000, bounds.max.x + 2000), y(bounds.min.y - 2000, bounds.max.y + 2000),
      heading(-std::numbers::pi, std::numbers::pi);
  for (int i = 0; i < 3000; ++i) {
    const map::Point p{x(random), y(random)};
    const double th = heading(random);
    CAPTURE(p.x);
    CAPTURE(p.y);
    CAPTURE(th);
    const auto hit = world.cast_ray(p, th, 5000);
    const auto expected = test::scan_ray(walls, p, th, 5000);
    REQUIRE(hit.has_value() == expected.has_value());
    if (hit) CHECK(hit->distance_mm == expected->distance_mm);
    CHECK(world.clearance(p) == test::scan_clearance(walls, p));
  }
}

TEST_CASE("the localiser's walls on a ring of 300 rooms: near() is a scan of every wall") {
  const localisation::WallMap walls(ring(300));
  std::mt19937 random(9);
  std::uniform_real_distribution<double> x(-2000, 480000), y(-2000, 21000), radius(0, 8000);
  for (int i = 0; i < 2000; ++i) {
    const map::Point p{x(random), y(random)};
    const double r = radius(random);
    CAPTURE(p.x);
    CAPTURE(p.y);
    CHECK(walls.near(p, r) == test::scan_near(walls, p, r));
  }
}

TEST_CASE("what 100 rooms cost: the simulator's cycle and the control cycle, in lock-step on the ring's plan") {
  const test::CycleCosts costs = test::run_ring_lockstep(map::load_map(RING_MAP), {"Door101"});
  REQUIRE(costs.outcome == activity::Outcome::succeeded);
  const auto simulator = test::summarise(costs.simulator_cpu_us), controller = test::summarise(costs.controller_cpu_us);
  MESSAGE(fmt::format("{} cycles, CPU time per cycle: simulator {:.0f} us mean, {:.0f} p99; controller {:.0f} us mean, "
                      "{:.0f} p99, {:.0f} max (of 100,000 us)",
                      costs.controller_cpu_us.size(), simulator.mean, simulator.p99, controller.mean, controller.p99,
                      controller.max));
#if defined(NDEBUG) && !defined(__SANITIZE_ADDRESS__)
  CHECK(controller.p99 < 1000);
  CHECK(simulator.p99 < 5000);  // 20 times faster than real time, more than the mission tests ask
#endif
}
