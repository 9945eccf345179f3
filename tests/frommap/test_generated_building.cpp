// --from-map on generated ring buildings (benchmarks/generator/ring_building):
// 100 rooms compile and plan; the plan has the Room12 structure, with the far
// room's two doors in the parts of Door4 and Door8.

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <regex>

#include "frommap_helpers.hpp"
#include "generator/ring_building.hpp"

using namespace tino::test;

namespace {

int count(const std::string& text, const std::string& part) {
  int n = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("a generated building of 100 rooms compiles and plans") {
  const tino::bench::RingBuilding building = tino::bench::ring_building_map(100);
  const auto map = write_text("ring100.map", building.map_text);
  const auto kb = scratch("ring100.kb");
  const auto written = tinoc("--from-map " + map.string() + " -o " + kb.string());
  REQUIRE_MESSAGE(written.code == 0, written.output);
  const std::string text = read_text(kb);
  CHECK(contains(text, fmt::format("{} corridors, 100 rooms, {} doors", building.corridors, building.doors)));
  CHECK(count(text, "= EnterDoor(") == building.doors);

  const auto run = tinoc(kb.string() + " --map " + map.string() + " --init " + building.start_corridor + " --goal " +
                         building.far_room + " -o " + scratch("ring100-out").string());
  REQUIRE_MESSAGE(run.code == 0, run.output);
  const std::string plan = plan_listing(run.output);
  // Sense the far room's first door; enter, or go round to its other door, sense it and enter.
  CHECK(count(plan, "SenseOpenDoor") == 2);
  CHECK(count(plan, "EnterD") == 2);
  std::smatch doors;
  REQUIRE(std::regex_search(
      plan, doors,
      std::regex(
          R"(SenseOpenDoor(\d+)\n  if OpenDoor\1\n    EnterD\1\n    SUCCESS\n  else ClosedDoor\1\n(    Follow\w+\n)+    SenseOpenDoor(\d+)\n    if OpenDoor\3\n      EnterD\3\n)")));
  CHECK(doors[1] != doors[3]);
  CHECK(contains(run.output, "success probability: 0.75\n"));
  CHECK(contains(run.output, "99 of 101 sensed propositions irrelevant to the goal"));
}

TEST_CASE("small generated buildings: every size from 1 to 7 rooms gives a KB that plans") {
  for (int rooms = 1; rooms <= 7; ++rooms) {
    CAPTURE(rooms);
    const tino::bench::RingBuilding building = tino::bench::ring_building_map(rooms);
    const auto map = write_text(fmt::format("ring{}.map", rooms), building.map_text);
    const auto kb = scratch(fmt::format("ring{}.kb", rooms));
    const auto written = tinoc("--from-map " + map.string() + " -o " + kb.string());
    REQUIRE_MESSAGE(written.code == 0, written.output);
    const auto run = tinoc(kb.string() + " --map " + map.string() + " --init " + building.start_corridor + " --goal " +
                           building.far_room + " -o " + scratch(fmt::format("ring{}-out", rooms)).string());
    CHECK_MESSAGE(run.code == 0, run.output);
  }
}
