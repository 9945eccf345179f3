#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "map/map.hpp"

using namespace tino::map;

TEST_CASE("kb/office.map: the thesis's office with the KB's names") {
  const auto m = load_map(TINO_SOURCE_DIR "/kb/office.map");
  CHECK(m.lines.size() == 20);
  REQUIRE(m.robot_home());
  CHECK(m.place_at({m.robot_home()->x_mm, m.robot_home()->y_mm}) == "Corridor1");
  for (auto name : {"Corridor1", "Corridor5", "Corridor7"}) {
    const auto* c = m.find_corridor(name);
    REQUIRE(c);
    CHECK(c->width_mm == 2000);
  }
  for (auto name : {"Room10", "Room11", "Room12", "Room13"}) {
    const auto* r = m.find_room(name);
    REQUIRE(r);
    const double w = r->max.x - r->min.x, h = r->max.y - r->min.y;
    CHECK(w >= 4000);
    CHECK(w <= 6000);
    CHECK(h >= 4000);
    CHECK(h <= 6000);
  }
  struct Expect { const char* door; const char* a; const char* b; };
  for (auto e : {Expect{"Door2", "Corridor1", "Room10"}, Expect{"Door3", "Corridor1", "Room11"},
                 Expect{"Door4", "Corridor1", "Room12"}, Expect{"Door6", "Corridor5", "Room13"},
                 Expect{"Door8", "Corridor7", "Room12"}}) {
    const auto* d = m.find_door(e.door);
    REQUIRE(d);
    CHECK(d->joins[0] == e.a);
    CHECK(d->joins[1] == e.b);
    CHECK(d->width_mm() == doctest::Approx(900));
    // The gap is open in the walls, and it lies on the border of the room it opens.
    const auto* room = m.find_room(e.b);
    const auto mid = d->gap.midpoint();
    CHECK((mid.x == room->min.x || mid.x == room->max.x || mid.y == room->min.y || mid.y == room->max.y));
  }
  // The U: corridors share their junction points.
  CHECK(m.find_corridor("Corridor1")->centre_line.a == m.find_corridor("Corridor5")->centre_line.b);
  CHECK(m.find_corridor("Corridor7")->centre_line.a == m.find_corridor("Corridor5")->centre_line.a);
  CHECK(m.place_at({12500, 4500}) == "Room12");
  CHECK(m.place_at({6000, 4500}) == "Corridor5");
}

TEST_CASE("map errors name the file and the line") {
  const auto error_of = [](std::string_view text) -> std::string {
    try {
      parse_map(text, "bad.map");
    } catch (const MapError& e) {
      return e.what();
    }
    return "";
  };
  CHECK(error_of("2D-Mop\n") == "bad.map:1: the first line must be `2D-Map`");
  CHECK(error_of("2D-Map\nLINES\n0 0 1\n") == "bad.map:3: a wall line needs 4 numbers (x1 y1 x2 y2), found 3");
  CHECK(error_of("2D-Map\nLINES\n0 0 x 1\n").find("`x` is not a number") != std::string::npos);
  CHECK(error_of("2D-Map\nCairn: TinoDoor 0 0 0 \"joins=A,B\" ICON \"D\" 0 0 1 0\n").find("joins `A`") != std::string::npos);
  CHECK(error_of("2D-Map\nCairn: TinoCorridor 0 0 0 \"\" ICON \"C\" 0 0 1 0\n").find("width=") != std::string::npos);
  CHECK(error_of("2D-Map\nCairn: TinoRoom 0 0 0 \"\" ICON \"R\" 0 0 1\n").find("4 trailing numbers") != std::string::npos);
  CHECK(error_of("2D-Map\nCairn: TinoRoom 0 0 0 \"\" ICON \"R\" 0 0 1 1\nCairn: TinoRoom 0 0 0 \"\" ICON \"R\" 0 0 1 1\n")
            .find("bad.map:3: `R` is defined twice (first on line 2)") != std::string::npos);
  CHECK(error_of("2D-Map\nCairn: Goal 0 0 0 \"unterminated ICON \"G\"\n").find("Cairn") != std::string::npos);
  CHECK(error_of("").find("empty") != std::string::npos);
  // MobileSim's own example, unknown header keys and all, loads.
  const auto m = parse_map("2D-Map\nLineMinPos: 0 0\nLineMaxPos: 10260 10080\nNumLines: 2\n"
                           "Cairn: RobotHome 5090 3580 54 \"\" ICON \"Home\"\nLINES\n0 0 10260 0\n0 10080 10260 10080\nDATA\n");
  CHECK(m.lines.size() == 2);
  CHECK(m.robot_home()->th_deg == 54);
}

TEST_CASE("every map the project ships keeps to what ARIA's ArMap reads") {
  // ArMap refuses a count header that is not a positive integer
  // (`NumPoints: 0` included: "bad argument, should be one integer") and
  // wants every custom Cairn type declared by a MapInfo line.
  const std::set<std::string> aria_types{"RobotHome", "Goal", "GoalWithHeading", "Dock", "ForbiddenLine",
                                         "ForbiddenArea", "Label"};
  int maps = 0;
  for (const auto* folder : {"kb", "examples", "tests/fuzz/seeds/fuzz_map_reader"}) {
    const auto root = std::filesystem::path(TINO_SOURCE_DIR) / folder;
    if (!std::filesystem::exists(root)) continue;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
      if (entry.path().extension() != ".map") continue;
      CAPTURE(entry.path().string());
      ++maps;
      const auto m = load_map(entry.path());
      std::ifstream in(entry.path());
      std::string line;
      while (std::getline(in, line)) {
        if (!line.starts_with("Num")) continue;
        const auto colon = line.find(':');
        REQUIRE(colon != std::string::npos);
        const auto value = std::stol(line.substr(colon + 1));
        CHECK(value > 0);
      }
      for (const auto& c : m.cairns) {
        if (aria_types.count(c.type)) continue;
        const bool declared = std::any_of(m.map_info.begin(), m.map_info.end(), [&](const std::string& info) {
          return info.find("Name=" + c.type + " ") != std::string::npos || info.ends_with("Name=" + c.type);
        });
        CHECK_MESSAGE(declared, "Cairn type " << c.type << " has no MapInfo declaration");
      }
    }
  }
  CHECK(maps >= 3);
}
