// PATROL and LIGHTS_PATROL over the generated surveillance plans, in a
// scripted world, for a bounded number of rounds. TINO_PATROL_VARIANT names
// the plans tested (tinoc's of kb/surveillance.kb, or the fixture).
#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "patrol/patrol.hpp"

using namespace tino;
using activity::Outcome;

namespace {

activity::Script all_doors_open() {
  activity::Script script;
  for (int door : {2, 3, 4, 6, 8}) script.world[fmt::format("OpenDoor{}", door)] = true;
  for (int room : {10, 11, 12, 13}) script.world[fmt::format("LightRoom{}On", room)] = false;
  return script;
}

activity::RunResult run(const std::string& name, activity::Script script, int rounds) {
  auto activity = examples::surveillance_registry(rounds).make(name);
  REQUIRE(activity.has_value());
  activity::ScriptedExecutor executor{std::move(script)};
  return executor.run(std::move(*activity));
}

std::vector<std::string> concatenated(const std::vector<std::string>& plans, const activity::Script& script) {
  std::vector<std::string> all;
  for (const auto& plan : plans) {
    auto one = run(plan, script, 1);
    CHECK_MESSAGE(one.outcome == Outcome::succeeded, plan);
    auto started = one.started();
    all.insert(all.end(), started.begin(), started.end());
  }
  return all;
}

std::vector<std::string> entered(const activity::RunResult& result) {
  std::vector<std::string> doors;
  for (const auto& entry : result.trace)
    if (entry.behavior.name == "EnterDoor" && !entry.behavior.artifacts.empty()) doors.push_back(entry.behavior.artifacts[0]);
  return doors;
}

const std::vector<std::string> rooms{"COND_PLAN_FOR_Room11", "COND_PLAN_FOR_Room12", "COND_PLAN_FOR_Room13",
                                     "COND_PLAN_FOR_Room10"};
const std::vector<std::string> lights{"COND_PLAN_FOR_LightRoom10Off", "COND_PLAN_FOR_LightRoom11Off",
                                      "COND_PLAN_FOR_LightRoom12Off", "COND_PLAN_FOR_LightRoom13Off"};

}  // namespace

TEST_CASE(TINO_PATROL_VARIANT ": one round of PATROL with every door open enters every room in turn") {
  const auto script = all_doors_open();
  const auto patrol = run("PATROL", script, 1);
  CHECK(patrol.outcome == Outcome::succeeded);
  CHECK(patrol.started() == concatenated(rooms, script));
  const auto doors = entered(patrol);
  REQUIRE(doors.size() == 4);
  CHECK(doors[0] == "Door3");  // Room11
  CHECK((doors[1] == "Door4" || doors[1] == "Door8"));  // Room12 has two doors
  CHECK(doors[2] == "Door6");  // Room13
  CHECK(doors[3] == "Door2");  // back in Room10
}

TEST_CASE(TINO_PATROL_VARIANT ": PATROL forever is stopped by the cycle budget after whole rounds") {
  auto script = all_doors_open();
  const auto one_round = run("PATROL", script, 1);
  script.max_cycles = 2 * one_round.cycles + 1;
  const auto forever = run("PATROL", script, examples::forever);
  CHECK(forever.outcome == Outcome::stopped);
  REQUIRE(forever.trace.size() > 2 * one_round.trace.size());
  for (std::size_t i = 0; i < 2 * one_round.trace.size(); ++i)
    CHECK(forever.trace[i].action == one_round.trace[i % one_round.trace.size()].action);
}

TEST_CASE(TINO_PATROL_VARIANT ": a closed door ends PATROL in failure, explained") {
  auto script = all_doors_open();
  script.world["OpenDoor3"] = false;  // Room11 cannot be entered
  const auto patrol = run("PATROL", script, 1);
  CHECK(patrol.outcome == Outcome::failed);
  CHECK(entered(patrol).empty());
  CHECK(examples::explain_failure(patrol).find("Door") != std::string::npos);
}

TEST_CASE(TINO_PATROL_VARIANT ": LIGHTS_PATROL checks the four rooms and reports a light left on") {
  auto script = all_doors_open();
  const auto dark = run("LIGHTS_PATROL", script, 1);
  CHECK(dark.outcome == Outcome::succeeded);
  CHECK(dark.started() == concatenated(lights, script));
  CHECK(examples::explain_failure(dark).empty());

  script.world["LightRoom12On"] = true;
  const auto lit = run("LIGHTS_PATROL", script, 1);
  CHECK(lit.outcome == Outcome::failed);
  CHECK(examples::explain_failure(lit) == "a light in Room12 has been detected");
  CHECK(entered(lit).size() == 3);  // Room10, Room11, Room12, and no further
}

namespace {

using namespace std::chrono_literals;

activity::RunResult operated(const std::string& main, activity::Script script, int rounds,
                             std::vector<examples::TimedSignal> signals) {
  auto activity = examples::surveillance_registry(rounds).make(main);
  REQUIRE(activity.has_value());
  activity::ScriptedExecutor executor{std::move(script)};
  return executor.run(examples::OPERATOR(std::move(*activity), std::move(signals)));
}

// The trace without the main activity's AvoidObstacles.
std::vector<std::string> plan_steps(const activity::RunResult& run) {
  std::vector<std::string> steps;
  for (const auto& entry : run.trace)
    if (entry.behavior.name != "AvoidObstacles") steps.push_back(entry.action);
  return steps;
}

}  // namespace

TEST_CASE(TINO_PATROL_VARIANT ": SURVEILLANCE starts AvoidObstacles and the patrol alongside, and ends with it") {
  const auto script = all_doors_open();
  const auto patrol = run("PATROL", script, 1);
  const auto main = run("SURVEILLANCE", script, 1);
  CHECK(main.outcome == Outcome::succeeded);
  REQUIRE(!main.trace.empty());
  CHECK(main.trace[0].behavior.name == "AvoidObstacles");
  CHECK(main.trace[0].noblock);
  CHECK(plan_steps(main) == patrol.started());
  // It sees the patrol end in the completion pass in which the patrol's last step ends.
  CHECK(main.cycles == patrol.cycles);
}

TEST_CASE(TINO_PATROL_VARIANT ": a paused patrol does nothing until it is resumed, and stop ends it") {
  const auto script = all_doors_open();
  const auto unpaused = operated("SURVEILLANCE", script, examples::forever, {{8s, "main", "stop"}});
  const auto paused = operated("SURVEILLANCE", script, examples::forever,
                               {{2s, "main", "pause"}, {5s, "main", "resume"}, {8s, "main", "stop"}});
  REQUIRE(paused.outcome == Outcome::succeeded);
  REQUIRE(unpaused.outcome == Outcome::succeeded);
  // Stopped at cycle 80, in the pass the signal is seen (one cycle after it is sent).
  CHECK(paused.cycles == 81);
  // Nothing of the patrol starts while it is suspended (cycles 21 to 51 allow
  // for the pass in which SURVEILLANCE sees each signal).
  for (const auto& entry : paused.trace) {
    CHECK_MESSAGE((entry.started <= 21 || entry.started >= 51), describe(entry), " started at ", entry.started);
  }
  // The pause costs time, not steps: the paused run did a prefix of the other's steps.
  const auto steps = plan_steps(paused);
  const auto all = plan_steps(unpaused);
  REQUIRE(steps.size() < all.size());
  CHECK(std::equal(steps.begin(), steps.end(), all.begin()));
  // The step running at the stop ended interrupted.
  CHECK(paused.trace.back().outcome == Outcome::interrupted);
}

TEST_CASE(TINO_PATROL_VARIANT ": SURVEILLANCE fails when its patrol fails, and the failure is explained") {
  auto script = all_doors_open();
  script.world["LightRoom12On"] = true;
  const auto lit = operated("LIGHTS_SURVEILLANCE", script, examples::forever, {});
  CHECK(lit.outcome == Outcome::failed);
  CHECK(examples::explain_failure(lit) == "a light in Room12 has been detected");

  script = all_doors_open();
  script.world["OpenDoor3"] = false;
  const auto closed = run("SURVEILLANCE", script, 1);
  CHECK(closed.outcome == Outcome::failed);
  CHECK(examples::explain_failure(closed).find("Door3") != std::string::npos);
}
