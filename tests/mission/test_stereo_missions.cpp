// The thesis's missions with the stereo head (issue 11, section 2): tino-sim
// streams its rendered pair beside the protocol, the robot ranges it on its
// own thread, and the range lines join the LPS. Room12 with every door
// sensed by SenseDoorStereo (tests/data/office_stereo.kb), in each door
// world of the plan (Fig. 8.2); LIGHTS_PATROL with DetectLight reading the
// camera instead of the photocell. Judged by the simulator's truth; the SVGs
// draw a range line every second.
#include <doctest/doctest.h>

#include <fmt/format.h>

#include "mission.hpp"
#include "office_stereo_activities.hpp"
#include "patrol/patrol.hpp"

using namespace tino;

namespace {

using Rooms = std::vector<std::string>;

test::Mission room12_by_stereo(std::string name, bool door4, bool door8, test::MissionTruth truth) {
  return {.name = std::move(name),
          .activity = generated::office_stereo::COND_PLAN_FOR_Room12,
          .world = {.doors = {{"Door4", door4}, {"Door8", door8}}},
          .truth = std::move(truth),
          .camera = true};
}

void check_sensed_by_stereo(const test::MissionRun& run) {
  int sensed = 0;
  for (const auto& entry : run.trace) {
    if (!entry.proposition) continue;
    ++sensed;
    CHECK(describe(entry.behavior).starts_with("SenseDoorStereo("));
  }
  CHECK(sensed > 0);
  CHECK(run.range_lines > 0);
  MESSAGE(fmt::format("{} range lines taken up in {} cycles", run.range_lines, run.report.cycles));
}

}  // namespace

TEST_CASE("stereo mission: Door4 open, Door8 closed - SenseDoorStereo sees Door4 open, in through it") {
  const auto run = test::check_mission(
      room12_by_stereo("room12-stereo-door4", true, false, {.ends_in = "Room12", .rooms_in_order = {{"Room12"}}}));
  check_sensed_by_stereo(run);
}
TEST_CASE("stereo mission: Door4 closed, Door8 open - SenseDoorStereo sees both, round the U and in through Door8") {
  const auto run = test::check_mission(
      room12_by_stereo("room12-stereo-door8", false, true, {.ends_in = "Room12", .rooms_in_order = {{"Room12"}}}));
  check_sensed_by_stereo(run);
}
TEST_CASE("stereo mission: both doors closed - SenseDoorStereo sees both closed, the plan fails at Door8") {
  const auto run = test::check_mission(room12_by_stereo(
      "room12-stereo-closed", false, false, {.ends_in = "Corridor7", .rooms_in_order = std::vector<std::string>{}}));
  check_sensed_by_stereo(run);
}

TEST_CASE("stereo mission: LIGHTS_PATROL by camera, Room12's light on - Room10 and Room11 dark, stops in Room12") {
  const auto run = test::check_mission({.name = "lights-patrol-camera",
                                        .activity = [] { return examples::LIGHTS_PATROL(1); },
                                        .world = {.lights = {{"Room12", true}}},
                                        .truth = {.ends_in = "Room12", .rooms_in_order = Rooms{"Room10", "Room11", "Room12"}},
                                        .speed = 25,
                                        .camera = true});
  REQUIRE_FALSE(run.trace.empty());
  CHECK(run.trace.back().action == "DetectLightRoom12");
  CHECK(run.trace.back().sensed);
  CHECK(run.range_lines > 0);
}
