// The 100-room ring's plan from the map's RobotHome in Corridor1 (issue 10
// §1): the whole top row, 34 corridor segments and 170 m whose walls only
// say where the robot is across the row. Along it, the localiser has the
// door jambs the side sonars' beams run off and onto (edge_crossings.hpp);
// before them the estimate drifted 2 % along the row and this plan failed
// (docs/from-map.md). In lock-step with the simulator, against its truth.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include "ring_lockstep.hpp"

using namespace tino;

namespace {

const map::Map& ring_map() {
  static const map::Map map = map::load_map(RING_MAP);
  return map;
}

void check_from_home(const std::vector<std::string>& closed) {
  test::RingRun run{closed, "COND_PLAN_FOR_Room100_2", test::kRingHome, 9000};
  const test::CycleCosts costs = test::run_ring_lockstep(ring_map(), run);
  const auto& end = costs.truth_end;
  MESSAGE(fmt::format("{} cycles, worst estimate error {:.0f} mm, {} edge corrections, {} along shifts; ends at ({:.0f}, {:.0f})",
                      costs.controller_cpu_us.size(), costs.worst_error_mm, costs.edge_corrections, costs.along_shifts,
                      end.x_mm, end.y_mm));
  CHECK(costs.outcome == activity::Outcome::succeeded);
  const auto& room = *ring_map().find_room("Room100");
  CHECK(end.x_mm > room.min.x + 300);
  CHECK(end.x_mm < room.max.x - 300);
  CHECK(end.y_mm > room.min.y + 300);
  CHECK(end.y_mm < room.max.y - 300);
  CHECK(costs.worst_error_mm < 300);
  CHECK(costs.edge_corrections > 20);  // the jambs did it: dozens of doors passed
}

}  // namespace

TEST_CASE("ring100 from RobotHome in Corridor1: the whole top row, in through Door101, the estimate within 300 mm") {
  check_from_home({});
}

TEST_CASE("ring100 from RobotHome: Door101 closed, round the ring and in through Door100, within 300 mm") {
  check_from_home({"Door101"});
}
