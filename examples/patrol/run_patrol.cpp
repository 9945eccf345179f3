// tino-patrol: runs one of the surveillance activities (PATROL, LIGHTS_PATROL
// or a generated COND_PLAN_FOR_...) against a scripted world and prints what
// the robot would do. A dry run of the on-robot program.
//
//   tino-patrol PATROL --rounds 1 --all-doors-open
//   tino-patrol LIGHTS_PATROL --rounds 1 --all-doors-open --set LightRoom12On=true
//   tino-patrol SURVEILLANCE --all-doors-open --signal 2:pause --signal 5:resume --signal 8:stop
#include <charconv>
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
  std::vector<std::string> signal_texts;
  app.add_option("--signal", signal_texts,
                 "SECONDS:SIGNAL, sent to the activity (named `main`) at that time of the run: "
                 "pause, resume or stop for SURVEILLANCE");
  CLI11_PARSE(app, argc, argv);

  std::vector<tino::examples::TimedSignal> signals;
  for (const auto& text : signal_texts) {
    const auto colon = text.find(':');
    double seconds = -1;
    if (colon != std::string::npos) std::from_chars(text.data(), text.data() + colon, seconds);
    if (colon == std::string::npos || seconds < 0 || colon + 1 == text.size()) {
      std::fprintf(stderr, "error: `--signal %s`: expected SECONDS:SIGNAL, e.g. 2.5:pause\n", text.c_str());
      return 2;
    }
    signals.push_back({std::chrono::milliseconds{static_cast<long long>(seconds * 1000 + 0.5)}, "main",
                       text.substr(colon + 1)});
  }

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
    const auto run = executor.run(signals.empty() ? std::move(*activity)
                                                  : tino::examples::OPERATOR(std::move(*activity), signals));
    for (const auto& entry : run.trace) fmt::print("{:>6}  {}\n", entry.started, describe(entry));
    fmt::print("{} {} after {} cycles, cost {}\n", name, to_string(run.outcome), run.cycles, run.cost);
    if (auto why = tino::examples::explain_failure(run); !why.empty()) fmt::print("{}\n", why);
    return run.outcome == tino::activity::Outcome::succeeded ? 0 : 1;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "error: %s\n", error.what());
    return 2;
  }
}
