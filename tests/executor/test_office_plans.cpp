// The generated office plan run by RobotExecutor over fake behaviors with
// scripted sensing ends, in every world, exactly as under the ScriptedExecutor.
#include <doctest/doctest.h>

#include "activity/scripted_executor.hpp"
#include "executor/robot_executor.hpp"
#include "fake_catalogue.hpp"
#include "office_activities.hpp"

using namespace tino;
using namespace tino::activity;

TEST_CASE("office plans: RobotExecutor and ScriptedExecutor agree in every door world") {
  const auto& registry = generated::office::activities();
  // Room12 from Corridor1 and Room13 from Room12 (tino_add_activities TASKS).
  REQUIRE(registry.names() == std::vector<std::string>{"COND_PLAN_FOR_Room12", "COND_PLAN_FOR_Room13"});
  for (const auto& name : registry.names()) {
    for (const bool door4 : {false, true}) {
      for (const bool door6 : {false, true}) {
        for (const bool door8 : {false, true}) {
          CAPTURE(name);
          CAPTURE(door4);
          CAPTURE(door6);
          CAPTURE(door8);
          const std::map<std::string, bool> world{{"OpenDoor4", door4}, {"OpenDoor6", door6}, {"OpenDoor8", door8}};
          ScriptedExecutor scripted({.world = world});
          const RunResult expected = scripted.run(*registry.make(name));

          test::FakeCatalogue catalogue({.world = world});
          executor::RobotExecutor robot(catalogue);
          const RunResult got = robot.run(*registry.make(name), 1000);

          CHECK(got.outcome == expected.outcome);
          CHECK(got.started() == expected.started());
          CHECK(got.cost == expected.cost);
          CHECK(got.cycles == expected.cycles);
          REQUIRE(got.trace.size() == expected.trace.size());
          for (std::size_t i = 0; i < got.trace.size(); ++i) CHECK(describe(got.trace[i]) == describe(expected.trace[i]));
          // Out of Room12 (or into it) through Door4 or Door8; into Room13 through Door6.
          const bool reached = name == "COND_PLAN_FOR_Room12" ? door4 || door8 : door6 && (door4 || door8);
          CHECK(got.outcome == (reached ? Outcome::succeeded : Outcome::failed));
        }
      }
    }
  }
}

TEST_CASE("office plans: with slower behaviors the branch taken is the same, only later") {
  const std::map<std::string, bool> world{{"OpenDoor4", false}, {"OpenDoor8", true}};
  test::FakeCatalogue catalogue({.durations = {{"FollowCorridor", 7}, {"SenseDoor", 3}, {"EnterDoor", 5}}, .world = world});
  executor::RobotExecutor robot(catalogue);
  const RunResult got = robot.run(generated::office::COND_PLAN_FOR_Room12(), 1000);
  CHECK(got.outcome == Outcome::succeeded);
  CHECK(got.started() == std::vector<std::string>{"FollowC1ToD4", "SenseOpenDoor4", "FollowC1ToC5", "FollowC5ToC7",
                                                  "FollowC7ToD8", "SenseOpenDoor8", "EnterD8"});
  CHECK(got.cycles == 7 * 4 + 3 * 2 + 5);
}
