// tinoc --vocabulary FILE... and --map FILE as a user runs them: every
// thesis KB passes, mismatches and bad manifests are located errors with
// exit code 1.

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/run_command.hpp"

namespace fs = std::filesystem;

namespace {

tino::test::CommandResult tinoc(const std::string& arguments) {
  return tino::test::run_command(std::string(TINOC_PATH) + " " + arguments);
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

fs::path write(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "tino-bindings-test";
  fs::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary) << text;
  return dir / name;
}

}  // namespace

TEST_CASE("every thesis KB passes the check, on the office map where it moves in it") {
  for (const char* kb : {"office", "two-doors", "two-doors-one-open", "surveillance", "mail"}) {
    CAPTURE(kb);
    const auto run = tinoc(std::string("kb/") + kb + ".kb --check --map kb/office.map");
    CHECK_MESSAGE(run.code == 0, run.output);
    CHECK_FALSE(contains(run.output, "warning: action"));
  }
  const auto robocup = tinoc("kb/robocup.kb --check --vocabulary kb/robocup.vocabulary.json");
  CHECK_MESSAGE(robocup.code == 0, robocup.output);
}

TEST_CASE("robocup.kb without its own manifest: its behaviors are unknown, exit 1") {
  const auto run = tinoc("kb/robocup.kb --check");
  CHECK(run.code == 1);
  CHECK(contains(run.output, "error: unknown behavior `Kick`\n  --> kb/robocup.kb:8:23\n"));
  CHECK(contains(run.output, "error: unknown behavior `LookForGoalie`"));
}

TEST_CASE("a mismatch fails the compilation with exit 1, and no output is written") {
  const fs::path kb = write("wrong-door.kb",
                            "concept Corridor1, Room12;\nmoving EnterD9 = EnterDoor(Door9);\n"
                            "Corridor1 ↦ ∃ₖ EnterD9 ⊓ ∀EnterD9.Room12;\ninit Corridor1;\ngoal Room12;\n");
  const fs::path out = fs::temp_directory_path() / "tino-bindings-test" / "out";
  fs::remove_all(out);
  CHECK(tinoc(kb.string() + " -o " + out.string()).code == 0);  // no map: nothing to look up
  fs::remove_all(out);
  const auto run = tinoc(kb.string() + " --map kb/office.map -o " + out.string());
  CHECK(run.code == 1);
  CHECK(contains(run.output, "error: `Door9` is not in the map kb/office.map\n"));
  CHECK(contains(run.output, "wrong-door.kb:2:28"));
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("--vocabulary: repeatable, an identical redefinition is fine, a different one is an error") {
  CHECK(tinoc("kb/robocup.kb --check --vocabulary kb/robocup.vocabulary.json --vocabulary "
              "runtime/behaviors/standard.vocabulary.json --vocabulary kb/robocup.vocabulary.json")
            .code == 0);
  const fs::path other = write("other.vocabulary.json", R"({"tino_vocabulary": 1, "name": "other", "behaviors": [
  {"name": "Kick", "parameters": [], "senses": false}
]})");
  const auto run =
      tinoc("kb/robocup.kb --check --vocabulary kb/robocup.vocabulary.json --vocabulary " + other.string());
  CHECK(run.code == 1);
  CHECK(contains(run.output,
                 "error: bad vocabulary manifest: behavior `Kick` is declared as `Kick()` here but as "
                 "`Kick(direction: none)` in kb/robocup.vocabulary.json\n"));
  CHECK(contains(run.output, "other.vocabulary.json:2:12\n"));
}

TEST_CASE("a bad manifest is a located error") {
  const fs::path broken = write("broken.vocabulary.json", "{\n  \"tino_vocabulary\": 1,\n  \"name\": \"x\",\n}\n");
  auto run = tinoc("kb/office.kb --check --vocabulary " + broken.string());
  CHECK(run.code == 1);
  CHECK(contains(run.output, "error: bad vocabulary manifest: invalid JSON: syntax error"));
  CHECK(contains(run.output, "broken.vocabulary.json:4:1\n"));

  const fs::path kind = write("kind.vocabulary.json", R"({"tino_vocabulary": 1, "name": "k", "behaviors": [
  {"name": "Wave", "parameters": [{"name": "at", "kinds": ["rom"]}], "senses": false}
]})");
  run = tinoc("kb/office.kb --check --vocabulary " + kind.string());
  CHECK(run.code == 1);
  CHECK(
      contains(run.output, "error: bad vocabulary manifest: unknown kind `rom` for parameter `at` of behavior `Wave`"));
  CHECK(contains(run.output, "kind.vocabulary.json:2:60\n"));
  CHECK(contains(run.output, "^^^^^"));

  run = tinoc("kb/office.kb --check --vocabulary no-such.vocabulary.json");
  CHECK(run.code == 1);
  CHECK(contains(run.output, "error: cannot open the vocabulary file `no-such.vocabulary.json`"));
}

TEST_CASE("--map: a map that does not load is a located error") {
  const fs::path map =
      write("bad.map", "2D-Map\nCairn: TinoDoor 0 0 0 \"joins=Corridor1,Nowhere\" ICON \"Door1\" 0 0 900 0\n");
  const auto run = tinoc("kb/office.kb --check --map " + map.string());
  CHECK(run.code == 1);
  CHECK(contains(run.output, "bad.map:2:1\n"));
  CHECK(contains(run.output, "Nowhere"));  // the map reader's own words
  CHECK(tinoc("kb/office.kb --check --map no-such.map").code == 1);
}
