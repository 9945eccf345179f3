// Beam edges crossing wall ends (edge_crossings.hpp, wall_ends.hpp): the
// along-corridor observation, on the office's Corridor1 and Door4's jambs.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "localisation/edge_crossings.hpp"
#include "geometry/geometry.hpp"
#include "localisation/map_walls.hpp"
#include "localisation/wall_ends.hpp"
#include "patrol.hpp"

using namespace tino;
using namespace tino::localisation;

namespace {

using tino::geometry::deg_to_rad;

const WallEnd* end_at(const WallEnds& ends, double x, double y) {
  for (const auto& end : ends.ends())
    if (std::hypot(end.at.x - x, end.at.y - y) < 1) return &end;
  return nullptr;
}

// The right-hand sonar of a robot driving east along Corridor1 (y = 8000):
// its lobe's trailing edge passes Door4's west jamb (12000, 7000) when the
// sensor is 900 tan(12.5 deg) = 199.5 mm east of it, the robot at x = 12099.5.
EdgeCrossing leaving_the_wall(double before_x, double after_x) {
  return {{100, -100}, deg_to_rad(-90), 900, true, {before_x, 8000, 0}, {after_x, 8000, 0}};
}

}  // namespace

TEST_CASE("wall ends: door jambs are ends, each with the direction its wall runs from it") {
  const WallMap walls(test::office_map());
  const WallEnds ends(walls);
  const auto* west_jamb = end_at(ends, 12000, 7000);
  REQUIRE(west_jamb);
  CHECK(west_jamb->inward.x == doctest::Approx(-1));  // the wall runs west from the jamb
  CHECK(end_at(ends, 12900, 7000));
  CHECK(end_at(ends, 8500, 9000));  // Door2
  CHECK(end_at(ends, 9400, 9000));
  // Each end carries the unit direction its wall runs from it.
  for (const auto& end : ends.ends()) CHECK(std::hypot(end.inward.x, end.inward.y) == doctest::Approx(1));
}

TEST_CASE("edge crossing: fits the jamb where the robot is, is off by the error along, and refuses the wrong kind") {
  const WallMap walls(test::office_map());
  const WallEnds ends(walls);
  const WallEnd& jamb = *end_at(ends, 12000, 7000);
  const EdgeOptions options;
  const EdgeCrossing crossing = leaving_the_wall(12080, 12120);
  const geometry::Pose odometry = crossing.after;

  // The estimate where the robot is: the end sits on the edge, within a few millimetres.
  const auto fit = crossing_fit({12120, 8000, 0}, odometry, 1, 1, crossing, jamb, options);
  REQUIRE(fit);
  CHECK(std::abs(fit->outside_mm) < 5);
  CHECK(std::sqrt(fit->variance_mm2) < 40);  // about the step over sqrt(12), the edge's 1.5 degrees at 920 mm

  // 300 mm ahead along the corridor: refused (the jamb is not at the
  // reading's range there) or off by nearly as much.
  const auto ahead = crossing_fit({12420, 8000, 0}, odometry, 1, 1, crossing, jamb, options);
  const bool says_so = !ahead || std::abs(ahead->outside_mm) > 250;
  CHECK(says_so);

  // The lobe moving onto the wall, not off it, cannot be this jamb's crossing driving east.
  EdgeCrossing onto = crossing;
  onto.opened = false;
  CHECK_FALSE(crossing_fit({12120, 8000, 0}, odometry, 1, 1, onto, jamb, options));
  // Nor can a reading of a wall 2 m away.
  EdgeCrossing far = crossing;
  far.wall_range_mm = 2000;
  CHECK_FALSE(crossing_fit({12120, 8000, 0}, odometry, 1, 1, far, jamb, options));
  // The far jamb is met by the lobe's other edge, the other way: not this crossing.
  CHECK_FALSE(crossing_fit({12120, 8000, 0}, odometry, 1, 1, crossing, *end_at(ends, 12900, 7000), options));
}
