// The activity API run by the scripted executor: the Colbert constructs the
// generated plans and the users' activities are written with.
#include <doctest/doctest.h>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "activity/activity.hpp"
#include "activity/scripted_executor.hpp"

using namespace tino::activity;
using namespace std::chrono_literals;
using Names = std::vector<std::string>;

namespace {

// g++ 12 corrupts class-type temporaries holding strings inside a co_await
// expression in a nested block: activities name their behaviors instead, here
// through this table of behaviors without artifacts.
const Behavior& named(std::string_view name) {
  static std::map<std::string, Behavior, std::less<>> behaviors;
  auto found = behaviors.find(name);
  if (found == behaviors.end()) found = behaviors.emplace(std::string{name}, Behavior{std::string{name}}).first;
  return found->second;
}

const Action FollowC1ToD4{"FollowC1ToD4", {"FollowCorridor", {"Corridor1", "Door4"}}, 1};
const Action SenseOpenDoor4{"SenseOpenDoor4", {"SenseDoor", {"Door4"}}, 1};
const Action EnterD4{"EnterD4", {"EnterDoor", {"Door4"}}, 2};
const Action FollowC1ToC5{"FollowC1ToC5", {"FollowCorridor", {"Corridor1", "Corridor5"}}, 1};

Activity three_in_a_row() {
  co_await start(FollowC1ToD4).or_fail();
  co_await start(SenseOpenDoor4).or_fail();
  co_await start(EnterD4).or_fail();
}

Activity branch_on_door() {
  co_await start(FollowC1ToD4).or_fail();
  // g++ 12 miscompiles a co_await inside an if or while condition (the coroutine
  // never runs): bind the value in the if's init-statement.
  if (const bool open = co_await sense(SenseOpenDoor4, "OpenDoor4"); open) {
    co_await start(EnterD4).or_fail();
  } else {
    co_await start(FollowC1ToC5).or_fail();
    co_await fail();
  }
}

Activity outer_calls(Activity inner, bool required) {
  co_await start(named("Before"));
  if (required) {
    co_await start(std::move(inner)).or_fail();
  } else {
    auto outcome = co_await start(std::move(inner));
    co_await start(named(succeeded(outcome) ? "AfterSuccess" : "AfterFailure"));
  }
  co_await start(named("After"));
}

Activity throws_after_one_step() {
  co_await start(named("Step"));
  throw std::runtime_error("interpretation routine crashed");
}

RunResult run(Activity activity, Script script = {}) {
  ScriptedExecutor executor{std::move(script)};
  return executor.run(std::move(activity));
}

}  // namespace

TEST_CASE("a sequence of starts runs every behavior in order and sums their costs") {
  auto result = run(three_in_a_row());
  CHECK(result.outcome == Outcome::succeeded);
  CHECK(result.started() == Names{"FollowC1ToD4", "SenseOpenDoor4", "EnterD4"});
  CHECK(result.cost == doctest::Approx(4));
  CHECK(result.trace[0].behavior == Behavior{"FollowCorridor", {"Corridor1", "Door4"}});
  // One cycle each, one after the other.
  CHECK(result.trace[1].started == 1);
  CHECK(result.trace[2].ended == 3);
}

TEST_CASE("sense branches on the world's value of the proposition") {
  auto open = run(branch_on_door(), {.world = {{"OpenDoor4", true}}});
  CHECK(open.outcome == Outcome::succeeded);
  CHECK(open.started() == Names{"FollowC1ToD4", "SenseOpenDoor4", "EnterD4"});
  CHECK(open.trace[1].sensed);

  auto closed = run(branch_on_door(), {.world = {{"OpenDoor4", false}}});
  CHECK(closed.outcome == Outcome::failed);
  CHECK(closed.started() == Names{"FollowC1ToD4", "SenseOpenDoor4", "FollowC1ToC5"});
  CHECK(closed.cost == doctest::Approx(3));
}

TEST_CASE("sensing a proposition the world does not mention is an error in the activity") {
  ScriptedExecutor executor{{}};
  CHECK_THROWS_WITH_AS(executor.run(branch_on_door()),
                       doctest::Contains("does not say whether `OpenDoor4` holds"), std::out_of_range);
}

TEST_CASE("a behavior that does not succeed is an outcome for start and a failure for or_fail") {
  // (g++ 12 cannot compile a braced list of strings inside a co_await expression: name it first.)
  auto checked = []() -> Activity {
    const Behavior follow{"FollowCorridor", {"Corridor1", "Door4"}};
    auto outcome = co_await start(follow);
    if (!succeeded(outcome)) {
      co_await start(named("Recover"));
    }
  };
  auto recovered = run(checked(), {.outcomes = {{"FollowCorridor", Outcome::failed}}});
  CHECK(recovered.outcome == Outcome::succeeded);
  CHECK(recovered.started() == Names{"FollowCorridor(Corridor1, Door4)", "Recover()"});

  // The KB action name takes precedence over the behavior name in the script.
  auto stopped = run(three_in_a_row(), {.outcomes = {{"SenseOpenDoor4", Outcome::failed}}});
  CHECK(stopped.outcome == Outcome::failed);
  CHECK(stopped.started() == Names{"FollowC1ToD4", "SenseOpenDoor4"});

  // A failed sensing behavior cannot choose a branch: the activity fails.
  auto blind = run(branch_on_door(), {.world = {{"OpenDoor4", true}}, .outcomes = {{"SenseDoor", Outcome::failed}}});
  CHECK(blind.outcome == Outcome::failed);
  CHECK(blind.started() == Names{"FollowC1ToD4", "SenseOpenDoor4"});
}

TEST_CASE("timeouts end a behavior that takes too long") {
  auto activity = []() -> Activity {
    auto slow = co_await start(named("FollowCorridor"), timeout(300ms));
    co_await start(named(succeeded(slow) ? "Enter" : "GiveUp"));
    auto quick = co_await start(named("EnterDoor"), timeout(1s));
    if (quick != Outcome::succeeded) co_await fail();
  };
  auto result = run(activity(), {.durations = {{"FollowCorridor", 10}, {"EnterDoor", 5}}});
  CHECK(result.outcome == Outcome::succeeded);
  REQUIRE(result.trace.size() == 3);
  CHECK(result.trace[0].outcome == Outcome::timed_out);
  CHECK(result.trace[0].ended == 3);  // 300 ms = 3 cycles of 100 ms
  CHECK(result.trace[1].behavior.name == "GiveUp");
  CHECK(result.trace[2].outcome == Outcome::succeeded);
}

TEST_CASE("nested activities run to their end inside the one that starts them") {
  auto ok = run(outer_calls(three_in_a_row(), false));
  CHECK(ok.outcome == Outcome::succeeded);
  CHECK(ok.started() == Names{"Before()", "FollowC1ToD4", "SenseOpenDoor4", "EnterD4", "AfterSuccess()", "After()"});

  auto failed_inner = run(outer_calls(branch_on_door(), false), {.world = {{"OpenDoor4", false}}});
  CHECK(failed_inner.outcome == Outcome::succeeded);
  CHECK(failed_inner.started() ==
        Names{"Before()", "FollowC1ToD4", "SenseOpenDoor4", "FollowC1ToC5", "AfterFailure()", "After()"});
}

TEST_CASE("or_fail propagates a failure through every level that requires it") {
  auto failing = []() -> Activity { co_await start(named("Deep")); co_await fail(); };
  auto middle = [&]() -> Activity { co_await start(failing()).or_fail(); co_await start(named("NeverMiddle")); };
  auto result = run(outer_calls(middle(), true));
  CHECK(result.outcome == Outcome::failed);
  CHECK(result.started() == Names{"Before()", "Deep()"});

  // A failure that fails the activity from inside a behavior completion, several levels down.
  auto deep_behavior = run(outer_calls(outer_calls(three_in_a_row(), true), true),
                           {.outcomes = {{"EnterD4", Outcome::failed}}});
  CHECK(deep_behavior.outcome == Outcome::failed);
  CHECK(deep_behavior.started() == Names{"Before()", "Before()", "FollowC1ToD4", "SenseOpenDoor4", "EnterD4"});
}

TEST_CASE("an exception in an activity reaches its parent and then the executor's caller") {
  auto catching = []() -> Activity {
    bool caught = false;
    try {
      co_await start(throws_after_one_step());
    } catch (const std::runtime_error&) {
      caught = true;  // (no co_await inside a handler: the language forbids it)
    }
    if (caught) co_await start(named("Handled"));
  };
  auto handled = run(catching());
  CHECK(handled.outcome == Outcome::succeeded);
  CHECK(handled.started() == Names{"Step()", "Handled()"});

  ScriptedExecutor executor{{}};
  CHECK_THROWS_WITH_AS(executor.run(outer_calls(throws_after_one_step(), true)), "interpretation routine crashed",
                       std::runtime_error);
  // The executor is usable again after an exception.
  CHECK(executor.run(three_in_a_row()).outcome == Outcome::succeeded);
}

TEST_CASE("noblock behaviors and activities run alongside the one that starts them") {
  auto side = []() -> Activity {
    co_await start(named("SideA"));
    co_await start(named("SideB"));
  };
  auto main_task = [&]() -> Activity {
    co_await start(named("AvoidObstacles"), noblock);
    co_await start(side(), noblock);
    co_await start(named("Main1"));
    co_await start(named("Main2"));
    co_await start(named("Main3"));
  };
  auto result = run(main_task(), {.durations = {{"AvoidObstacles", 1000}}});
  CHECK(result.outcome == Outcome::succeeded);
  CHECK(result.started() == Names{"AvoidObstacles()", "Main1()", "SideA()", "Main2()", "SideB()", "Main3()"});
  CHECK(result.trace[0].noblock);
  // The reactive behavior was still running when the main activity ended.
  CHECK(result.trace[0].outcome == Outcome::stopped);
  CHECK(result.cycles == 3);
}

TEST_CASE("a PATROL-like loop runs a bounded number of rounds, or until the cycle budget stops it") {
  auto round_trip = []() -> Activity {
    co_await start(FollowC1ToD4).or_fail();
    co_await start(EnterD4).or_fail();
  };
  auto patrol = [&](int rounds) -> Activity {
    for (int round = 0; rounds == 0 || round < rounds; ++round) co_await start(round_trip()).or_fail();
  };
  auto three = run(patrol(3));
  CHECK(three.outcome == Outcome::succeeded);
  CHECK(three.trace.size() == 6);
  CHECK(three.cost == doctest::Approx(9));

  auto forever = run(patrol(0), {.max_cycles = 11});
  CHECK(forever.outcome == Outcome::stopped);
  CHECK(forever.cycles == 11);
  REQUIRE(forever.trace.size() == 12);  // the twelfth was running when the budget ran out
  CHECK(forever.trace.back().outcome == Outcome::stopped);
}

TEST_CASE("destroying an unfinished activity cancels what it waits for") {
  auto waits = []() -> Activity {
    co_await start(named("Long"));
    co_await start(named("Never"));
  };
  auto result = run(outer_calls(waits(), true), {.durations = {{"Long", 50}}, .max_cycles = 5});
  CHECK(result.outcome == Outcome::stopped);
  CHECK(result.started() == Names{"Before()", "Long()"});
  CHECK(result.trace[1].outcome == Outcome::stopped);

  // Never started at all, or destroyed by its owner: nothing leaks (ASan checks).
  { auto unused = three_in_a_row(); }
  Activity moved = branch_on_door();
  Activity target = three_in_a_row();
  target = std::move(moved);
  CHECK_FALSE(target.finished());
}

TEST_CASE("an activity is begun once, by one executor") {
  auto never_begun = three_in_a_row();
  CHECK(never_begun.outcome() == Outcome::stopped);

  ScriptedExecutor executor{{}};
  auto activity = three_in_a_row();
  activity.begin(executor);  // suspended at its first behavior, which this executor now holds
  CHECK_THROWS_AS(activity.begin(executor), std::logic_error);
  CHECK_FALSE(activity.finished());
  // Destroyed while waiting: the request is cancelled, so the executor never resumes a dead frame.
  activity = three_in_a_row();
  CHECK(executor.run(std::move(activity)).outcome == Outcome::succeeded);
}

namespace {
// The example of docs/activities.md (the thesis's goToRoom of section 3.2.4).
const Behavior follow_c1_d4{"FollowCorridor", {"Corridor1", "Door4"}};
const Behavior enter_d4{"EnterDoor", {"Door4"}};
const Behavior sense_d4{"SenseOpenDoor", {"Door4"}};
const Behavior avoid{"AvoidObstacles"};

Activity goToRoom() {
  co_await start(avoid, noblock);
  const Outcome reached = co_await start(follow_c1_d4, timeout(10s));
  if (succeeded(reached)) {
    if (const bool open = co_await sense(sense_d4, "OpenDoor4"); open) {
      co_await start(enter_d4).or_fail();
    } else {
      co_await fail();
    }
  } else {
    co_await fail();
  }
}
}  // namespace

TEST_CASE("the documented goToRoom runs as the thesis describes it") {
  auto open = run(goToRoom(), {.world = {{"OpenDoor4", true}}, .durations = {{"AvoidObstacles", 1000}}});
  CHECK(open.outcome == Outcome::succeeded);
  CHECK(open.started() == Names{"AvoidObstacles()", "FollowCorridor(Corridor1, Door4)", "SenseOpenDoor(Door4)",
                                "EnterDoor(Door4)"});
  auto lost = run(goToRoom(), {.world = {{"OpenDoor4", true}}, .durations = {{"FollowCorridor", 500}}});
  CHECK(lost.outcome == Outcome::failed);
  CHECK(lost.trace[1].outcome == Outcome::timed_out);
  CHECK(lost.trace[1].ended == 100);  // 10 s of 100 ms cycles
}

TEST_CASE("an activity can be started by naming its function, as in Colbert") {
  auto by_name = []() -> Activity {
    co_await start(three_in_a_row).or_fail();
    const Outcome second = co_await start(branch_on_door);
    if (!succeeded(second)) {
      co_await start(named("Report"));
    }
  };
  auto result = run(by_name(), {.world = {{"OpenDoor4", false}}});
  CHECK(result.outcome == Outcome::succeeded);
  CHECK(result.started() == Names{"FollowC1ToD4", "SenseOpenDoor4", "EnterD4", "FollowC1ToD4", "SenseOpenDoor4",
                                  "FollowC1ToC5", "Report()"});
}
