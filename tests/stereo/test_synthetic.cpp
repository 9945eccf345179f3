// Rendered stereo pairs with known depth (issue 5, section 4): range error at
// 1.5 m after calibration (Fig. 7.6), external calibration, the door-open
// routine on rendered doorways and the corridor routine on a rendered panorama.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "stereo/external_calibration.hpp"
#include "stereo/plumb_line.hpp"
#include "stereo/range_sensor.hpp"
#include "stereo/sensing.hpp"
#include "stereo/synthetic_scene.hpp"

using namespace tino::stereo;

namespace {

// A cheap head like the thesis's: noticeably barrel-distorted, the two lenses
// different. Its optical centres are in the middle of the images: on these
// symmetric charts the plumb-line measure hardly constrains (Ox, Oy) (the
// chessboard test exercises the centre), so here only k1 is calibrated.
SyntheticCamera distorted_head() {
  SyntheticCamera cam;
  cam.left_lens = {0.10, 159.5, 59.5, 320, 120};
  cam.right_lens = {0.08, 159.5, 59.5, 320, 120};
  return cam;
}

StereoCalibration calibration_for(const SyntheticCamera& cam, LensParams left, LensParams right) {
  StereoCalibration c;
  c.image_width = cam.width;
  c.image_height = cam.height;
  c.left = left;
  c.right = right;
  c.geometry.focal_px = cam.focal_px;
  c.geometry.baseline_m = cam.baseline_m;
  c.geometry.centre_x = cam.cx();  // rectification moves the optical centre there
  return c;
}

// Relative depth errors |Z - Z_true| / Z_true of the valid samples.
std::vector<double> depth_errors(const RangeLine& line, const SyntheticScene& scene, const SyntheticCamera& cam) {
  std::vector<double> errors;
  for (const auto& s : line.samples) {
    if (!s.valid) continue;
    // The pinhole column this bearing corresponds to in the ideal camera.
    const double column = cam.cx() - std::tan(s.angle) * cam.focal_px;
    const auto truth = true_depth(scene, cam, {}, column);
    if (!truth) continue;
    errors.push_back(std::abs(s.x - *truth) / *truth);
  }
  return errors;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 1e9;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * (v.size() - 1))];
}

PlumbLineParams chart_params() {
  PlumbLineParams p;  // 320x120 charts: fewer, shorter lines than the 640x480 boards
  p.edge_scale = 0.5;
  p.min_line_votes = 120;
  p.max_lines_per_image = 30;
  p.canny_low = 60;
  p.canny_high = 150;
  p.centre_range = 0.0;  // k1 only, see distorted_head()
  return p;
}

}  // namespace

TEST_CASE("range error at 1.5 m on a rendered distorted head, before and after plumb-line calibration") {
  const SyntheticCamera cam = distorted_head();
  // Internal calibration from rendered line drawings (two orientations per
  // camera), taken at 4x the range frame's resolution as a calibration shot.
  SyntheticCamera shot = cam;
  shot.width *= 4;
  shot.height *= 4;
  shot.focal_px *= 4;
  auto calibrate = [&](const LensParams& lens) {
    return calibrate_plumb_line({render_line_chart(shot, lens, 50.0, 0.0), render_line_chart(shot, lens, 61.0, 0.5)},
                                chart_params());
  };
  const auto left = calibrate(cam.left_lens), right = calibrate(cam.right_lens);
  MESSAGE(fmt::format("plumb line on rendered charts: left k1 {:.4f} ({:.1f}, {:.1f}) true {:.4f} ({:.1f}, {:.1f}); "
                      "right k1 {:.4f} ({:.1f}, {:.1f}) true {:.4f} ({:.1f}, {:.1f})",
                      left.lens.k1, left.lens.ox, left.lens.oy, cam.left_lens.k1, cam.left_lens.ox, cam.left_lens.oy,
                      right.lens.k1, right.lens.ox, right.lens.oy, cam.right_lens.k1, cam.right_lens.ox,
                      cam.right_lens.oy));

  SyntheticScene wall;
  wall.walls.push_back({{1.5, 3.0}, {1.5, -3.0}, 5, 1.0});  // a flat surface 1.5 m ahead, like the door of Fig. 7.6
  const StereoFrame frame = render_stereo(wall, cam, {});

  StereoRangeSensor raw(calibration_for(cam, LensParams::ideal(cam.width, cam.height),
                                              LensParams::ideal(cam.width, cam.height)));
  // External calibration (section 7.3.3): Delta_Ty and psi from the uniformity
  // of the disparity map, Delta_Tx from a far object.
  StereoCalibration calib = calibration_for(cam, left.lens, right.lens);
  const auto [l_rect, r_rect] = StereoRangeSensor(calib).rectify(frame);
  const AlignmentResult align = estimate_alignment(l_rect, r_rect);
  calib.right_alignment = align.alignment;
  SyntheticScene far;
  far.texture_cell_m = 0.3;  // the far end of a long corridor, 30 m away (0.7 px)
  far.walls.push_back({{30.0, 30.0}, {30.0, -30.0}, 9, 1.0});
  const auto [l_far, r_far] = StereoRangeSensor(calib).rectify(render_stereo(far, cam, {}));
  const auto offset = estimate_disparity_offset(l_far, r_far, {100, 40, 120, 40}, 9, 30.0,
                                                cam.baseline_m * cam.focal_px);
  REQUIRE(offset.has_value());
  calib.geometry.disparity_offset = *offset;
  MESSAGE(fmt::format("external: delta_Ty {:.2f} px, psi {:.4f} rad (valid share {:.2f} -> {:.2f}), "
                      "delta_Tx {:.2f} px",
                      align.alignment.delta_ty, align.alignment.psi, align.valid_fraction_raw,
                      align.valid_fraction, *offset));
  // Section 7.4: the plumb-line k1 are refined on the range line of a straight surface.
  const StraightSurfaceResult refined = refine_from_straight_surface(frame, calib);
  MESSAGE(fmt::format("straight-surface refinement: k1 x {:.3f} (left {:.4f}, right {:.4f}), "
                      "median point-to-line distance {:.1f} mm -> {:.1f} mm",
                      refined.k1_scale, calib.left.k1, calib.right.k1, 1000 * refined.residual_before_m,
                      1000 * refined.residual_after_m));
  StereoRangeSensor calibrated(calib);
  const auto e_raw = depth_errors(raw.process(frame).range, wall, cam);
  const auto e_cal = depth_errors(calibrated.process(frame).range, wall, cam);
  MESSAGE(fmt::format("wall at 1.5 m: uncalibrated {} readings, median error {:.1f}%, 95th pct {:.1f}%, max {:.1f}%",
                      e_raw.size(), 100 * percentile(e_raw, 0.5), 100 * percentile(e_raw, 0.95),
                      100 * percentile(e_raw, 1.0)));
  MESSAGE(fmt::format("wall at 1.5 m: calibrated   {} readings, median error {:.1f}%, 95th pct {:.1f}%, max {:.1f}%",
                      e_cal.size(), 100 * percentile(e_cal, 0.5), 100 * percentile(e_cal, 0.95),
                      100 * percentile(e_cal, 1.0)));
  REQUIRE(e_cal.size() > 150);
  CHECK(percentile(e_cal, 0.5) < 0.05);
  CHECK(percentile(e_cal, 0.9) < 0.05);
  CHECK(percentile(e_raw, 0.95) > percentile(e_cal, 0.95));
}

namespace {
StereoCalibration ideal_head(const SyntheticCamera& cam) {
  return calibration_for(cam, LensParams::ideal(cam.width, cam.height), LensParams::ideal(cam.width, cam.height));
}
}  // namespace

TEST_CASE("door-open routine on rendered doorways: open, closed, and unknown when the data are poor") {
  SyntheticCamera cam;  // an ideal head: this test is about the interpretation
  StereoRangeSensor sensor(ideal_head(cam));
  struct Case {
    double distance, width, centre;
    bool open;
  };
  int correct = 0, total = 0;
  for (const Case c : {Case{1.6, 0.9, 0.0, true}, Case{1.6, 0.9, 0.0, false}, Case{2.2, 0.8, 0.3, true},
                       Case{2.2, 0.8, 0.3, false}, Case{1.4, 1.0, -0.25, true}, Case{1.4, 1.0, -0.25, false}}) {
    const SyntheticScene scene = doorway_scene(c.distance, c.width, c.centre, c.open);
    const RangeLine range = sensor.process(render_stereo(scene, cam, {})).range;
    const DoorwayGeometry door{{c.distance, c.centre + c.width / 2}, {c.distance, c.centre - c.width / 2}};
    const DoorReport r = sense_door_open(range, door);
    MESSAGE(fmt::format("doorway at {:.1f} m, {:.1f} m wide, {} : {} (confidence {:.2f}; {} columns, beyond {}, "
                        "on line {}, in front {}, invalid {})",
                        c.distance, c.width, c.open ? "open  " : "closed",
                        r.state == DoorState::open ? "open" : r.state == DoorState::closed ? "closed" : "unknown",
                        r.confidence, r.columns_in_doorway, r.beyond, r.on_line, r.in_front, r.invalid));
    ++total;
    correct += r.state == (c.open ? DoorState::open : DoorState::closed);
    CHECK(r.state == (c.open ? DoorState::open : DoorState::closed));
    CHECK(r.confidence > 0.5);
  }
  // Seen obliquely (the robot turned 0.3 rad away): the expected doorway is given in the robot frame.
  for (const bool open : {true, false}) {
    const double yaw = 0.3;
    const SyntheticScene scene = doorway_scene(1.8, 0.9, 0.4, open);
    const RangeLine range = sensor.process(render_stereo(scene, cam, {0, 0, yaw})).range;
    auto to_robot = [&](cv::Point2d w) {
      return cv::Point2d{std::cos(yaw) * w.x + std::sin(yaw) * w.y, -std::sin(yaw) * w.x + std::cos(yaw) * w.y};
    };
    const DoorwayGeometry door{to_robot({1.8, 0.85}), to_robot({1.8, -0.05})};
    const DoorReport r = sense_door_open(range, door);
    MESSAGE(fmt::format("oblique doorway (robot turned 0.3 rad), {}: {} (confidence {:.2f}; beyond {}, on line {}, "
                        "in front {}, invalid {})",
                        open ? "open  " : "closed",
                        r.state == DoorState::open ? "open" : r.state == DoorState::closed ? "closed" : "unknown",
                        r.confidence, r.beyond, r.on_line, r.in_front, r.invalid));
    ++total;
    correct += r.state == (open ? DoorState::open : DoorState::closed);
    CHECK(r.state == (open ? DoorState::open : DoorState::closed));
  }
  MESSAGE(fmt::format("door-open: {}/{} rendered doorways right", correct, total));

  // A doorway outside the field of view, and a frame with no texture: "unknown", never a guess.
  const SyntheticScene scene = doorway_scene(1.6, 0.9, 0.0, true);
  const RangeLine range = sensor.process(render_stereo(scene, cam, {})).range;
  CHECK(sense_door_open(range, {{-1.0, 3.0}, {-1.0, 2.0}}).state == DoorState::unknown);
  const cv::Mat flat(cam.height, cam.width, CV_8U, cv::Scalar(128));  // lens cap / featureless wall
  const RangeLine none = sensor.process({flat, flat.clone(), 0.0}).range;
  const DoorReport r = sense_door_open(none, {{1.6, 0.45}, {1.6, -0.45}});
  MESSAGE(fmt::format("featureless frame: {} valid readings, state {}", none.valid_count(),
                      r.state == DoorState::unknown ? "unknown" : "decided"));
  CHECK(none.valid_count() == 0);
  CHECK(r.state == DoorState::unknown);
}

TEST_CASE("corridor width and orientation from a rendered range panorama") {
  SyntheticCamera cam;
  StereoRangeSensor base(ideal_head(cam));
  for (const double orientation : {0.0, 0.35}) {
    const double width = 1.8;
    const SyntheticScene scene = corridor_scene(width, orientation, 0.2);
    std::vector<RangeLine> pan;
    for (const double pan_angle : {-1.2, -0.6, 0.0, 0.6, 1.2, CV_PI - 1.2, CV_PI - 0.6, CV_PI, CV_PI + 0.6, CV_PI + 1.2}) {
      StereoCalibration c = ideal_head(cam);
      c.geometry.mount_pan = pan_angle;
      const RangeLine line = StereoRangeSensor(c).process(render_stereo(scene, cam, {0, 0, pan_angle})).range;
      pan.push_back(line);
    }
    const auto points = panorama_points(pan);
    const auto est = sense_corridor(points);
    REQUIRE(est.has_value());
    MESSAGE(fmt::format("corridor {:.2f} m wide at {:.3f} rad: measured {:.3f} m at {:.3f} rad from {} points "
                        "(walls at {:+.2f} / {:+.2f} m, votes {} / {})",
                        width, orientation, est->width_m, est->orientation_rad, points.size(), est->left_wall_m,
                        est->right_wall_m, est->left_votes, est->right_votes));
    CHECK(est->width_m == doctest::Approx(width).epsilon(0.05));
    CHECK(std::abs(est->orientation_rad - orientation) < 0.03);
  }
}

TEST_CASE("light-on routine: brightness threshold over the image") {
  SyntheticCamera cam;
  const SyntheticScene scene = doorway_scene(2.0, 0.9, 0.0, false);
  SyntheticCamera dark = cam;
  dark.brightness = 0.25;
  const auto lit = sense_light_on(render_view(scene, cam, {}, {}, 1));
  const auto off = sense_light_on(render_view(scene, dark, {}, {}, 1));
  cv::Mat with_lamp = render_view(scene, dark, {}, {}, 1);
  cv::circle(with_lamp, {60, 30}, 12, cv::Scalar(255), cv::FILLED);  // a lamp in a dim room
  const auto lamp = sense_light_on(with_lamp);
  MESSAGE(fmt::format("light: lit mean {:.0f} -> {}, dark mean {:.0f} -> {}, dark with lamp ({:.1f}% bright) -> {}",
                      lit.mean_brightness, static_cast<int>(lit.state), off.mean_brightness,
                      static_cast<int>(off.state), 100 * lamp.bright_fraction, static_cast<int>(lamp.state)));
  CHECK(lit.state == SensedState::open_or_on);
  CHECK(off.state == SensedState::closed_or_off);
  CHECK(lamp.state == SensedState::open_or_on);
  SyntheticCamera dusk = cam;
  dusk.brightness = 0.6;
  CHECK(sense_light_on(render_view(scene, dusk, {}, {}, 1)).state == SensedState::unknown);
  CHECK_THROWS_AS(sense_light_on(cv::Mat()), std::invalid_argument);
}
