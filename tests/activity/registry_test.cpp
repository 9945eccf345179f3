#include <doctest/doctest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "activity/registry.hpp"
#include "activity/scripted_executor.hpp"

using namespace tino::activity;

namespace {
Activity go(std::string name) {
  const Behavior behavior{std::move(name)};
  co_await start(behavior).or_fail();
}
}  // namespace

TEST_CASE("the registry makes a fresh activity by name") {
  Registry registry;
  registry.add("COND_PLAN_FOR_Room12", [] { return go("Room12"); });
  registry.add("COND_PLAN_FOR_Room11", [] { return go("Room11"); });
  CHECK(registry.names() == std::vector<std::string>{"COND_PLAN_FOR_Room11", "COND_PLAN_FOR_Room12"});
  CHECK(registry.contains("COND_PLAN_FOR_Room12"));
  CHECK_FALSE(registry.make("COND_PLAN_FOR_Room99").has_value());

  ScriptedExecutor executor{{}};
  for (int twice = 0; twice < 2; ++twice) {
    auto activity = registry.make("COND_PLAN_FOR_Room12");
    REQUIRE(activity.has_value());
    auto result = executor.run(std::move(*activity));
    CHECK(result.started() == std::vector<std::string>{"Room12()"});
  }
}

TEST_CASE("the registry refuses a name twice, also when merging") {
  Registry registry;
  registry.add("PATROL", [] { return go("A"); });
  CHECK_THROWS_WITH_AS(registry.add("PATROL", [] { return go("B"); }), doctest::Contains("`PATROL`"),
                       std::invalid_argument);
  Registry other;
  other.add("LIGHTS_PATROL", [] { return go("C"); });
  other.add("PATROL", [] { return go("D"); });
  CHECK_THROWS_AS(registry.merge(other), std::invalid_argument);
  CHECK(registry.names() == std::vector<std::string>{"PATROL"});  // nothing half merged
  Registry third;
  third.add("LIGHTS_PATROL", [] { return go("C"); });
  registry.merge(third);
  CHECK(registry.names().size() == 2);
}
