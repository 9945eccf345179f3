// Range lines in the LPS: a smooth panel standing at a slant in Corridor1,
// which the sonars do not see (a mirror to them beyond the specular
// incidence, sim/world.hpp), is avoided by the fuzzy avoidance with the
// stereo head on and run into without it, judged by the simulator's truth.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "activity/activity.hpp"
#include "geometry/geometry.hpp"
#include "robot/pioneer_adapter.hpp"
#include "stereo_lockstep.hpp"

using namespace tino;
using activity::Outcome;

namespace {

using geometry::deg_to_rad;

// West of RobotHome, across Corridor1's centre line at 20 degrees to it: the
// robot, following the corridor west towards Door4, meets its face at 70
// degrees from the normal, beyond the sonars' specular limit (55 degrees).
const sim::Panel kSlantedPanel{{{14300, 8050}, {14300 - 1000 * std::cos(deg_to_rad(20)), 8050 - 1000 * std::sin(deg_to_rad(20))}}};
constexpr geometry::Pose kStart{15600, 8000, std::numbers::pi};

struct Run {
  Outcome outcome = Outcome::stopped;  // FollowCorridor's
  std::string why;                // the behavior's reason, when it failed
  bool stalled = false;           // the simulator refused a step into a wall or the panel
  double closest_mm = 0;          // the robot's edge to the panel, simulator's truth
  std::size_t stereo_points = 0;  // stereo points in the LPS at the closest approach
  std::size_t sonar_points_near_panel = 0;  // sonar echoes the LPS ever kept within 100 mm of the panel
  geometry::Pose end;
};

const activity::Action kFollowToDoor4{"FollowC1ToD4", {"FollowCorridor", {"Corridor1", "Door4"}}, 1};
activity::Activity follow_to_door4() { co_await activity::start(kFollowToDoor4); }

Run follow_past_panel(bool camera) {
  sim::Scenario scenario;
  scenario.panels = {kSlantedPanel};
  sim::Simulation simulation = test::office_at(kStart, scenario);
  test::LockStep lockstep(simulation);
  Run run;
  executor::ExecutorHooks hooks;
  hooks.ended = [&](const activity::TraceEntry&, const std::string& why) {
    if (!why.empty()) run.why = why;
  };
  robot::Controller controller(test::office(), robot::body_of(simulation.params()), kStart, hooks);
  std::optional<behaviors::StereoPerception> perception;
  if (camera) {
    perception.emplace(test::camera_of(simulation), sim::true_calibration({}));
    controller.attach_stereo(&*perception);
  }
  controller.start(follow_to_door4());
  const double radius = simulation.params().radius_mm;
  run.closest_mm = std::numeric_limits<double>::infinity();
  for (int cycle = 0; cycle < 600 && controller.running(); ++cycle) {
    const auto& state = lockstep.advance();
    if (perception) perception->update(state.cycle);
    lockstep.command(controller.cycle(state));
    const auto& truth = simulation.truth().pose;
    const double edge = sim::distance_to_segment({truth.x_mm, truth.y_mm}, kSlantedPanel.surface) - radius;
    std::size_t stereo = 0;
    for (const auto& point : controller.lps().obstacle_points()) {
      if (point.source == behaviors::PointSource::stereo) ++stereo;
      else if (sim::distance_to_segment(point.where, kSlantedPanel.surface) < 100) ++run.sonar_points_near_panel;
    }
    if (edge < run.closest_mm) {
      run.closest_mm = edge;
      run.stereo_points = stereo;
    }
  }
  lockstep.command({});
  REQUIRE(controller.executor().trace().size() == 1);
  run.outcome = controller.executor().trace().front().outcome;  // FollowCorridor's
  run.end = simulation.truth().pose;
  for (const auto& sample : simulation.recorder().samples()) run.stalled = run.stalled || sample.stall;
  MESSAGE(fmt::format("camera {}: {}{}; closest {:.0f} mm from the panel, {}stalled; ends at ({:.0f}, {:.0f}); "
                      "{} stereo points in the LPS there, {} sonar echo-cycles near the panel",
                      camera ? "on" : "off", to_string(run.outcome), run.why.empty() ? "" : " - " + run.why,
                      run.closest_mm, run.stalled ? "" : "not ", run.end.x_mm, run.end.y_mm, run.stereo_points,
                      run.sonar_points_near_panel));
  return run;
}

}  // namespace

TEST_CASE("stereo in the LPS: the robot avoids a slanted panel the sonars miss, and runs into it without the camera") {
  const Run with_camera = follow_past_panel(true);
  const Run without = follow_past_panel(false);
  // Without the camera the sonars never saw the panel, up to and after the collision.
  CHECK(without.sonar_points_near_panel == 0);
  CHECK(without.stalled);
  CHECK(without.closest_mm < 10);
  CHECK(without.outcome == Outcome::failed);
  CHECK(without.why.find("stalled") != std::string::npos);
  // With it, FollowCorridor goes round the panel's end and reaches Door4's approach.
  CHECK(with_camera.outcome == Outcome::succeeded);
  CHECK_FALSE(with_camera.stalled);
  CHECK(with_camera.closest_mm > 50);
  CHECK(with_camera.stereo_points > 0);
  CHECK(with_camera.end.x_mm < kSlantedPanel.surface.b.x);
}
