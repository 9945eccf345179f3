// The simulated stereo head against the simulator's truth: the pipeline's
// range line from rendered office views equals the world's distances; the
// images see doors, lights and the lens; rendering is fast enough.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <numbers>

#include <fmt/format.h>
#include <opencv2/core.hpp>

#include "geometry/geometry.hpp"
#include "sim_camera_support.hpp"
#include "stereo/range_sensor.hpp"

using namespace tino;

namespace {

using tino::geometry::deg_to_rad;

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

struct RangeStats {
  std::size_t valid = 0, columns = 0, within5 = 0;
  double median_error = 0;
};

RangeStats range_against_truth(sim::Simulation& simulation, const sim::StereoHeadGeometry& head) {
  sim::StereoCamera camera(head);
  stereo::StereoRangeSensor sensor(sim::true_calibration(head));
  const auto& pose = simulation.truth().pose;
  const auto reading = sensor.process(camera.render(simulation.world(), pose, simulation.time_s()));
  RangeStats stats;
  std::vector<double> errors;
  stats.columns = reading.range.samples.size();
  for (const auto& s : reading.range.samples) {
    if (!s.valid) continue;
    const auto truth = test::truth_of(s, simulation.world(), pose, head);
    if (!truth) continue;
    ++stats.valid;
    const double error = std::abs(truth->measured_mm - truth->true_mm) / truth->true_mm;
    errors.push_back(error);
    stats.within5 += error <= 0.05 ? 1 : 0;
  }
  if (!errors.empty()) {
    std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
    stats.median_error = errors[errors.size() / 2];
  }
  return stats;
}

}  // namespace

TEST_CASE("rendered office views range like the world: corridor, room, slanted wall, with lens distortion") {
  struct View {
    const char* what;
    geometry::Pose pose;
    double k1;
  };
  for (const View& v : {View{"Corridor1 toward its west end", {9000, 8000, deg_to_rad(180)}, 0.0},
                        View{"Corridor1 at Door4, facing it", {12450, 8000, -deg_to_rad(90)}, 0.0},
                        View{"Room12 facing its east wall at a slant", {12000, 4500, deg_to_rad(20)}, 0.0},
                        View{"Corridor5 northward, lenses k1 0.10", {6000, 3000, deg_to_rad(90)}, 0.10},
                        View{"Room13, lenses k1 0.08", {2500, 4500, deg_to_rad(160)}, 0.08}}) {
    CAPTURE(v.what);
    sim::Simulation simulation = test::office_at(v.pose);
    sim::StereoHeadGeometry head;
    if (v.k1 != 0) head.left_lens = head.right_lens = {v.k1, 159.5, 59.5, 320, 120};
    const RangeStats stats = range_against_truth(simulation, head);
    MESSAGE(fmt::format("{}: {} of {} columns ranged, {} within 5% of the truth, median error {:.2f}%", v.what, stats.valid,
                        stats.columns, stats.within5, 100 * stats.median_error));
    CHECK(stats.valid >= stats.columns / 2);
    CHECK(static_cast<double>(stats.within5) >= 0.8 * static_cast<double>(stats.valid));
    CHECK(stats.median_error < 0.03);
  }
}

TEST_CASE("a closed door is a surface in the gap, an open one shows the room, and a lit room is brighter") {
  const geometry::Pose at_door4{12450, 8000, -deg_to_rad(90)};  // in Corridor1, 1 m from Door4's gap
  sim::StereoHeadGeometry head;
  stereo::StereoRangeSensor sensor(sim::true_calibration(head));
  auto middle_range = [&](sim::Simulation& s) {
    sim::StereoCamera camera(head);
    const auto reading = sensor.process(camera.render(s.world(), s.truth().pose, 0));
    std::vector<double> d;
    for (const auto& sample : reading.range.samples)
      if (sample.valid && std::abs(sample.angle) < deg_to_rad(10)) d.push_back(sample.distance);
    REQUIRE(d.size() > 10);
    std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
    return d[d.size() / 2];
  };
  sim::Scenario closed;
  closed.doors.push_back({"Door4", false});
  sim::Simulation open_world = test::office_at(at_door4), closed_world = test::office_at(at_door4, closed);
  const double open_m = middle_range(open_world), closed_m = middle_range(closed_world);
  MESSAGE(fmt::format("straight ahead through Door4: open {:.2f} m, closed {:.2f} m", open_m, closed_m));
  CHECK(closed_m == doctest::Approx(1.0).epsilon(0.05));  // the gap is 1000 mm from the robot's centre
  CHECK(open_m > 3.5);                                    // Room12's far wall, 5 m away

  const geometry::Pose in_room12{12500, 4500, 0};
  sim::Scenario lit;
  lit.lights.push_back({"Room12", true});
  sim::Simulation dark_room = test::office_at(in_room12), lit_room = test::office_at(in_room12, lit);
  sim::StereoCamera camera(head);
  const double dark = cv::mean(camera.render(dark_room.world(), dark_room.truth().pose, 0).left)[0];
  const double bright = cv::mean(camera.render(lit_room.world(), lit_room.truth().pose, 0).left)[0];
  MESSAGE(fmt::format("Room12's mean grey: dark {:.0f}, lit {:.0f}", dark, bright));
  CHECK(bright >= 110);  // what the light routine calls on
  CHECK(dark <= 60);     // and off
}

TEST_CASE("the head's geometry is checked: bad sizes, focal lengths, heights and tilts are refused with the reason") {
  auto refused = [](auto change) {
    sim::StereoHeadGeometry head;
    change(head);
    try {
      sim::StereoCamera camera(head);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(refused([](auto& h) { h.width = 322; }).find("multiple of 4") != std::string::npos);
  CHECK(refused([](auto& h) { h.height = 4000; }).find("camera size") != std::string::npos);
  CHECK(refused([](auto& h) { h.focal_px = 0; }).find("focal") != std::string::npos);
  CHECK(refused([](auto& h) { h.height_m = 3; }).find("camera height") != std::string::npos);
  CHECK(refused([](auto& h) { h.tilt_rad = 1; }).find("tilt") != std::string::npos);
  CHECK(refused([](auto&) {}).empty());
}

TEST_CASE("a tilted 320x240 head still ranges the walls in its middle rows") {
  sim::StereoHeadGeometry head;
  head.height = 240;
  head.tilt_rad = deg_to_rad(5);
  sim::Simulation simulation = test::office_at({9000, 8000, deg_to_rad(180)});
  const RangeStats stats = range_against_truth(simulation, head);
  MESSAGE(fmt::format("320x240 tilted 5 deg: {} of {} ranged, {} within 5%, median {:.2f}%", stats.valid, stats.columns,
                      stats.within5, 100 * stats.median_error));
  CHECK(stats.valid >= stats.columns / 2);
  CHECK(stats.median_error < 0.05);
}

TEST_CASE("speed: the simulator with the camera on runs at least 10x real time") {
  sim::Simulation simulation = test::office_at({15000, 8000, deg_to_rad(180)});
  sim::StereoCamera camera({});
  simulation.command({static_cast<std::uint8_t>(pioneer::Command::vel), 200, {}});
  simulation.command({static_cast<std::uint8_t>(pioneer::Command::rvel), 5, {}});
  const int cycles = 200;  // 20 s of robot time
  std::uint64_t checksum = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = thread_cpu_s();
  const std::clock_t process0 = std::clock();  // all threads: OpenCV's pool too
  for (int i = 0; i < cycles; ++i) {
    simulation.advance_cycle();
    (void)simulation.sip();
    checksum += camera.render(simulation.world(), simulation.truth().pose, simulation.time_s()).left.at<std::uint8_t>(60, 160);
  }
  const double cpu_s = thread_cpu_s() - cpu0;
  const double process_s = static_cast<double>(std::clock() - process0) / CLOCKS_PER_SEC;
  const double real_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // The thread's CPU time is what the simulator needs; the wall clock also
  // counts the other programs this shared machine runs.
  const double factor = cycles * geometry::kCycleS / cpu_s;
  MESSAGE(fmt::format("{} cycles with a 320x120 pair each: {:.2f} ms CPU per cycle on this thread, {:.2f} ms in all "
                      "threads, {:.2f} ms wall; {:.0f}x real time by the thread's CPU, {:.0f}x by the process's, "
                      "{:.0f}x by the wall clock (checksum {})",
                      cycles, 1000 * cpu_s / cycles, 1000 * process_s / cycles, 1000 * real_s / cycles, factor,
                      cycles * geometry::kCycleS / process_s, cycles * geometry::kCycleS / real_s, checksum));
#if defined(NDEBUG) && !defined(TINO_SANITIZED)
  CHECK(factor >= 10);
  CHECK(cycles * geometry::kCycleS / process_s >= 10);
#endif
}
