// SenseDoor on the simulator in lock-step, from either side of every office
// door, open and closed, against the simulator's truth. The poses are where
// the plans leave the robot before they sense: a corridor's approach point
// (after FollowCorridor), a metre inside the room facing away from the door
// (after EnterDoor of that door), the room's centre (where a task such as
// Room13 from Room12 starts) and the corner of the room farthest from the
// door (after entering by another door, or putting a package down).
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "activity/activity.hpp"
#include "behaviors/artifacts.hpp"
#include "lockstep.hpp"
#include "robot/pioneer_adapter.hpp"
#include "support/office_map.hpp"

using namespace tino;
using activity::Outcome;

namespace {

using test::office_map;

struct Start {
  std::string where;  // for the test's messages
  geometry::Pose pose;
};

double heading_of(map::Point from, map::Point to) { return std::atan2(to.y - from.y, to.x - from.x); }

// 600 mm in from both walls, facing the room's centre.
geometry::Pose far_corner(const map::Room& room, map::Point gap) {
  const double x = std::abs(room.min.x - gap.x) > std::abs(room.max.x - gap.x) ? room.min.x + 600 : room.max.x - 600;
  const double y = std::abs(room.min.y - gap.y) > std::abs(room.max.y - gap.y) ? room.min.y + 600 : room.max.y - 600;
  return {x, y, heading_of({x, y}, {(room.min.x + room.max.x) / 2, (room.min.y + room.max.y) / 2})};
}

// The poses a plan senses `door` from, on its corridor side and its room side.
std::vector<Start> sensing_starts(const map::Door& door) {
  const map::Map& map = office_map();
  const behaviors::DoorPassage passage = behaviors::door_passage(map, door, 1000);
  const map::Corridor& corridor = behaviors::corridor_named(map, door.joins[0]);
  const map::Room& room = behaviors::room_named(map, door.joins[1]);
  const map::Point approach = behaviors::door_approach(map, corridor, door);
  const map::Point centre{(room.min.x + room.max.x) / 2, (room.min.y + room.max.y) / 2};
  // Arriving along the corridor from its far end, as FollowCorridor leaves it.
  const auto& line = corridor.centre_line;
  const map::Point far_end = std::hypot(line.a.x - approach.x, line.a.y - approach.y) >
                                     std::hypot(line.b.x - approach.x, line.b.y - approach.y)
                                 ? line.a
                                 : line.b;
  return {
      {fmt::format("{}, at its approach point", corridor.name), {approach.x, approach.y, heading_of(far_end, approach)}},
      {fmt::format("{}, a metre in, facing away", room.name),
       {passage.inside.x, passage.inside.y, heading_of(passage.gap_mid, passage.inside)}},
      {fmt::format("{}, at its centre, facing east", room.name), {centre.x, centre.y, 0}},
      {fmt::format("{}, in its corner farthest from the door", room.name), far_corner(room, passage.gap_mid)},
  };
}

activity::Activity sense_door(activity::Action action, std::string proposition, bool& open) {
  open = co_await activity::sense(action, proposition);
}

struct Sensed {
  Outcome outcome = Outcome::stopped;
  bool open = false;
  std::uint64_t cycles = 0;
  std::string why;
  bool stalled = false;
};

Sensed sense(const map::Door& door, bool truth, const geometry::Pose& start, std::uint64_t seed) {
  sim::Scenario scenario;
  scenario.doors = {{door.name, truth}};
  auto simulation = test::office_simulation(office_map(), scenario, "pion1m", seed, start);
  test::LockStep lockstep(simulation);
  Sensed sensed;
  sensed.open = !truth;
  executor::ExecutorHooks hooks;
  hooks.ended = [&](const activity::TraceEntry&, const std::string& why) { sensed.why = why; };
  robot::Controller controller(office_map(), robot::body_of(simulation.params()), start, hooks);
  const activity::Action action{"SenseOpen" + door.name, {"SenseDoor", {door.name}}, 1};
  controller.start(sense_door(action, "Open" + door.name, sensed.open));
  sensed.cycles = lockstep.run(controller, 600);
  sensed.outcome = controller.executor().outcome();
  for (const auto& sample : simulation.recorder().samples()) sensed.stalled = sensed.stalled || sample.stall;
  if (controller.running()) controller.stop_all();
  return sensed;
}

}  // namespace

TEST_CASE("lock-step: SenseDoor reads every office door right from either side, open and closed") {
  int runs = 0;
  for (const auto& door : office_map().doors) {
    for (const auto& start : sensing_starts(door)) {
      for (const bool truth : {true, false}) {
        for (const std::uint64_t seed : {3u, 8u}) {
          CAPTURE(door.name);
          CAPTURE(start.where);
          CAPTURE(truth);
          CAPTURE(seed);
          const Sensed sensed = sense(door, truth, start.pose, seed);
          MESSAGE(fmt::format("{} from {} ({}): {} {} after {} cycles {}", door.name, start.where,
                              truth ? "open" : "closed", to_string(sensed.outcome), sensed.open, sensed.cycles,
                              sensed.why));
          CHECK(sensed.outcome == Outcome::succeeded);
          CHECK(sensed.open == truth);
          CHECK_FALSE(sensed.stalled);
          ++runs;
        }
      }
    }
  }
  CHECK(runs == 5 * 4 * 2 * 2);
}

TEST_CASE("lock-step: SenseDoor from a place the door does not open on fails with the reason, without moving") {
  const map::Door& door4 = *office_map().find_door("Door4");
  const Sensed sensed = sense(door4, true, {6000, 4500, 0}, 3);  // Corridor5
  CHECK(sensed.outcome == Outcome::failed);
  CHECK(sensed.why == "Door4 joins Corridor1 and Room12, and the robot is in Corridor5");
  CHECK(sensed.cycles == 1);
}
