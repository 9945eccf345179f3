// `tinoc --from-foe`: planning replayed from the FOE a previous run saved
// with --json gives that run's plans, listing and generated files alike.

#include <doctest/doctest.h>

#include <filesystem>
#include <fmt/format.h>

#include <sstream>

#include "support/files.hpp"
#include "support/run_command.hpp"

namespace {

namespace fs = std::filesystem;
using Run = tino::test::CommandResult;

Run tinoc(const std::string& arguments) { return tino::test::run_command(std::string(TINOC_PATH) + " " + arguments); }

// tinoc's standard output without the lines that report time taken.
std::string without_times(const std::string& output) {
  std::istringstream in(output);
  std::string line, out;
  while (std::getline(in, line)) {
    if (line.find("time") == std::string::npos) out += line + "\n";
  }
  return out;
}

}  // namespace

TEST_CASE("a plan replayed from a saved FOE is the plan the KB gives, state numbers and files included") {
  struct Case {
    const char* kb;
    const char* goals;
  };
  // mail.kb and surveillance.kb have no `init`: the FOE is the one from --init.
  for (const Case& c : {Case{"kb/office.kb", "--goal Room12 --goal Room13"}, Case{"kb/two-doors.kb", ""},
                        Case{"kb/two-doors-one-open.kb", ""}, Case{"kb/robocup.kb", "--vocabulary kb/robocup.vocabulary.json"},
                        Case{"kb/mail.kb", "--init 'Corridor1 ⊓ PkgRoom10'"},
                        Case{"kb/surveillance.kb", "--init Corridor1 --goal Room11 --goal 'Corridor1 ⊓ LightRoom10Off'"}}) {
    CAPTURE(c.kb);
    fs::path saved = tino::test::fresh_directory("tino-from-foe-", "saved");
    fs::path replayed = tino::test::fresh_directory("tino-from-foe-", "replayed");
    const std::string common = fmt::format("{} {} --emit colbert,plan-dot,json --validate", c.kb, c.goals);
    Run first = tinoc(fmt::format("{} -o {} --json {}/foe.json", common, saved.string(), saved.string()));
    REQUIRE_MESSAGE(first.code == 0, first.output);
    Run second = tinoc(fmt::format("{} -o {} --from-foe {}/foe.json", common, replayed.string(), saved.string()));
    REQUIRE_MESSAGE(second.code == 0, second.output);
    CHECK(without_times(second.output) == without_times(first.output));
    for (const auto& entry : fs::directory_iterator(replayed)) {
      CAPTURE(entry.path().filename().string());
      CHECK(tino::test::read_file(entry.path()) == tino::test::read_file(saved / entry.path().filename()));
    }
    CHECK(std::distance(fs::directory_iterator(replayed), fs::directory_iterator()) + 1 ==
          std::distance(fs::directory_iterator(saved), fs::directory_iterator()));  // all but foe.json
  }
}

TEST_CASE("--from-foe refuses an FOE of another initial state or KB, and a file it cannot read") {
  fs::path dir = tino::test::fresh_directory("tino-from-foe-", "refused");
  REQUIRE(tinoc(fmt::format("kb/two-doors.kb --json {}/foe.json -o {}", dir.string(), dir.string())).code == 0);
  Run other_init = tinoc(fmt::format("kb/two-doors.kb --init Corridor5 --from-foe {}/foe.json --check", dir.string()));
  CHECK(other_init.code == 1);
  CHECK(other_init.output.find("starts from another initial state than `Corridor5`") != std::string::npos);
  Run other_kb = tinoc(fmt::format("kb/office.kb --from-foe {}/foe.json --goal Room12 -o {}", dir.string(), dir.string()));
  CHECK(other_kb.code == 1);
  CHECK(other_kb.output.find("the FOE is not of this KB") != std::string::npos);
  Run missing = tinoc(fmt::format("kb/two-doors.kb --from-foe {}/none.json -o {}", dir.string(), dir.string()));
  CHECK(missing.code == 1);
  CHECK(missing.output.find("cannot open the FOE file") != std::string::npos);
}
