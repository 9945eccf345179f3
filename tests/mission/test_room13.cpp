// The office's task Room13 from Room12 (thesis section 8.2, the patrol's
// third leg, tino_office_activities' COND_PLAN_FOR_Room13) over the link,
// started at Room12's centre in each world of Door4, Door8 and Door6 that
// takes the plan down another branch. Door4 and Door8 are sensed from inside
// Room12 (SenseDoor goes in front of each first).
#include <doctest/doctest.h>

#include <numbers>

#include "mission.hpp"
#include "office_activities.hpp"

using namespace tino;

namespace {

test::Mission room13(std::string name, std::map<std::string, bool> doors, test::MissionTruth truth) {
  return {.name = std::move(name),
          .activity = generated::office::COND_PLAN_FOR_Room13,
          .world = {.doors = std::move(doors)},
          .start = geometry::Pose{12500, 4500, std::numbers::pi / 2},  // Room12's centre
          .truth = std::move(truth)};
}

using Rooms = std::vector<std::string>;

}  // namespace

TEST_CASE("mission: Room13 from Room12, Door4 and Door6 open - out by Door4, down Corridor5, into Room13") {
  test::check_mission(room13("room13-door4", {{"Door4", true}, {"Door6", true}},
                             {.ends_in = "Room13", .rooms_in_order = Rooms{"Room12", "Room13"}}));
}
TEST_CASE("mission: Room13 from Room12, Door4 closed, Door8 open - out by Door8, along Corridor7, into Room13") {
  test::check_mission(room13("room13-door8", {{"Door4", false}, {"Door8", true}, {"Door6", true}},
                             {.ends_in = "Room13", .rooms_in_order = Rooms{"Room12", "Room13"}}));
}
TEST_CASE("mission: Room13 from Room12, Door6 closed - the plan fails in front of it, in Corridor5") {
  test::check_mission(room13("room13-door6-closed", {{"Door4", true}, {"Door6", false}},
                             {.ends_in = "Corridor5", .rooms_in_order = Rooms{"Room12"}}));
}
TEST_CASE("mission: Room13 from Room12, Door4 and Door8 closed - the plan fails inside Room12") {
  test::check_mission(room13("room13-closed", {{"Door4", false}, {"Door8", false}},
                             {.ends_in = "Room12", .rooms_in_order = Rooms{"Room12"}}));
}
