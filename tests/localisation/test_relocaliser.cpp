// The relocaliser on its own (runtime/localisation/relocaliser.hpp): echoes
// made from the office map at a true pose, by the beam model, scored from an
// estimate a metre off and from the truth.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

#include "geometry/geometry.hpp"
#include "localisation/beam_model.hpp"
#include "localisation/map_walls.hpp"
#include "localisation/relocaliser.hpp"
#include "patrol.hpp"

using namespace tino;
using namespace tino::localisation;

namespace {

using tino::geometry::deg_to_rad;

// Sixteen sonars round the robot, each reading the nearest wall in its beam
// (door gaps are open), as the simulator's do without noise.
std::vector<RecentEcho> echoes_at(const WallMap& walls, const geometry::Pose& truth) {
  std::vector<RecentEcho> echoes;
  for (int i = 0; i < 16; ++i) {
    const double axis = i * deg_to_rad(22.5);
    const map::Point sensor{200 * std::cos(axis), 200 * std::sin(axis)};
    const double c = std::cos(truth.th_rad), s = std::sin(truth.th_rad);
    const map::Point at{truth.x_mm + c * sensor.x - s * sensor.y, truth.y_mm + s * sensor.x + c * sensor.y};
    double range = std::numeric_limits<double>::infinity();
    for (const auto& wall : walls.walls()) {
      if (wall.door) continue;
      if (const auto seen = expected_return(at, truth.th_rad + axis, 0.22, wall.segment)) range = std::min(range, seen->range_mm);
    }
    if (range < 5000) echoes.push_back({sensor, axis, range});
  }
  return echoes;
}

}  // namespace

TEST_CASE("relocaliser: a metre and 15 degrees off in Room12, the search finds the true pose and says it is clearly better") {
  const WallMap walls(test::office_map());
  const geometry::Pose truth{12000, 4000, deg_to_rad(30)};
  const geometry::Pose estimate{12700, 4700, deg_to_rad(15)};
  Relocaliser relocaliser;
  const auto found = relocaliser.search(walls, estimate, echoes_at(walls, truth));
  REQUIRE(found);
  CHECK(std::hypot(found->pose.x_mm - truth.x_mm, found->pose.y_mm - truth.y_mm) < 100);
  CHECK(std::abs(found->pose.th_rad - truth.th_rad) < deg_to_rad(3));
  CHECK(found->inlier_share > 0.9);
  CHECK(found->estimate_inlier_share < 0.5);
  // In a room every direction is seen: the covariance is tight.
  CHECK(std::sqrt(found->covariance(0, 0)) < 150);
  CHECK(std::sqrt(found->covariance(1, 1)) < 150);
  CHECK(relocaliser.relocalisations() == 1);
}

TEST_CASE("relocaliser: at the true pose nothing is clearly better, and a search finds nothing to reset to") {
  const WallMap walls(test::office_map());
  const geometry::Pose truth{12000, 4000, deg_to_rad(30)};
  Relocaliser relocaliser;
  CHECK_FALSE(relocaliser.search(walls, truth, echoes_at(walls, truth)));
  CHECK(relocaliser.searches() == 1);
  CHECK(relocaliser.relocalisations() == 0);
}

TEST_CASE("relocaliser: lost only when the echoes stay far from the walls and the filter uses next to none for its window while the robot moves") {
  const WallMap walls(test::office_map());
  const geometry::Pose truth{12000, 4000, deg_to_rad(30)};
  const geometry::Pose off{12700, 4700, deg_to_rad(15)};
  const auto echoes = echoes_at(walls, truth);
  const std::uint64_t window = RelocaliserOptions{}.lost_window_cycles;

  Relocaliser tracking;
  for (std::uint64_t cycle = 0; cycle < 3 * window; ++cycle) CHECK_FALSE(tracking.lost(walls, truth, echoes, 0, 20, 0));
  CHECK(tracking.lowest_inlier_share() > 0.9);

  Relocaliser standing;
  for (std::uint64_t cycle = 0; cycle < 3 * window; ++cycle) CHECK_FALSE(standing.lost(walls, off, echoes, 0, 0, 0));

  Relocaliser moving;
  bool lost = false;
  std::uint64_t cycles = 0;
  while (!lost && cycles < 3 * window) lost = moving.lost(walls, off, echoes, 0, 20, 0), ++cycles;
  CHECK(lost);
  CHECK(cycles == window);  // not before a full window

  // The filter still matching a few echoes a cycle (the walls beside an
  // obstacle the map does not know): not lost.
  Relocaliser matching;
  for (std::uint64_t cycle = 0; cycle < 3 * window; ++cycle) CHECK_FALSE(matching.lost(walls, off, echoes, 3, 20, 0));
}

TEST_CASE("relocaliser: a search spread over cycles scores at most its budget a cycle and ends where the one-shot search does") {
  const WallMap walls(test::office_map());
  const geometry::Pose truth{12000, 4000, deg_to_rad(30)};
  const geometry::Pose estimate{12700, 4700, deg_to_rad(15)};
  const auto echoes = echoes_at(walls, truth);
  Relocaliser at_once;
  const auto expected = at_once.search(walls, estimate, echoes);
  REQUIRE(expected);

  Relocaliser spread;
  spread.begin_search(walls, estimate, echoes);
  std::optional<Relocalisation> found;
  int cycles = 0;
  while (spread.searching()) {
    found = spread.search_step(spread.options().poses_per_cycle);
    ++cycles;
    if (spread.searching()) CHECK_FALSE(found);
  }
  REQUIRE(found);
  MESSAGE(expected->candidates, " poses in ", cycles, " cycles");
  // Every pose scored, no cycle more than its budget.
  CHECK(found->candidates == expected->candidates);
  CHECK(cycles >= expected->candidates / spread.options().poses_per_cycle);
  CHECK(cycles <= expected->candidates / spread.options().poses_per_cycle + 2);
  CHECK(found->pose.x_mm == expected->pose.x_mm);
  CHECK(found->pose.y_mm == expected->pose.y_mm);
  CHECK(found->pose.th_rad == expected->pose.th_rad);
  CHECK(found->covariance.isApprox(expected->covariance));
  CHECK(spread.searches() == 1);
  CHECK(spread.relocalisations() == 1);
}
