// The replanner on the simulated robot, checked against the simulator's
// truth (docs/replanning.md): a door that closes after it was sensed open, a
// corridor blocked wall to wall (round it, and with no way left).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "monitored_run.hpp"

namespace tino::generated::office { const char* knowledge(); }
namespace tino::generated::lab_loop { const char* knowledge(); }

using namespace tino;
using activity::Outcome;

namespace {

const map::Map& lab_map() {
  static const map::Map map = map::load_map(TINO_SOURCE_DIR "/examples/lab/lab.map");
  return map;
}

bool ran(const test::MonitoredRun& run, const std::string& action) {
  return std::find(run.started.begin(), run.started.end(), action) != run.started.end();
}

void check_sensing_matches_truth(const test::MonitoredRun& run) {
  for (const auto& s : run.sensed) {
    INFO(s.proposition);
    CHECK(s.value == s.truth);
  }
}

}  // namespace

TEST_CASE("office Room12: Door4 closes after it was sensed open, the robot replans and enters Room12 by Door8") {
  test::RunSetup setup{&test::office_map(), tino::generated::office::knowledge(), "COND_PLAN_FOR_Room12"};
  setup.scenario.doors = {{"Door4", true}, {"Door8", true}};
  // The sensing of Door4 ends at 10.7 s of robot time; EnterD4 lines up
  // on the spot before it drives into the gap.
  setup.scenario.door_changes = {{11.5, {"Door4", false}}};
  const auto run = test::run_monitored(std::move(setup));
  INFO(run.transcript());
  REQUIRE(run.sensed.size() >= 2);
  CHECK(run.sensed[0].proposition == "OpenDoor4");
  CHECK(run.sensed[0].value);  // open when it was sensed: the world changed afterwards
  CHECK(run.sensed[0].truth);
  CHECK(run.printed("EnterD4 failed: Door4 is closed"));
  CHECK(run.printed("now known ClosedDoor4"));
  CHECK(run.printed("replan from CloseToDoor4 ⊓ ClosedDoor4: success probability 0.5"));
  CHECK(run.replans == 1);
  CHECK(ran(run, "EnterD8"));
  CHECK(run.outcome == Outcome::succeeded);
  CHECK(test::inside(*test::office_map().find_room("Room12"), run.truth, 300));
  CHECK(run.truth.y_mm < 5000);  // came in by Door8, at the room's south side
}

// The lab building: the Hall runs east to the Annex; the Lab opens on the
// Hall (LabFront, x 8000-8900) and on the Annex (LabBack, y 2500-3400). The
// robot starts in the Hall east of LabFront, facing west.
namespace {

test::RunSetup lab_setup() {
  test::RunSetup setup{&lab_map(), tino::generated::lab_loop::knowledge(), "COND_PLAN_FOR_Lab"};
  setup.scenario.doors = {{"LabFront", true}, {"LabBack", true}};
  setup.start = geometry::Pose{11500, 6000, std::numbers::pi};
  // Wall to wall across the Hall (5000-7000) between the robot and LabFront.
  setup.scenario.obstacles = {{{9800, 5000}, {10200, 7000}}};
  return setup;
}

}  // namespace

TEST_CASE("lab: the Hall blocked wall to wall before LabFront, the robot replans round it by the Annex and LabBack") {
  const auto run = test::run_monitored(lab_setup());
  INFO(run.transcript());
  CHECK(run.started.front() == "FollowHallToLabFront");
  CHECK(run.printed("FollowHallToLabFront failed: "));
  CHECK(run.printed("replan from Hall: success probability 0.5"));
  CHECK(ran(run, "FollowHallToAnnex"));
  CHECK(ran(run, "EnterLabBack"));
  check_sensing_matches_truth(run);
  CHECK(run.outcome == Outcome::succeeded);
  CHECK(test::inside(*lab_map().find_room("Lab"), run.truth, 300));
  CHECK(run.truth.x_mm > 10200);  // it came in from the east, by LabBack: it never got past the box
}

TEST_CASE("lab: the Hall and the Annex both blocked, no way is left, the robot stops and says why") {
  auto setup = lab_setup();
  // Across the Annex (x 12000-14000) between the Hall and LabBack.
  setup.scenario.obstacles.push_back({{12000, 4000}, {14000, 4400}});
  const auto run = test::run_monitored(std::move(setup));
  INFO(run.transcript());
  CHECK(run.printed("FollowHallToLabFront failed: "));
  CHECK(run.printed("FollowAnnexToLabBack failed: "));
  CHECK(run.outcome == Outcome::failed);
  CHECK(run.stop_reason.find("FollowAnnexToLabBack failed: ") == 0);
  // From where the robot is, as the simulator has it.
  const std::string place = lab_map().place_at({run.truth.x_mm, run.truth.y_mm});
  CHECK(run.stop_reason.find("no plan reaches Lab from " + place) != std::string::npos);
  CHECK(run.replans == 2);
  CHECK_FALSE(test::inside(*lab_map().find_room("Lab"), run.truth, 0));
}
