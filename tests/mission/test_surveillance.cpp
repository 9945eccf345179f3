// The surveillance robot of the thesis's section 8.2 over the link: PATROL
// and LIGHTS_PATROL of examples/patrol (written by hand on tinoc's
// surveillance plans) for one round. PATROL's truth is the rooms the
// simulator's recorder saw the robot in, in order (Fig. 8.2); LIGHTS_PATROL
// with one light on stops in that room, as the plan predicts.
#include <doctest/doctest.h>

#include <numbers>

#include "mission.hpp"
#include "patrol/patrol.hpp"

using namespace tino;

namespace {

using Rooms = std::vector<std::string>;

// A metre into Room10 through Door2, facing into it: where PATROL starts
// (its first plan is Room11 from Room10) and where each round ends.
constexpr geometry::Pose kInRoom10{8950, 10000, std::numbers::pi / 2};

}  // namespace

TEST_CASE("mission: PATROL, one round from Room10 - Room11, Room12, Room13 and back to Room10") {
  test::check_mission({.name = "patrol",
                       .activity = [] { return examples::PATROL(1); },
                       .start = kInRoom10,
                       .truth = {.ends_in = "Room10",
                                 .rooms_in_order = Rooms{"Room10", "Room11", "Room12", "Room13", "Room10"}},
                       .speed = 25});
}

TEST_CASE("mission: LIGHTS_PATROL, one round with Room12's light on - Room10 and Room11 dark, stops in Room12") {
  const auto run = test::check_mission({.name = "lights-patrol",
                                        .activity = [] { return examples::LIGHTS_PATROL(1); },
                                        .world = {.lights = {{"Room12", true}}},
                                        .truth = {.ends_in = "Room12", .rooms_in_order = Rooms{"Room10", "Room11", "Room12"}},
                                        .speed = 25});
  REQUIRE_FALSE(run.trace.empty());
  CHECK(run.trace.back().action == "DetectLightRoom12");
  CHECK(run.trace.back().sensed);
}
