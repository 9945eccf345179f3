// The stereo head on its own thread (behaviors/perception_thread.hpp): the
// control cycle never waits on a frame, takes up only the newest line, and
// hears a camera's failure as a fault; and the LPS's range points: a line's
// points are kept only when the next line confirms them, thinned along the
// surface.
#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include <fmt/format.h>

#include "behaviors/lps.hpp"
#include "behaviors/perception_thread.hpp"
#include "robot/pioneer_adapter.hpp"
#include "sim_camera_support.hpp"
#include "stereo_lockstep.hpp"

using namespace tino;
using namespace std::chrono_literals;

namespace {

// A camera that takes `period` per frame, stops after `frames` frames with a reason.
std::unique_ptr<stereo::FrameSource> slow_camera(sim::Simulation& simulation, std::chrono::milliseconds period, int frames,
                                                 std::atomic<int>& delivered) {
  auto camera = std::make_shared<sim::StereoCamera>(sim::StereoHeadGeometry{});
  return std::make_unique<stereo::CallbackFrameSource>(
      [&simulation, camera, period, frames, &delivered]() -> std::optional<stereo::StereoFrame> {
        std::this_thread::sleep_for(period);
        if (delivered >= frames) return std::nullopt;
        ++delivered;
        return camera->render(simulation.world(), simulation.truth().pose, simulation.time_s());
      },
      "a slow camera");
}

}  // namespace

TEST_CASE("perception thread: the control cycle never waits on a frame, and a stopped camera becomes a fault") {
  sim::Simulation simulation = test::office_at({15000, 8000, std::numbers::pi});
  std::atomic<int> delivered = 0;
  behaviors::PerceptionThread head(slow_camera(simulation, 150ms, 3, delivered), sim::true_calibration({}));
  CHECK(head.scan_cycle() == 0);
  CHECK(head.fault().empty());
  // Cycles of 5 ms (a 20x simulator) until the first line (at most 10 s:
  // the sanitizers range slowly): none may block on the 150 ms frames.
  std::uint64_t first_line = 0;
  double slowest_us = 0;
  for (std::uint64_t cycle = 1; cycle <= 2000 && !first_line && head.fault().empty(); ++cycle) {
    const auto t0 = std::chrono::steady_clock::now();
    head.begin_cycle(cycle);
    slowest_us = std::max(slowest_us, std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    if (!first_line && head.scan_cycle()) first_line = cycle;
    std::this_thread::sleep_for(5ms);
  }
  MESSAGE(fmt::format("first line at cycle {}, slowest begin_cycle {:.0f} us, {} lines taken", first_line, slowest_us,
                      head.lines_taken()));
  CHECK(first_line > 1);              // the first frame takes 150 ms: cycles ran meanwhile
  CHECK(slowest_us < 20000);          // a lock held for a copy, never a frame's wait
  CHECK(head.lines_taken() <= 3);
  CHECK_FALSE(head.range_points().empty());
  // After three frames the camera gives none: the fault names it, and stays.
  for (int i = 0; i < 2000 && head.fault().empty(); ++i) {
    std::this_thread::sleep_for(5ms);
    head.begin_cycle(200 + i);
  }
  CHECK(head.fault() == "the camera (a slow camera) gave no more frames");
  CHECK(head.frames_ranged() == 3);
}

TEST_CASE("LPS range points: a line is kept where the next line confirms it, thinned to one point every 100 mm") {
  const map::Map& map = test::office();
  behaviors::Lps lps(map, robot::body_of(*pioneer::find_robot_params("pion1m")), {15000, 8000, std::numbers::pi});
  behaviors::RobotState state;
  state.cycle = 1;
  lps.update(state);
  // A wall 1 m ahead, one point every 4 mm over 0.8 m (what 200 columns give), and a lone phantom.
  std::vector<behaviors::Local> wall;
  for (int i = 0; i < 200; ++i) wall.push_back({1000, -400 + 4.0 * i});
  std::vector<behaviors::Local> first = wall;
  first.push_back({500, 0});
  lps.add_range_points(first);
  CHECK(lps.obstacle_points().empty());  // nothing confirms the first line
  state.cycle = 2;
  lps.update(state);
  lps.add_range_points(wall);
  std::size_t kept = 0;
  for (const auto& point : lps.obstacle_points()) {
    CHECK(point.source == behaviors::PointSource::stereo);
    CHECK(lps.distance_to(point.where) > 900);  // the phantom was not confirmed
    ++kept;
  }
  CHECK(kept >= 7);
  CHECK(kept <= 9);  // 0.8 m at one point every 100 mm
  CHECK(lps.clearance(-0.5, 0.5) == doctest::Approx(1000).epsilon(0.01));
  // A line taken long after the previous one confirms nothing.
  state.cycle = 10;
  lps.update(state);
  const std::size_t before = lps.obstacle_points().size();
  lps.add_range_points(std::vector<behaviors::Local>{{700, 0}, {700, 4}, {700, 8}, {700, 12}, {700, 16}, {700, 20}});
  CHECK(lps.obstacle_points().size() == before);
}
