// tino-patrol: runs one of the surveillance activities (PATROL, LIGHTS_PATROL
// or a generated COND_PLAN_FOR_...) against a scripted world and prints what
// the robot would do. A dry run of the on-robot program.
//
//   tino-patrol PATROL --rounds 1 --all-doors-open
//   tino-patrol LIGHTS_PATROL --rounds 1 --all-doors-open --set LightRoom12On=true
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "patrol/patrol.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Run a surveillance activity against a scripted world"};
  std::string name;
  int rounds = tino::examples::forever;
  bool all_open = false;
  std::vector<std::string> settings;
  std::uint64_t max_cycles = 10000;
  app.add_option("activity", name, "PATROL, LIGHTS_PATROL or a generated COND_PLAN_FOR_...")->required();
  app.add_option("--rounds", rounds, "rounds of a patrol (0: until the cycle budget runs out)");
  app.add_flag("--all-doors-open", all_open, "every door open and every light off");
  app.add_option("--set", settings, "a sensed proposition's value, e.g. OpenDoor4=false");
  app.add_option("--max-cycles", max_cycles, "stop after this many 100 ms cycles");
  CLI11_PARSE(app, argc, argv);

  tino::activity::Script script;
  script.max_cycles = max_cycles;
  if (all_open) {
    for (int door : {2, 3, 4, 6, 8}) script.world[fmt::format("OpenDoor{}", door)] = true;
    for (int room : {10, 11, 12, 13}) script.world[fmt::format("LightRoom{}On", room)] = false;
  }
  for (const auto& setting : settings) {
    const auto equals = setting.find('=');
    const std::string value = equals == std::string::npos ? "" : setting.substr(equals + 1);
    if (equals == std::string::npos || (value != "true" && value != "false")) {
      std::fprintf(stderr, "error: `--set %s`: expected PROPOSITION=true or PROPOSITION=false\n", setting.c_str());
      return 2;
    }
    script.world[setting.substr(0, equals)] = value == "true";
  }

  const auto registry = tino::examples::surveillance_registry(rounds);
  auto activity = registry.make(name);
  if (!activity) {
    std::fprintf(stderr, "error: no activity `%s`; known: %s\n", name.c_str(),
                 fmt::format("{}", fmt::join(registry.names(), ", ")).c_str());
    return 2;
  }
  try {
    tino::activity::ScriptedExecutor executor{script};
    const auto run = executor.run(std::move(*activity));
    for (const auto& entry : run.trace) fmt::print("{:>6}  {}\n", entry.started, describe(entry));
    fmt::print("{} {} after {} cycles, cost {}\n", name, to_string(run.outcome), run.cycles, run.cost);
    if (auto why = tino::examples::explain_failure(run); !why.empty()) fmt::print("{}\n", why);
    return run.outcome == tino::activity::Outcome::succeeded ? 0 : 1;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "error: %s\n", error.what());
    return 2;
  }
}
