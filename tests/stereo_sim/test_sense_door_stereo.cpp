// SenseDoorStereo on the simulator in lock-step, its camera rendered by
// tino-sim's stereo head: every office door, open and closed, sensed from
// its corridor, against the simulator's truth; and the failures a robot must
// hear about (no head, a camera that stops, images of the wrong size).
#include <doctest/doctest.h>

#include <numbers>

#include <fmt/format.h>

#include "geometry/geometry.hpp"
#include "behaviors/artifacts.hpp"
#include "stereo_lockstep.hpp"

using namespace tino;
using activity::Outcome;
using test::run;
using test::camera_of;
using test::Sensed;

namespace {

using tino::geometry::deg_to_rad;

// Where FollowCorridor leaves a robot for `door`: on its corridor's centre
// line, facing along the corridor (the door to one side).
geometry::Pose approach(const map::Door& door) {
  const map::Map& map = test::office();
  const map::Corridor& corridor = behaviors::corridor_named(map, door.joins[0]);
  const map::Point at = behaviors::door_approach(map, corridor, door);
  const auto& l = corridor.centre_line;
  return {at.x, at.y, std::atan2(l.b.y - l.a.y, l.b.x - l.a.x)};
}

}  // namespace

TEST_CASE("SenseDoorStereo senses every office door, open and closed, from its corridor, as the simulator has it") {
  int right = 0, total = 0;
  for (const auto& door : test::office().doors) {
    for (const bool open : {true, false}) {
      CAPTURE(door.name);
      CAPTURE(open);
      sim::Scenario scenario;
      scenario.doors.push_back({door.name, open});
      sim::Simulation simulation = test::office_at(approach(door), scenario);
      const Sensed sensed = run(simulation, "SenseDoorStereo", door.name, camera_of(simulation));
      MESSAGE(fmt::format("{} {}: sensed {} in {:.1f} s{}", door.name, open ? "open" : "closed",
                          sensed.outcome == Outcome::succeeded ? (sensed.open ? "open" : "closed") : "nothing",
                          geometry::cycles_to_seconds(sensed.cycles), sensed.why.empty() ? "" : " - " + sensed.why));
      CHECK(sensed.outcome == Outcome::succeeded);
      CHECK(sensed.open == simulation.world().door_open(door.name));
      ++total;
      right += sensed.outcome == Outcome::succeeded && sensed.open == simulation.world().door_open(door.name) ? 1 : 0;
    }
  }
  MESSAGE(fmt::format("SenseDoorStereo: {} of {} door worlds right", right, total));
  CHECK(total == 10);
}

TEST_CASE("SenseDoorStereo through distorted lenses and from a slant still reads Door4") {
  sim::StereoHeadGeometry head;
  head.left_lens = {0.10, 159.5, 59.5, 320, 120};
  head.right_lens = {0.08, 159.5, 59.5, 320, 120};
  for (const bool open : {true, false}) {
    CAPTURE(open);
    sim::Scenario scenario;
    scenario.doors.push_back({"Door4", open});
    // 1.4 m east of the gap's middle in Corridor1: the door seen at about 35 degrees.
    sim::Simulation simulation = test::office_at({13450, 8000, deg_to_rad(180)}, scenario);
    const Sensed sensed = run(simulation, "SenseDoorStereo", "Door4", camera_of(simulation, head), head);
    CHECK(sensed.outcome == Outcome::succeeded);
    CHECK(sensed.open == open);
  }
}

TEST_CASE("SenseDoorStereo fails with the reason: no stereo head, a camera that stops, images of the wrong size, too far") {
  sim::Simulation simulation = test::office_at(approach(*test::office().find_door("Door4")));
  {
    const Sensed sensed = run(simulation, "SenseDoorStereo", "Door4", nullptr);
    CHECK(sensed.outcome == Outcome::failed);
    CHECK(sensed.why.find("no stereo head") != std::string::npos);
  }
  {
    int frames = 0;
    auto camera = std::make_shared<sim::StereoCamera>(sim::StereoHeadGeometry{});
    auto stops = std::make_unique<stereo::CallbackFrameSource>(
        [&, camera]() -> std::optional<stereo::StereoFrame> {
          if (++frames > 3) return std::nullopt;
          return camera->render(simulation.world(), simulation.truth().pose, simulation.time_s());
        },
        "a camera that stops");
    const Sensed sensed = run(simulation, "SenseDoorStereo", "Door4", std::move(stops));
    CHECK(sensed.outcome == Outcome::failed);
    CHECK(sensed.why.find("a camera that stops") != std::string::npos);
  }
  {
    sim::StereoHeadGeometry big;
    big.height = 240;
    auto wrong_size = camera_of(simulation, big);  // the calibration says 320x120
    const Sensed sensed = run(simulation, "SenseDoorStereo", "Door4", std::move(wrong_size));
    CHECK(sensed.outcome == Outcome::failed);
    CHECK(sensed.why.find("320x240") != std::string::npos);
    CHECK(sensed.why.find("the calibration is for 320x120") != std::string::npos);
  }
  {
    sim::Simulation far = test::office_at({7000, 8000, 0});  // Corridor1's west end, 5.5 m from Door4
    const Sensed sensed = run(far, "SenseDoorStereo", "Door4", camera_of(far));
    CHECK(sensed.outcome == Outcome::failed);
    CHECK(sensed.why.find("too far") != std::string::npos);
  }
}
