// Calibration in the loop (issue 11, section 2): the rendered office has the
// straight features of a building (skirting boards, cornices, door frames,
// floor tiles, ceiling panels), and through the simulator's own lens they are
// straight again by the plumb-line measure of equation (7.3), bent without it.
// The plumb line's recovery of k1 and the centre from these views is printed,
// not asserted: it does not yet reach issue 11's 5% and 3 px (docs/stereo.md).
// The head's height and tilt come back from the floor in one rendered pair.
#include <doctest/doctest.h>

#include <chrono>
#include <limits>
#include <stdexcept>
#include <numbers>

#include <fmt/format.h>

#include "geometry/geometry.hpp"
#include "sim_camera_support.hpp"
#include "stereo/head_pose.hpp"
#include "stereo/multires.hpp"
#include "stereo/plumb_line.hpp"

using namespace tino;

namespace {
using geometry::deg_to_rad;
using geometry::rad_to_deg;

// Views along the office's corridors (lit: the rooms are dark by default), at
// its doors and corners, so that lines cross every part of the image.
const std::vector<geometry::Pose> kViews = {
    {7000, 8000, deg_to_rad(10)},  {15000, 7600, deg_to_rad(160)},  {6400, 7200, deg_to_rad(-70)}, {12000, 8500, deg_to_rad(-60)},
    {9000, 7400, deg_to_rad(30)},  {14000, 8600, deg_to_rad(-150)}, {6000, 2000, deg_to_rad(60)},  {11000, 1400, deg_to_rad(170)},
    {8000, 600, deg_to_rad(20)},   {5600, 5000, deg_to_rad(-100)},
};

// Settings for 320x240 views of textured walls: the Canny thresholds keep the
// features' edges and drop most of the texture's; a line needs 100 edge pixels.
stereo::PlumbLineParams office_params() {
  stereo::PlumbLineParams params;
  params.canny_low = 100;
  params.canny_high = 250;
  params.min_line_votes = 100;
  params.max_lines_per_image = 15;
  params.point_stride = 1;
  return params;
}
}  // namespace

TEST_CASE("rendered office views: the building's lines are straight through the simulator's lens, bent without it") {
  sim::StereoHeadGeometry head;
  head.height = 240;
  head.door_frames = true;
  head.left_lens = {0.12, 166.0, 114.0, 320, 240};
  head.right_lens = {0.09, 154.0, 124.0, 320, 240};
  sim::StereoCamera camera(head);
  std::vector<cv::Mat> lefts, rights;
  for (const auto& pose : kViews) {
    sim::Simulation simulation = test::office_at(pose);
    auto frame = camera.render(simulation.world(), simulation.truth().pose, 0);
    lefts.push_back(frame.left);
    rights.push_back(frame.right);
  }
  const stereo::PlumbLineParams params = office_params();
  for (int eye = 0; eye < 2; ++eye) {
    const auto& views = eye == 0 ? lefts : rights;
    const auto& truth = eye == 0 ? head.left_lens : head.right_lens;
    std::vector<stereo::EdgeSet> edges;
    for (const auto& view : views) edges.push_back(stereo::extract_edges(view, params));
    int lines_ideal = 0, lines_true = 0;
    const double bent = stereo::distortion_measure(edges, stereo::LensParams::ideal(320, 240), params, &lines_ideal);
    const double straight = stereo::distortion_measure(edges, truth, params, &lines_true);
    MESSAGE(fmt::format("{} eye: plumb-line measure {:.3f} px^2 with no correction ({} lines), {:.3f} through the true "
                        "lens ({} lines)",
                        eye == 0 ? "left" : "right", bent, lines_ideal, straight, lines_true));
    CHECK(lines_true >= 5 * static_cast<int>(views.size()));
    CHECK(straight < 0.9 * bent);
#ifndef TINO_SANITIZED  // the search takes 3-14 s per eye in Release: too long at -O0 under ASan

    const auto t0 = std::chrono::steady_clock::now();
    const auto result = stereo::calibrate_plumb_line(views, params);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    MESSAGE(fmt::format("  plumb line: k1 {:.4f} (true {:.3f}, {:+.1f}%), centre ({:.1f}, {:.1f}) (true ({:.1f}, {:.1f}), "
                        "{:.1f} px off); {} lines, measure {:.3f} -> {:.3f}, {:.1f} s",
                        result.lens.k1, truth.k1, 100 * (result.lens.k1 / truth.k1 - 1), result.lens.ox, result.lens.oy,
                        truth.ox, truth.oy, std::hypot(result.lens.ox - truth.ox, result.lens.oy - truth.oy),
                        result.lines, result.distortion_raw, result.distortion_final, seconds));
    // What holds today: the distortion is found barrel and of the right size.
    CHECK(result.lens.k1 > 0.5 * truth.k1);
    CHECK(result.lens.k1 < 1.5 * truth.k1);
#endif
  }
}

TEST_CASE("the head's height and tilt come back from the floor of a rendered pair") {
  struct Case {
    double height_m, tilt_deg;
    geometry::Pose pose;
  };
  for (const Case& k : {Case{0.60, 0.0, {7000, 8000, 0}}, Case{0.55, 4.0, {7000, 8000, deg_to_rad(5)}},
                        Case{0.80, 8.0, {6000, 2000, deg_to_rad(90)}}}) {
    sim::StereoHeadGeometry head;
    head.height = 240;
    head.height_m = k.height_m;
    head.tilt_rad = deg_to_rad(k.tilt_deg);
    sim::StereoCamera camera(head);
    sim::Simulation simulation = test::office_at(k.pose);
    const auto frame = camera.render(simulation.world(), simulation.truth().pose, 0);
    // Ideal lenses: the images are already rectified, principal point in the middle.
    stereo::MultiresStereo stereo;
    const cv::Mat fused = stereo.compute(frame.left, frame.right).fused;
    const auto calibration = sim::true_calibration(head);
    const auto pose = stereo::estimate_head_pose_from_floor(fused, calibration.geometry, (head.height - 1) / 2.0);
    REQUIRE(pose);
    MESSAGE(fmt::format("head {:.2f} m, tilt {:.1f} deg: found {:.3f} m ({:+.1f}%), tilt {:.2f} deg, from {} floor pixels",
                        k.height_m, k.tilt_deg, pose->height_m, 100 * (pose->height_m / k.height_m - 1),
                        rad_to_deg(pose->tilt_rad), pose->floor_pixels));
    CHECK(std::abs(pose->height_m - k.height_m) <= 0.03 * k.height_m);
    CHECK(std::abs(rad_to_deg(pose->tilt_rad) - k.tilt_deg) <= 0.5);
  }
}

TEST_CASE("head pose from the floor: no floor gives no answer, a wrong map is refused") {
  stereo::StereoGeometry geometry;
  geometry.focal_px = 240;
  geometry.baseline_m = 0.09;
  const cv::Mat none(240, 320, CV_32F, cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
  CHECK_FALSE(stereo::estimate_head_pose_from_floor(none, geometry, 119.5));
  const cv::Mat wall(240, 320, CV_32F, cv::Scalar(5.0f));  // one distance everywhere: no slope
  CHECK_FALSE(stereo::estimate_head_pose_from_floor(wall, geometry, 119.5));
  CHECK_THROWS_AS(stereo::estimate_head_pose_from_floor(cv::Mat(240, 320, CV_8U, cv::Scalar(0)), geometry, 119.5),
                  std::invalid_argument);
}
