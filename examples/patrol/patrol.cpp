#include "patrol/patrol.hpp"

#include <regex>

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

activity::Registry surveillance_registry(int rounds) {
  activity::Registry registry;
  registry.merge(plans::activities());
  registry.add("PATROL", [rounds] { return PATROL(rounds); });
  registry.add("LIGHTS_PATROL", [rounds] { return LIGHTS_PATROL(rounds); });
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
