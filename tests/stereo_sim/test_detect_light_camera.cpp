// DetectLight by the camera: in every office room, lit and dark, against the
// simulator's truth; and a failing camera fails it with the reason instead
// of the photocell answering silently.
#include <doctest/doctest.h>

#include <numbers>

#include <fmt/format.h>

#include "geometry/geometry.hpp"
#include "stereo_lockstep.hpp"

using namespace tino;
using activity::Outcome;

TEST_CASE("DetectLight with a stereo head reads the camera in every office room, lit and dark") {
  int right = 0, total = 0;
  for (const auto& room : test::office().rooms) {
    for (const bool lit : {true, false}) {
      CAPTURE(room.name);
      CAPTURE(lit);
      sim::Scenario scenario;
      scenario.lights.push_back({room.name, lit});
      // Another room lit or dark the other way: light stays in its room.
      const std::string other = room.name == "Room10" ? "Room11" : "Room10";
      scenario.lights.push_back({other, !lit});
      const geometry::Pose centre{(room.min.x + room.max.x) / 2, (room.min.y + room.max.y) / 2, 0.3};
      sim::Simulation simulation = test::office_at(centre, scenario);
      const auto sensed = test::run(simulation, "DetectLight", room.name, test::camera_of(simulation));
      MESSAGE(fmt::format("{} {}: sensed {} in {:.1f} s{}", room.name, lit ? "lit" : "dark",
                          sensed.outcome == Outcome::succeeded ? (sensed.open ? "on" : "off") : "nothing",
                          geometry::cycles_to_seconds(sensed.cycles), sensed.why.empty() ? "" : " - " + sensed.why));
      CHECK(sensed.outcome == Outcome::succeeded);
      CHECK(sensed.open == simulation.world().light_on(room.name));
      CHECK(sensed.cycles < 20);  // two images: no revolution needed
      ++total;
      right += sensed.outcome == Outcome::succeeded && sensed.open == simulation.world().light_on(room.name) ? 1 : 0;
    }
  }
  MESSAGE(fmt::format("DetectLight by camera: {} of {} room worlds right", right, total));
  CHECK(total == 8);
}

TEST_CASE("DetectLight with a camera that stops fails with the camera's reason") {
  sim::Scenario scenario;
  scenario.lights.push_back({"Room12", true});
  sim::Simulation simulation = test::office_at({12500, 4500, 0}, scenario);
  auto stops = std::make_unique<stereo::CallbackFrameSource>([]() -> std::optional<stereo::StereoFrame> { return std::nullopt; },
                                                             "a camera without frames");
  const auto sensed = test::run(simulation, "DetectLight", "Room12", std::move(stops));
  CHECK(sensed.outcome == Outcome::failed);
  CHECK(sensed.why.find("a camera without frames") != std::string::npos);
}
