#include "patrol/patrol.hpp"

#include <algorithm>
#include <regex>

#include "activity/control.hpp"

#include <fmt/format.h>

#include "surveillance_activities.hpp"

namespace tino::examples {

namespace plans = tino::generated::surveillance;
using activity::Activity;
using activity::start;

Activity PATROL(int rounds) {
  for (int round = 0; rounds == forever || round < rounds; ++round) {
    co_await start(plans::COND_PLAN_FOR_Room11).or_fail();
    co_await start(plans::COND_PLAN_FOR_Room12).or_fail();
    co_await start(plans::COND_PLAN_FOR_Room13).or_fail();
    co_await start(plans::COND_PLAN_FOR_Room10).or_fail();
  }
}

Activity LIGHTS_PATROL(int rounds) {
  for (int round = 0; rounds == forever || round < rounds; ++round) {
    co_await start(plans::COND_PLAN_FOR_LightRoom10Off).or_fail();
    co_await start(plans::COND_PLAN_FOR_LightRoom11Off).or_fail();
    co_await start(plans::COND_PLAN_FOR_LightRoom12Off).or_fail();
    co_await start(plans::COND_PLAN_FOR_LightRoom13Off).or_fail();
  }
}

namespace {
const activity::Behavior avoid_obstacles{"AvoidObstacles"};

// A noblock activity is begun from the executor's cycle: until then its state is unknown.
bool ended(activity::ActivityState state) {
  using activity::ActivityState;
  return state != ActivityState::unknown && state != ActivityState::running && state != ActivityState::suspended;
}
}  // namespace

Activity SURVEILLANCE(Activity patrol) {
  using activity::ActivityState;
  co_await start(avoid_obstacles, activity::noblock);
  co_await start(std::move(patrol).named("patrol"), activity::noblock);
  auto& board = co_await activity::board();
  const std::string self = co_await activity::own_name();
  auto signalled = [&board, &self](std::string_view signal) { return board.has_signal(self, signal); };
  for (;;) {
    co_await activity::waitfor([&] {
      return ended(board.state("patrol")) || signalled(pause_signal) || signalled(resume_signal) ||
             signalled(stop_signal);
    });
    if (signalled(stop_signal)) {
      co_await activity::wait_signal(stop_signal);
      co_await activity::interrupt("patrol");
      co_return;
    }
    if (signalled(pause_signal)) {
      co_await activity::wait_signal(pause_signal);
      co_await activity::suspend("patrol");
    }
    if (signalled(resume_signal)) {
      co_await activity::wait_signal(resume_signal);
      co_await activity::resume("patrol");
    }
    const ActivityState state = board.state("patrol");
    if (state == ActivityState::succeeded) co_return;
    if (ended(state)) co_await activity::fail();
  }
}

Activity OPERATOR(Activity main, std::vector<TimedSignal> signals) {
  co_await start(std::move(main).named("main"), activity::noblock);
  auto& board = co_await activity::board();
  std::chrono::milliseconds now{0};
  for (const auto& signal : signals) {
    if (signal.at > now) co_await activity::waitfor([] { return false; }, activity::timeout(signal.at - now));
    now = std::max(now, signal.at);
    co_await activity::send(signal.to, signal.signal);
  }
  co_await activity::waitfor([&board] { return ended(board.state("main")); });
  if (board.state("main") != activity::ActivityState::succeeded) co_await activity::fail();
}

activity::Registry surveillance_registry(int rounds) {
  activity::Registry registry;
  registry.merge(plans::activities());
  registry.add("PATROL", [rounds] { return PATROL(rounds); });
  registry.add("LIGHTS_PATROL", [rounds] { return LIGHTS_PATROL(rounds); });
  registry.add("SURVEILLANCE", [rounds] { return SURVEILLANCE(PATROL(rounds)).named("main"); });
  registry.add("LIGHTS_SURVEILLANCE", [rounds] { return SURVEILLANCE(LIGHTS_PATROL(rounds)).named("main"); });
  return registry;
}

std::string explain_failure(const activity::RunResult& run) {
  if (run.outcome != activity::Outcome::failed) return {};
  static const std::regex door{"OpenDoor([0-9]+)"};
  static const std::regex light{"LightRoom([0-9]+)On"};
  for (auto entry = run.trace.rbegin(); entry != run.trace.rend(); ++entry) {
    if (entry->outcome != activity::Outcome::succeeded)
      return fmt::format("{} did not succeed ({})", entry->action.empty() ? describe(entry->behavior) : entry->action,
                         to_string(entry->outcome));
    if (!entry->proposition) continue;
    std::smatch match;
    if (std::regex_match(*entry->proposition, match, door) && !entry->sensed)
      return fmt::format("Door{} is not open: the patrol cannot go on", match[1].str());
    if (std::regex_match(*entry->proposition, match, light) && entry->sensed)
      return fmt::format("a light in Room{} has been detected", match[1].str());
    return fmt::format("{} was {} and the plan has no way on", *entry->proposition, entry->sensed);
  }
  return "the plan failed before sensing anything";
}

}  // namespace tino::examples
