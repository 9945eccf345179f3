// `tinoc --explain` on the demo's own run: the state numbers of the plan
// (its JSON) are the numbers --explain answers for, in the same command line.

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "support/files.hpp"
#include "support/run_command.hpp"

namespace {

// The SUCCESS leaves' states and each step's (state, action) of a plan's steps.
void collect(const nlohmann::json& steps, std::vector<int>& successes, std::vector<std::pair<int, std::string>>& actions) {
  for (const auto& step : steps) {
    if (step["kind"] == "success") successes.push_back(step["state"]);
    if (step.contains("action")) actions.emplace_back(step["state"], step["action"]);
    if (step.contains("if_true")) collect(step["if_true"], successes, actions);
    if (step.contains("if_false")) collect(step["if_false"], successes, actions);
  }
}

}  // namespace

TEST_CASE("--explain numbers states as the plan of the same run does") {
  namespace fs = std::filesystem;
  const fs::path out = fs::temp_directory_path() / "tino-explain-runs";
  fs::remove_all(out);
  const std::string run = fmt::format("cd '{}' && '{}' kb/office.kb --goal Room12 -o '{}'", TINO_SOURCE_DIR, TINOC_PATH, out.string());
  auto planned = tino::test::run_command(run);
  REQUIRE(planned.code == 0);
  const auto plans = nlohmann::json::parse(tino::test::read_file(out / "office_plans.json"));
  std::vector<int> successes;
  std::vector<std::pair<int, std::string>> actions;
  collect(plans["plans"][0]["steps"], successes, actions);
  REQUIRE(successes.size() == 2);
  REQUIRE(actions.size() >= 5);

  std::string queries;
  for (int state : successes) queries += fmt::format(" --explain s{}:Room12", state);
  for (const auto& [state, action] : actions) queries += fmt::format(" --explain s{}:{}", state, action);
  auto explained = tino::test::run_command(run + queries);
  REQUIRE_MESSAGE(explained.code == 0, explained.output);
  for (int state : successes) {
    // The SUCCESS state knows the goal, and says why.
    CHECK(explained.output.find(fmt::format("`Room12` in s{}: effect of `EnterD", state)) != std::string::npos);
  }
  for (const auto& [state, action] : actions) {
    // Every action the plan takes is executable in the state it takes it in.
    CAPTURE(action);
    const std::string name = state == 0 ? std::string("init") : fmt::format("s{}", state);
    CHECK(explained.output.find(fmt::format("`{}` is executable in {}", action, name)) != std::string::npos);
  }
  fs::remove_all(out);
}
