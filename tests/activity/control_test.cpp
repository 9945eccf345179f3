// Colbert's coordination (waitfor, signals, suspend and resume, interrupt,
// states on the board, KB timeouts) under the simulated clock. Every case runs
// on the scripted executor and on the robot executor with fake behaviors,
// and both must start and end every behavior in the same cycles with the
// same outcomes: the scripted executor stands for the robot's in dry runs.
#include <doctest/doctest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "activity/activity.hpp"
#include "activity/control.hpp"
#include "activity/scripted_executor.hpp"
#include "executor/fake_catalogue.hpp"
#include "executor/robot_executor.hpp"

namespace doctest {
template <>
struct StringMaker<std::vector<std::string>> {
  static String convert(const std::vector<std::string>& lines) {
    return fmt::format("{{{}}}", fmt::join(lines, " | ")).c_str();
  }
};
}  // namespace doctest

using namespace tino::activity;
using namespace std::chrono_literals;
using tino::executor::RobotExecutor;
using tino::test::FakeCatalogue;

namespace {

const Behavior go_a{"GoA"};
const Behavior go_b{"GoB"};
const Behavior slow2{"Slow2"};
const Behavior slow4{"Slow4"};
const Behavior wait3{"Wait3"};
const std::map<std::string, std::uint32_t> durations{{"Slow2", 2}, {"Slow4", 4}, {"Wait3", 3}};

// What the activities of one run write down, in order.
struct Notes {
  std::vector<std::string> lines;
  bool flag = false;  // for waitfor
  void add(std::string line) { lines.push_back(std::move(line)); }
};

// "Slow4 0-8 succeeded": what a trace says of each behavior, for comparing runs.
std::vector<std::string> timeline(const RunResult& run) {
  std::vector<std::string> lines;
  for (const auto& entry : run.trace)
    lines.push_back(fmt::format("{} {}-{} {}", entry.behavior.name, entry.started, entry.ended, to_string(entry.outcome)));
  return lines;
}

struct BothRuns {
  RunResult scripted;
  Notes notes;                           // of the scripted run
  std::vector<std::string> robot_events; // the fake behaviors' log of the robot run
};

std::size_t count_of(const std::vector<std::string>& events, std::string_view prefix) {
  return static_cast<std::size_t>(std::count_if(events.begin(), events.end(), [prefix](const std::string& event) {
    return event.rfind(prefix, 0) == 0;
  }));
}

// Runs make(notes) on both executors; they must agree on the timeline and the notes.
BothRuns run_both(const std::function<Activity(Notes&)>& make, std::uint64_t max_cycles = 200) {
  BothRuns both;
  Script script;
  for (const auto& [name, cycles] : durations) script.durations.emplace(name, cycles);
  script.max_cycles = max_cycles;
  ScriptedExecutor scripted{script};
  both.scripted = scripted.run(make(both.notes));

  Notes robot_notes;
  FakeCatalogue catalogue{{.durations = durations}};
  RobotExecutor robot{catalogue};
  const RunResult on_robot = robot.run(make(robot_notes), max_cycles);
  both.robot_events = catalogue.log.events;

  CHECK(on_robot.outcome == both.scripted.outcome);
  CHECK(timeline(on_robot) == timeline(both.scripted));
  CHECK(robot_notes.lines == both.notes.lines);
  CHECK(on_robot.cycles == both.scripted.cycles);
  return both;
}

using Lines = std::vector<std::string>;

// --- waitfor ------------------------------------------------------------------

Activity raise_after_slow(bool& flag) {
  co_await start(slow4).or_fail();
  flag = true;
}

Activity wait_for_flag(Notes& notes, bool& flag) {
  co_await start(raise_after_slow(flag), noblock);
  const Outcome seen = co_await waitfor([&flag] { return flag; });
  notes.add(fmt::format("flag {}", to_string(seen)));
  co_await start(go_a).or_fail();
}

Activity wait_in_vain(Notes& notes) {
  const Outcome seen = co_await waitfor([] { return false; }, timeout(500ms));
  notes.add(fmt::format("never {}", to_string(seen)));
  const Outcome at_once = co_await waitfor([] { return true; }, timeout(500ms));
  notes.add(fmt::format("always {}", to_string(at_once)));
  co_await start(go_a).or_fail();
}

// --- signals ------------------------------------------------------------------

Activity worker(Notes& notes) {
  const Outcome got = co_await wait_signal("go");
  notes.add(fmt::format("worker go {}", to_string(got)));
  co_await start(go_b).or_fail();
}

Activity boss(Notes& notes) {
  co_await start(worker(notes).named("worker"), noblock);
  const bool to_nobody = co_await send("nobody", "go");
  notes.add(fmt::format("to nobody {}", to_nobody));
  co_await start(slow2).or_fail();
  const bool sent = co_await send("worker", "go");
  notes.add(fmt::format("sent {}", sent));
  auto& others = co_await board();
  co_await waitfor([&others] { return others.state("worker") == ActivityState::succeeded; });
  notes.add(fmt::format("worker {}", to_string(others.state("worker"))));
}

Activity impatient(Notes& notes) {
  const Outcome got = co_await wait_signal("go", timeout(300ms));
  notes.add(fmt::format("impatient {}", to_string(got)));
  co_await send("impatient", "go");  // to itself: queued, taken at once
  const Outcome again = co_await wait_signal("go", timeout(300ms));
  notes.add(fmt::format("again {}", to_string(again)));
}

// --- suspend, resume, states --------------------------------------------------

Activity patrol_like(Behavior const& first, std::optional<std::chrono::milliseconds> limit) {
  if (limit) {
    const Outcome outcome = co_await start(first, timeout(*limit));
    if (!succeeded(outcome)) co_await fail();
  } else {
    co_await start(first).or_fail();
  }
  co_await start(go_b).or_fail();
}

Activity supervisor(Notes& notes, std::optional<std::chrono::milliseconds> limit) {
  co_await start(patrol_like(slow4, limit).named("patrol"), noblock);
  co_await start(go_a).or_fail();
  const bool found = co_await suspend("patrol");
  const ActivityState held = co_await state_of("patrol");
  notes.add(fmt::format("suspend {} {}", found, to_string(held)));
  co_await start(wait3).or_fail();
  co_await resume("patrol");
  const ActivityState again = co_await state_of("patrol");
  notes.add(fmt::format("resume {}", to_string(again)));
  auto& others = co_await board();
  co_await waitfor([&others] { return others.state("patrol") != ActivityState::running; });
  notes.add(fmt::format("patrol {}", to_string(others.state("patrol"))));
}

Activity sleeper(Notes& notes) {
  co_await suspend("sleeper");
  notes.add("sleeper woke");
  co_await start(go_b).or_fail();
}

Activity waker(Notes& notes) {
  co_await start(sleeper(notes).named("sleeper"), noblock);
  co_await start(wait3).or_fail();
  const ActivityState asleep = co_await state_of("sleeper");
  notes.add(fmt::format("sleeper {}", to_string(asleep)));
  co_await resume("sleeper");
  co_await start(slow2).or_fail();
}

// --- interrupt ------------------------------------------------------------------

Activity nested_patrol() { co_await start(patrol_like(slow4, std::nullopt)).or_fail(); }

Activity interrupter() {
  co_await start(go_a).or_fail();
  co_await interrupt("patrol");
}

Activity interrupted_parent(Notes& notes, bool required) {
  co_await start(interrupter(), noblock);
  if (required) {
    co_await start(nested_patrol().named("patrol")).or_fail();
    notes.add("not reached");
  } else {
    const Outcome outcome = co_await start(nested_patrol().named("patrol"));
    notes.add(fmt::format("patrol {}", to_string(outcome)));
    const ActivityState state = co_await state_of("patrol");
    notes.add(fmt::format("state {}", to_string(state)));
  }
  co_await start(go_b).or_fail();
}

Activity interrupts_its_parent() {
  co_await start(go_a).or_fail();
  co_await interrupt("outer");
  co_await start(go_b).or_fail();  // never: this activity ended with the one it runs inside
}

Activity outer() { co_await start(interrupts_its_parent).or_fail(); }

Activity self_interrupting(Notes& notes) {
  const Outcome outcome = co_await start(outer().named("outer"));
  notes.add(fmt::format("outer {}", to_string(outcome)));
  const bool again = co_await interrupt("outer");
  notes.add(fmt::format("again {}", again));
}

}  // namespace

TEST_CASE("waitfor resumes an activity in the cycle its condition first holds") {
  auto both = run_both([](Notes& notes) { return wait_for_flag(notes, notes.flag); });
  CHECK(both.scripted.outcome == Outcome::succeeded);
  CHECK(both.notes.lines == Lines{"flag succeeded"});
  CHECK(timeline(both.scripted) == Lines{"Slow4 0-4 succeeded", "GoA 4-5 succeeded"});
}

TEST_CASE("waitfor with a timeout times out after its cycles, and a condition that holds costs no cycle") {
  auto both = run_both([](Notes& notes) { return wait_in_vain(notes); });
  CHECK(both.notes.lines == Lines{"never timed out", "always succeeded"});
  CHECK(timeline(both.scripted) == Lines{"GoA 5-6 succeeded"});
}

TEST_CASE("a signal sent to a named activity wakes its wait_signal, and one sent to nobody is refused") {
  auto both = run_both([](Notes& notes) { return boss(notes); });
  CHECK(both.scripted.outcome == Outcome::succeeded);
  CHECK(both.notes.lines ==
        Lines{"to nobody false", "sent true", "worker go succeeded", "worker succeeded"});
  CHECK(timeline(both.scripted) == Lines{"Slow2 0-2 succeeded", "GoB 2-3 succeeded"});
  CHECK(both.scripted.cycles == 3);  // the boss's waitfor holds in the cycle GoB ends
}

TEST_CASE("wait_signal times out, and takes at once a signal that is already there") {
  ScriptedExecutor executor{{}};
  Notes notes;
  auto run = executor.run(impatient(notes).named("impatient"));
  CHECK(run.outcome == Outcome::succeeded);
  CHECK(notes.lines == Lines{"impatient timed out", "again succeeded"});
  CHECK(run.cycles == 3);
}

TEST_CASE("only a named activity can wait for a signal") {
  ScriptedExecutor executor{{}};
  Notes notes;
  CHECK_THROWS_WITH_AS(executor.run(impatient(notes)), doctest::Contains("without a name"), std::logic_error);
}

TEST_CASE("a suspended activity's behavior stops and starts afresh when it is resumed") {
  auto both = run_both([](Notes& notes) { return supervisor(notes, std::nullopt); });
  CHECK(both.scripted.outcome == Outcome::succeeded);
  CHECK(both.notes.lines == Lines{"suspend true suspended", "resume running", "patrol succeeded"});
  // Slow4 ran cycle 1, was held in cycles 2 to 4, and ran four cycles again from 5.
  CHECK(timeline(both.scripted) ==
        Lines{"GoA 0-1 succeeded", "Slow4 0-8 succeeded", "Wait3 1-4 succeeded", "GoB 8-9 succeeded"});
  const auto& events = both.robot_events;
  CHECK(count_of(events, "make Slow4()") == 2);
  CHECK(count_of(events, "stop Slow4()") == 1);
  CHECK(count_of(events, "step Slow4()") == 5);
}

TEST_CASE("a suspended behavior's timeout counts only the cycles it ran") {
  // Limit 5 cycles: one before the hold and four after it fit.
  auto fits = run_both([](Notes& notes) { return supervisor(notes, 500ms); });
  CHECK(fits.notes.lines.back() == "patrol succeeded");
  CHECK(timeline(fits.scripted)[1] == "Slow4 0-8 succeeded");
  // Limit 4: it times out in its fourth running cycle, cycle 7.
  auto late = run_both([](Notes& notes) { return supervisor(notes, 400ms); });
  CHECK(late.notes.lines.back() == "patrol failed");
  CHECK(timeline(late.scripted)[1] == "Slow4 0-7 timed out");
}

TEST_CASE("an activity that suspends itself waits until another resumes it") {
  auto both = run_both([](Notes& notes) { return waker(notes); });
  CHECK(both.scripted.outcome == Outcome::succeeded);
  CHECK(both.notes.lines == Lines{"sleeper suspended", "sleeper woke"});
  // Resumed in cycle 3, it goes on in that cycle's completion pass.
  CHECK(timeline(both.scripted) == Lines{"Wait3 0-3 succeeded", "Slow2 3-5 succeeded", "GoB 3-4 succeeded"});
}

TEST_CASE("interrupt ends an activity and everything it runs, and its starter sees it interrupted") {
  auto both = run_both([](Notes& notes) { return interrupted_parent(notes, false); });
  CHECK(both.scripted.outcome == Outcome::succeeded);
  CHECK(both.notes.lines == Lines{"patrol interrupted", "state interrupted"});
  CHECK(timeline(both.scripted) == Lines{"Slow4 0-1 interrupted", "GoA 0-1 succeeded", "GoB 1-2 succeeded"});
  CHECK(count_of(both.robot_events, "stop Slow4()") == 1);

  // Started with or_fail, an interrupted activity fails its starter.
  auto required = run_both([](Notes& notes) { return interrupted_parent(notes, true); });
  CHECK(required.scripted.outcome == Outcome::failed);
  CHECK(required.notes.lines.empty());
}

TEST_CASE("an activity that interrupts one it runs inside ends with it at once") {
  auto both = run_both([](Notes& notes) { return self_interrupting(notes); });
  CHECK(both.scripted.outcome == Outcome::succeeded);
  CHECK(both.notes.lines == Lines{"outer interrupted", "again false"});
  CHECK(timeline(both.scripted) == Lines{"GoA 0-1 succeeded"});
}

TEST_CASE("the board keeps every named activity's state, and one name runs once at a time") {
  auto twice = []() -> Activity {
    co_await start(nested_patrol().named("patrol"), noblock);
    co_await start(nested_patrol().named("patrol"), noblock);
  };
  ScriptedExecutor executor{{}};
  CHECK_THROWS_WITH_AS(executor.run(twice()), doctest::Contains("`patrol` is already running"), std::logic_error);

  ScriptedExecutor fresh{{.durations = {{"Slow4", 4}}}};
  auto one = [](Notes& notes) -> Activity {
    const ActivityState before = co_await state_of("patrol");
    co_await start(nested_patrol().named("patrol")).or_fail();
    const ActivityState after = co_await state_of("patrol");
    notes.add(fmt::format("{} {}", to_string(before), to_string(after)));
  };
  Notes notes;
  CHECK(fresh.run(one(notes)).outcome == Outcome::succeeded);
  CHECK(notes.lines == Lines{"unknown succeeded"});
  CHECK(fresh.board().state("patrol") == ActivityState::succeeded);
}

TEST_CASE("an action's KB timeout limits every start of it unless the start gives its own") {
  static const Action slow_action{"SlowAction", slow4, 1, 300ms};
  auto kb_limit = [](Notes& notes) -> Activity {
    const Outcome limited = co_await start(slow_action);
    const Outcome longer = co_await start(slow_action, timeout(1s));
    notes.add(fmt::format("{} {}", to_string(limited), to_string(longer)));
  };
  auto both = run_both(kb_limit);
  CHECK(both.notes.lines == Lines{"timed out succeeded"});
  CHECK(timeline(both.scripted) == Lines{"Slow4 0-3 timed out", "Slow4 3-7 succeeded"});
}
