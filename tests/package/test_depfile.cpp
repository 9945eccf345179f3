// tinoc --depfile, what tino_add_activities's add_custom_command(DEPFILE)
// reads: the files written as targets, every KB file read (includes too) as
// prerequisites, in Make's syntax.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "support/files.hpp"
#include "support/run_command.hpp"

namespace fs = std::filesystem;

namespace {

}  // namespace

TEST_CASE("tinoc --depfile: the generated files depend on the KB and every file it includes") {
  const fs::path dir = fs::path(TINO_BINARY_DIR) / "tests/package/depfile";
  fs::remove_all(dir);
  const std::string kb = TINO_SOURCE_DIR "/kb/two-doors-one-open.kb";
  const auto r = tino::test::run_command(TINO_BINARY_DIR "/compiler/driver/tinoc '" + kb + "' -o '" + dir.string() +
                                         "' --depfile '" + (dir / "out.d").string() + "'");
  INFO(r.output);
  REQUIRE(r.code == 0);
  const std::string expected = (dir / "two_doors_one_open_activities.hpp").string() + " " +
                               (dir / "two_doors_one_open_activities.cpp").string() + " " +
                               (dir / "two-doors-one-open_plans.json").string() + ": \\\n  " + kb + " \\\n  " +
                               TINO_SOURCE_DIR "/kb/two-doors.kb\n";
  CHECK(tino::test::read_file(dir / "out.d") == expected);
}

TEST_CASE("tinoc --depfile: a KB that does not compile writes no depfile and fails") {
  const fs::path dir = fs::path(TINO_BINARY_DIR) / "tests/package/depfile-bad";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "bad.kb") << "concept Hall;\ngoal Lab;\n";
  const auto r = tino::test::run_command(TINO_BINARY_DIR "/compiler/driver/tinoc '" + (dir / "bad.kb").string() +
                                         "' -o '" + dir.string() + "' --depfile '" + (dir / "out.d").string() + "'");
  CHECK(r.code != 0);
  CHECK(r.output.find((dir / "bad.kb").string() + ":2:") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "out.d"));
}
