// Maps --from-map cannot make a KB of: located errors in the map file, exit 1,
// nothing written; and the warnings of maps it can.

#include <doctest/doctest.h>
#include <fmt/format.h>

#include "frommap_helpers.hpp"

using namespace tino::test;

namespace {

const std::string office = read_text(std::string(TINO_SOURCE_DIR) + "/kb/office.map");

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE_MESSAGE(at != std::string::npos, from);
  return text.replace(at, from.size(), to);
}

// Inserts `line` before the map's LINES section.
std::string with_line(const std::string& text, const std::string& line) {
  return replaced(text, "LINES\n", line + "\nLINES\n");
}

struct Refusal {
  int code;
  std::string output;
  std::string path;  // of the map written
  std::string text;
};

Refusal from_map(const std::string& name, const std::string& text) {
  const auto map = write_text(name + ".map", text);
  const auto kb = scratch(name + ".kb");
  std::filesystem::remove(kb);
  const auto run = tinoc("--from-map " + map.string() + " -o " + kb.string());
  CHECK_FALSE(std::filesystem::exists(kb));
  return {run.code, run.output, map.string(), text};
}

// "--> <map>:<line of the object>:"
// The arrow stands one column left of the snippet's gutter, which is as wide
// as the line number (rustc's layout).
std::string at_object(const Refusal& r, const std::string& label) {
  const auto line = line_containing(r.text, fmt::format("ICON \"{}\"", label));
  return fmt::format("{}--> {}:{}:", std::string(fmt::format("{}", line).size() + 1, ' '), r.path, line);
}

}  // namespace

TEST_CASE("a room without a door") {
  const Refusal r = from_map(
      "no-door",
      replaced(office, "Cairn: TinoDoor 5000 4450 180 \"joins=Corridor5,Room13\" ICON \"Door6\" 5000 4000 5000 4900\n",
               ""));
  CHECK(r.code == 1);
  CHECK(contains(r.output, "error: room `Room13` has no door\n" + at_object(r, "Room13")));
}

TEST_CASE("overlapping rooms") {
  const Refusal r = from_map(
      "overlap",
      with_line(office,
                "Cairn: TinoRoom 10000 11000 0 \"\" ICON \"Room14\" 9000 10000 12000 12000\n"
                "Cairn: TinoDoor 10450 9000 90 \"joins=Corridor1,Room14\" ICON \"Door9\" 10000 10000 10900 10000"));
  CHECK(r.code == 1);
  CHECK(contains(r.output, "error: room `Room14` overlaps room `Room10`\n" + at_object(r, "Room14")));
  CHECK(contains(r.output, "error: room `Room14` overlaps room `Room11`\n"));
  CHECK(contains(r.output, "note: `Room10` is defined here\n" + at_object(r, "Room10")));
}

TEST_CASE("a door that joins an unknown place: the map reader's error, located") {
  const Refusal r = from_map("unknown-place", replaced(office, "joins=Corridor1,Room10", "joins=Corridor9,Room10"));
  CHECK(r.code == 1);
  // The wording is the map reader's (runtime/map); the location is ours.
  CHECK(contains(r.output, "error: "));
  CHECK(contains(r.output, "Corridor9"));
  CHECK(contains(r.output, fmt::format("  --> {}:{}:1\n", r.path, line_containing(r.text, "ICON \"Door2\""))));
}

TEST_CASE("a door whose gap is not on its room's boundary, or off its corridor") {
  const Refusal r =
      from_map("gap", replaced(office, "ICON \"Door4\" 12000 7000 12900 7000", "ICON \"Door4\" 12000 6000 12900 6000"));
  CHECK(r.code == 1);
  CHECK(contains(r.output, "error: the gap of door `Door4` is not on the boundary of its room `Room12`\n" +
                               at_object(r, "Door4")));
  CHECK(
      contains(r.output,
               "error: the gap of door `Door4` is 2.00 m from the centre line of `Corridor1`, not on its side (1.00 m "
               "from it, half the corridor's width)\n"));
}

TEST_CASE("a door must go from a corridor into a room") {
  Refusal r = from_map("room-first", replaced(office, "joins=Corridor1,Room10", "joins=Room10,Corridor1"));
  CHECK(r.code == 1);
  CHECK(contains(r.output, "error: door `Door2` joins `Room10` and `Corridor1`, not a corridor and a room\n" +
                               at_object(r, "Door2")));
  CHECK(contains(r.output, "help: write the corridor first, `joins=Corridor1,Room10`"));
  r = from_map("two-rooms", replaced(office, "joins=Corridor1,Room10", "joins=Room11,Room10"));
  CHECK(r.code == 1);
  CHECK(contains(r.output, "note: the standard vocabulary's EnterDoor and ExitDoor go between a corridor and a room"));
}

TEST_CASE("a label that cannot be a KB name, and labels whose KB names clash") {
  // The room's door and lamp name it too.
  Refusal r = from_map("label", replaced(replaced(replaced(office, "ICON \"Room13\"", "ICON \"Room-13\""),
                                                  "Corridor5,Room13", "Corridor5,Room-13"),
                                         "room=Room13", "room=Room-13"));
  CHECK(r.code == 1);
  CHECK(contains(r.output, "error: the TinoRoom `Room-13` cannot be a KB name\n" + at_object(r, "Room-13")));
  r = from_map(
      "clash",
      with_line(office, "Cairn: TinoCorridor 3000 12000 0 \"width=2000\" ICON \"ClosedDoor2\" 1000 12000 5000 12000"));
  CHECK(r.code == 1);
  CHECK(contains(
      r.output, "error: `ClosedDoor2` would name two things in the KB: it comes from `Door2` and from `ClosedDoor2`\n" +
                    at_object(r, "Door2")));
}

TEST_CASE("not a building: no corridor, not a map, no file") {
  Refusal r = from_map("empty", "2D-Map\nLINES\nDATA\n");
  CHECK(r.code == 1);
  CHECK(contains(r.output, "has no TinoCorridor: --from-map needs at least one corridor"));
  r = from_map("garbage", "not a map\n");
  CHECK(r.code == 1);
  CHECK(contains(r.output, fmt::format("  --> {}:1:1\n", r.path)));
}

TEST_CASE("warnings: a corridor that ends on another's middle, a corridor joined to nothing") {
  const auto map = write_text(
      "t-junction.map",
      with_line(office, "Cairn: TinoCorridor 11000 8500 90 \"width=1000\" ICON \"Corridor9\" 11000 8000 11000 9000"));
  const auto run = tinoc("--from-map " + map.string() + " -o " + scratch("t-junction.kb").string());
  CHECK(run.code == 0);
  CHECK(
      contains(run.output,
               "warning: corridor `Corridor9` ends on the middle of `Corridor1`: no move is generated between them\n"));
  CHECK(contains(run.output, "warning: corridor `Corridor9` has no door and meets no other corridor\n"));
}
