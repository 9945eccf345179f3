// The behaviors on the simulator in lock-step (no sockets): the office plan
// in each door world, sensing against the simulator's truth, a closed door
// refusing EnterDoor, an obstacle in the corridor.
#include <doctest/doctest.h>

#include <fmt/format.h>

#include "activity/activity.hpp"
#include "behaviors/artifacts.hpp"
#include "geometry/geometry.hpp"
#include "lockstep.hpp"
#include "office_activities.hpp"
#include "robot/pioneer_adapter.hpp"
#include "support/office_map.hpp"

using namespace tino;
using activity::Outcome;

namespace {

using test::office_map;

struct Mission {
  Outcome outcome = Outcome::stopped;
  std::vector<std::string> started;
  std::vector<std::string> ended;  // describe() of each entry with its reason
  std::uint64_t cycles = 0;
  geometry::Pose truth;
  bool stalled = false;  // the simulator refused a step into a wall at some point
};

Mission run_lockstep(sim::Scenario scenario, activity::Activity activity, std::uint64_t max_cycles = 3000,
                     std::optional<geometry::Pose> start = std::nullopt, std::uint64_t seed = 7) {
  auto simulation = test::office_simulation(office_map(), std::move(scenario), "pion1m", seed, start);
  test::LockStep lockstep(simulation);
  Mission mission;
  executor::ExecutorHooks hooks;
  hooks.ended = [&](const activity::TraceEntry& entry, const std::string& why) {
    mission.ended.push_back(fmt::format("{}{} @{}", describe(entry), why.empty() ? "" : " - " + why, entry.ended));
  };
  geometry::Pose home = robot::home_pose(office_map());
  if (start) home = {start->x_mm, start->y_mm, start->th_rad};
  robot::Controller controller(office_map(), robot::body_of(simulation.params()), home, hooks);
  controller.start(std::move(activity));
  mission.cycles = lockstep.run(controller, max_cycles);
  mission.outcome = controller.executor().outcome();
  for (const auto& entry : controller.executor().trace()) mission.started.push_back(entry.action);
  mission.truth = simulation.truth().pose;
  for (const auto& sample : simulation.recorder().samples()) mission.stalled = mission.stalled || sample.stall;
  if (controller.running()) controller.stop_all();
  return mission;
}

bool inside(const map::Room& room, const geometry::Pose& pose, double margin) {
  return pose.x_mm > room.min.x + margin && pose.x_mm < room.max.x - margin && pose.y_mm > room.min.y + margin &&
         pose.y_mm < room.max.y - margin;
}

}  // namespace

TEST_CASE("lock-step: the office plan reaches Room12 in each world where a door is open") {
  const auto& room12 = *office_map().find_room("Room12");
  struct World {
    bool door4, door8;
    std::vector<std::string> branch;
  };
  const std::vector<World> worlds{
      {true, true, {"FollowC1ToD4", "SenseOpenDoor4", "EnterD4"}},
      {true, false, {"FollowC1ToD4", "SenseOpenDoor4", "EnterD4"}},
      {false, true,
       {"FollowC1ToD4", "SenseOpenDoor4", "FollowC1ToC5", "FollowC5ToC7", "FollowC7ToD8", "SenseOpenDoor8", "EnterD8"}},
  };
  for (const auto& world : worlds) {
    CAPTURE(world.door4);
    CAPTURE(world.door8);
    sim::Scenario scenario;
    scenario.doors = {{"Door4", world.door4}, {"Door8", world.door8}};
    const auto mission = run_lockstep(scenario, generated::office::COND_PLAN_FOR_Room12());
    for (const auto& line : mission.ended) MESSAGE(line);
    CHECK(mission.outcome == Outcome::succeeded);
    CHECK(mission.started == world.branch);
    CHECK(inside(room12, mission.truth, 300));
    MESSAGE(fmt::format("{} cycles ({:.1f} s robot time), ends at ({:.0f}, {:.0f})", mission.cycles, geometry::cycles_to_seconds(mission.cycles),
                        mission.truth.x_mm, mission.truth.y_mm));
  }
}

namespace {

using activity::Action;
using activity::Activity;

const Action follow_to_door2{"FollowC1ToD2", {"FollowCorridor", {"Corridor1", "Door2"}}, 1};
const Action follow_to_door3{"FollowC1ToD3", {"FollowCorridor", {"Corridor1", "Door3"}}, 1};
const Action follow_to_door4{"FollowC1ToD4", {"FollowCorridor", {"Corridor1", "Door4"}}, 1};
const Action sense_door2{"SenseOpenDoor2", {"SenseDoor", {"Door2"}}, 1};
const Action sense_door3{"SenseOpenDoor3", {"SenseDoor", {"Door3"}}, 1};
const Action sense_door4{"SenseOpenDoor4", {"SenseDoor", {"Door4"}}, 1};
const Action enter_door3{"EnterD3", {"EnterDoor", {"Door3"}}, 1};
const Action enter_door4{"EnterD4", {"EnterDoor", {"Door4"}}, 1};
const Action exit_door4{"ExitD4", {"ExitDoor", {"Door4"}}, 1};
const Action go_to_room12{"GoToRoom12", {"GoTo", {"Room12"}}, 1};

Activity follow_and_sense(const Action& follow, const Action& sense_it, const std::string& proposition, bool& open) {
  co_await activity::start(follow).or_fail();
  open = co_await activity::sense(sense_it, proposition);
}

Activity enter_without_looking() {
  co_await activity::start(follow_to_door4).or_fail();
  co_await activity::start(enter_door4).or_fail();
}

Activity room12_to_room11() {
  co_await activity::start(exit_door4).or_fail();
  co_await activity::start(follow_to_door3).or_fail();
  co_await activity::start(enter_door3).or_fail();
}

Activity follow_with_timeout(Outcome& seen) {
  seen = co_await activity::start(follow_to_door4, activity::timeout(std::chrono::seconds(3)));
}

Activity enter_then_go() {
  co_await activity::start(follow_to_door4).or_fail();
  co_await activity::start(enter_door4).or_fail();
  co_await activity::start(go_to_room12).or_fail();
}

}  // namespace

TEST_CASE("lock-step: SenseDoor reports the simulator's door, open or closed, on either side of the corridor") {
  struct Case {
    const Action* follow;
    const Action* sense;
    std::string door;
  };
  const std::vector<Case> cases{{&follow_to_door2, &sense_door2, "Door2"},
                                {&follow_to_door3, &sense_door3, "Door3"},
                                {&follow_to_door4, &sense_door4, "Door4"}};
  for (const auto& c : cases) {
    for (const bool truth : {false, true}) {
      for (const std::uint64_t seed : {3u, 4u}) {
        CAPTURE(c.door);
        CAPTURE(truth);
        CAPTURE(seed);
        sim::Scenario scenario;
        scenario.doors = {{c.door, truth}};
        bool open = !truth;
        const auto mission = run_lockstep(scenario, follow_and_sense(*c.follow, *c.sense, "Open" + c.door, open), 1500,
                                          std::nullopt, seed);
        CHECK(mission.outcome == Outcome::succeeded);
        CHECK(open == truth);
        CHECK_FALSE(mission.stalled);
      }
    }
  }
}

TEST_CASE("lock-step: EnterDoor fails on a closed door, in front of it, without hitting it") {
  sim::Scenario scenario;
  scenario.doors = {{"Door4", false}};
  const auto mission = run_lockstep(scenario, enter_without_looking());
  for (const auto& line : mission.ended) MESSAGE(line);
  CHECK(mission.outcome == Outcome::failed);
  REQUIRE(mission.ended.size() == 2);
  CHECK(mission.ended[1].find("EnterD4 [EnterDoor(Door4)] (failed) - Door4 is closed: the sonar sees a wall in its gap") == 0);
  CHECK(office_map().place_at({mission.truth.x_mm, mission.truth.y_mm}) == "Corridor1");
  CHECK(mission.truth.y_mm > 7000 + 230);
  CHECK_FALSE(mission.stalled);
}

TEST_CASE("lock-step: ExitDoor out of Room12, along Corridor1, EnterDoor into Room11") {
  const auto mission = run_lockstep({}, room12_to_room11(), 3000, geometry::Pose{12450, 5000, std::numbers::pi / 2});
  for (const auto& line : mission.ended) MESSAGE(line);
  CHECK(mission.outcome == Outcome::succeeded);
  CHECK(inside(*office_map().find_room("Room11"), mission.truth, 300));
  CHECK_FALSE(mission.stalled);
}

TEST_CASE("lock-step: GoTo a room's centre after entering it") {
  const auto mission = run_lockstep({}, enter_then_go());
  CHECK(mission.outcome == Outcome::succeeded);
  CHECK(std::hypot(mission.truth.x_mm - 12500, mission.truth.y_mm - 4500) < 300);
}

TEST_CASE("lock-step: FollowCorridor goes round a box the map does not know") {
  sim::Scenario scenario;
  // On the corridor's axis between RobotHome and Door4, leaving 800 mm on the south side.
  scenario.obstacles = {{{13600, 7800}, {13900, 8700}}};
  const auto mission = run_lockstep(scenario, generated::office::COND_PLAN_FOR_Room12());
  for (const auto& line : mission.ended) MESSAGE(line);
  CHECK(mission.outcome == Outcome::succeeded);
  CHECK(inside(*office_map().find_room("Room12"), mission.truth, 300));
  CHECK_FALSE(mission.stalled);
}

TEST_CASE("lock-step: a blocked corridor makes FollowCorridor give up instead of pushing into the wall") {
  sim::Scenario scenario;
  scenario.obstacles = {{{13500, 7000}, {13700, 9000}}};  // wall to wall
  const auto mission = run_lockstep(scenario, generated::office::COND_PLAN_FOR_Room12());
  REQUIRE(mission.ended.size() == 1);
  CHECK(mission.ended[0].find("FollowC1ToD4 [FollowCorridor(Corridor1, Door4)] (failed) - following Corridor1 to Door4: ") == 0);
  CHECK(mission.outcome == Outcome::failed);
  CHECK(mission.truth.x_mm > 13700 + 230);
}

TEST_CASE("lock-step: a timeout stops the behavior and the robot with it") {
  auto simulation = test::office_simulation(office_map(), {});
  test::LockStep lockstep(simulation);
  robot::Controller controller(office_map(), robot::body_of(simulation.params()), robot::home_pose(office_map()));
  Outcome seen = Outcome::stopped;
  controller.start(follow_with_timeout(seen));
  const auto cycles = lockstep.run(controller, 1000);
  CHECK(cycles == 30);
  CHECK(seen == Outcome::timed_out);
  CHECK(controller.executor().outcome() == Outcome::succeeded);
  for (int i = 0; i < 20; ++i) lockstep.advance();
  CHECK(simulation.truth().vel_mm_s == 0);
  CHECK(simulation.truth().pose.x_mm < 15000 - 300);  // it had been moving
}

TEST_CASE("lock-step: odometry off by a few percent (distance and turn) still takes the long branch into Room12") {
  for (const auto& [distance_error, turn_error] : {std::pair{0.02, -0.02}, std::pair{-0.02, 0.01}}) {
    CAPTURE(distance_error);
    CAPTURE(turn_error);
    sim::Scenario scenario;
    scenario.doors = {{"Door4", false}};
    sim::SimulationOptions options;
    options.seed = 5;
    options.odometry_distance_error = distance_error;
    options.odometry_turn_error = turn_error;
    sim::Simulation simulation(sim::World(office_map()), *pioneer::find_robot_params("pion1m"), scenario, options);
    test::LockStep lockstep(simulation);
    robot::Controller controller(office_map(), robot::body_of(simulation.params()), robot::home_pose(office_map()));
    controller.localiser().set_enabled(false);  // dead reckoning alone (tests/localisation: with it)
    controller.start(generated::office::COND_PLAN_FOR_Room12());
    lockstep.run(controller, 3000);
    CHECK(controller.executor().outcome() == Outcome::succeeded);
    CHECK(controller.executor().trace().size() == 7);
    CHECK(inside(*office_map().find_room("Room12"), simulation.truth().pose, 300));
    // Dead reckoning has drifted: the LPS's pose is not the truth any more.
    const auto& believed = controller.lps().pose();
    CHECK(std::hypot(believed.x_mm - simulation.truth().pose.x_mm, believed.y_mm - simulation.truth().pose.y_mm) > 50);
  }
}
