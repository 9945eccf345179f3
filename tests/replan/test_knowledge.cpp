// The KA state's parts: the office KB's place concepts as the bindings and
// the map make them, what holds where, and one line per change.
#include <doctest/doctest.h>

#include <algorithm>

#include "knowledge/knowledge_state.hpp"
#include "replan/replanner.hpp"
#include "support/office_map.hpp"

namespace tino::generated::office { const char* knowledge(); }

using namespace tino;

namespace {

using test::office_map;

}  // namespace

TEST_CASE("KA state: the office's places from the localised pose, the sensed literals, one line per change") {
  replan::Replanner replanner(tino::generated::office::knowledge(), office_map());
  std::vector<std::string> lines;
  replanner.print = [&](const std::string& line) { lines.push_back(line); };
  replanner.observe_pose({15000, 8000}, 1);  // RobotHome
  CHECK(replanner.knowledge().describe() == "Corridor1");
  replanner.observe_pose({14900, 8050}, 2);  // no concept changed: no line
  CHECK(lines.size() == 1);
  replanner.observe_pose({12500, 8000}, 3);  // at Door4's approach point
  CHECK(replanner.knowledge().describe() == "CloseToDoor4");
  CHECK(std::find(replanner.knowledge().places().begin(), replanner.knowledge().places().end(), "Corridor1") !=
        replanner.knowledge().places().end());
  replanner.observe_pose({12500, 5000}, 4);
  CHECK(replanner.knowledge().describe() == "Room12");
  replanner.observe_pose({6000, 2500}, 5);
  CHECK(replanner.knowledge().describe() == "Corridor5");
  replanner.observe_pose({2000, 4500}, 6);
  CHECK(replanner.knowledge().describe() == "Room13");
  CHECK(lines.size() == 5);
  CHECK(lines.back() == "   0.6 s  knows Room13");
}

TEST_CASE("KA state: a sensed literal replaces its opposite, and the plan's expected place wins within the tolerance") {
  const std::vector<knowledge::PlaceConcept> places = {
      {"Corridor1", knowledge::PlaceConcept::Kind::area, "Corridor1", ""},
      {"Corridor5", knowledge::PlaceConcept::Kind::area, "Corridor5", ""},
      {"CloseToDoor4", knowledge::PlaceConcept::Kind::near_door, "Door4", "Corridor1"}};
  knowledge::KnowledgeState state(office_map(), places);
  int changes = 0;
  state.on_change = [&](const std::string&) { ++changes; };
  state.update_pose({6300, 7900});  // the junction of Corridor1 and Corridor5: the map says Corridor1
  CHECK(state.describe() == "Corridor1");
  state.expect({"Corridor5"});      // where FollowC1ToC5 leaves the robot
  CHECK(state.at_expected_places());
  CHECK(state.describe() == "Corridor5");
  state.update_pose({9000, 8000});  // 2 m into Corridor1: not where the plan expects
  CHECK_FALSE(state.at_expected_places());
  CHECK(state.describe() == "Corridor1");
  state.observe({"OpenDoor4", "ClosedDoor4", true});
  state.observe({"OpenDoor4", "ClosedDoor4", false});
  CHECK(state.describe() == "Corridor1 ⊓ ClosedDoor4");
  CHECK(state.observed("OpenDoor4") == false);
  CHECK(changes == 5);
}

TEST_CASE("the knowledge a program carries: bad documents are refused with a message") {
  CHECK_THROWS_WITH_AS(replan::Replanner("not json", office_map()), "the program's knowledge is not a tino-knowledge document",
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(
      replan::Replanner(R"({"format": "tino-knowledge", "kb": "bad", "source": "concept A; B <= C;", "tasks": []})", office_map()),
      "the KB bad the program carries does not compile", std::invalid_argument);
}
