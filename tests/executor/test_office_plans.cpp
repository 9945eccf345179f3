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
  const std::vector<std::string> doors{"OpenDoor2", "OpenDoor3", "OpenDoor4", "OpenDoor6", "OpenDoor8"};
  for (const auto& name : registry.names()) {
    for (unsigned bits = 0; bits < (1u << doors.size()); ++bits) {
      std::map<std::string, bool> world;
      for (std::size_t d = 0; d < doors.size(); ++d) world[doors[d]] = (bits >> d) & 1u;
      CAPTURE(name);
      CAPTURE(bits);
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
      if (name == "COND_PLAN_FOR_Room12")
        CHECK(got.outcome == (world["OpenDoor4"] || world["OpenDoor8"] ? Outcome::succeeded : Outcome::failed));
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
