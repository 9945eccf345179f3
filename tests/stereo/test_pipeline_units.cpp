#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include "stereo/calibration_file.hpp"
#include "stereo/frame_source.hpp"
#include "stereo/multires.hpp"
#include "stereo/range_sensor.hpp"
#include "stereo/synthetic_scene.hpp"
#include "stereo/triangulation.hpp"

using namespace tino::stereo;

// Shared by the three stereo test executables: small, fast checks of the plumbing.

TEST_CASE("triangulation keeps invalid disparities invalid and ranges valid ones") {
  StereoGeometry g;
  g.focal_px = 240;
  g.baseline_m = 0.09;
  g.centre_x = 159.5;
  DisparityLine line;
  line.image_width = 320;
  line.disparity.assign(320, kInvalid);
  line.disparity[160] = 14.4f;  // 1.5 m
  line.disparity[10] = 0.1f;    // beyond min_disparity: too far to tell
  const RangeLine r = triangulate(line, g);
  REQUIRE(r.samples.size() == 320);
  CHECK(r.valid_count() == 1);
  CHECK(r.samples[160].valid);
  CHECK(r.samples[160].x == doctest::Approx(1.5).epsilon(0.001));
  CHECK_FALSE(r.samples[10].valid);
  CHECK_FALSE(r.samples[0].valid);
  g.baseline_m = 0;
  CHECK_THROWS_AS(triangulate(line, g), std::invalid_argument);
}

TEST_CASE("multires parameters refuse what StereoBM would refuse") {
  MultiresParams p;
  p.levels[1].num_disparities = 24;  // the thesis's value: not a multiple of 16
  CHECK_THROWS_AS(MultiresStereo{p}, std::invalid_argument);
  MultiresParams q;
  q.fusion.rule = FusionRule::thresholds;
  q.fusion.low_threshold = 10;
  q.fusion.mid_threshold = 20;
  CHECK_THROWS_AS(MultiresStereo{q}, std::invalid_argument);
  MultiresParams r;
  r.fusion.coarse_agreement = -1;
  CHECK_THROWS_AS(MultiresStereo{r}, std::invalid_argument);
  MultiresStereo ok{};
  CHECK_THROWS_AS(ok.compute(cv::Mat(120, 320, CV_8U), cv::Mat(100, 320, CV_8U)), std::invalid_argument);
  CHECK_THROWS_AS(ok.compute(cv::Mat(120, 96, CV_8U), cv::Mat(120, 96, CV_8U)), std::invalid_argument);  // < 4 x (16 + 9)
}

TEST_CASE("calibration file round-trips and names what is wrong") {
  StereoCalibration c;
  c.left = {0.1, 160, 60, 320, 120};
  c.right = {0.08, 158, 61, 320, 120};
  c.right_alignment = {1.25, 0.004};
  c.geometry.focal_px = 240;
  c.geometry.baseline_m = 0.09;
  c.geometry.centre_x = 159.5;
  c.geometry.disparity_offset = 0.3;
  c.geometry.mount_pan = 0.5;
  const StereoCalibration back = calibration_from_json(to_json(c));
  CHECK(back.left.k1 == doctest::Approx(0.1));
  CHECK(back.right.oy == doctest::Approx(61));
  CHECK(back.right_alignment.delta_ty == doctest::Approx(1.25));
  CHECK(back.geometry.disparity_offset == doctest::Approx(0.3));
  CHECK(back.geometry.mount_pan == doctest::Approx(0.5));
  CHECK(back.pipeline.levels[2].num_disparities == 16);

  auto message = [](const std::string& text) {
    try {
      calibration_from_json(text);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK(message("{not json").find("not JSON") != std::string::npos);
  CHECK(message("9E999999").find("not JSON") != std::string::npos);  // found by the fuzzer
  CHECK(message("[1, 2]").find("format") != std::string::npos);
  std::string no_focal = to_json(c);
  no_focal.replace(no_focal.find("\"focal_px\""), 10, "\"focal_qx\"");
  CHECK(message(no_focal).find("geometry.focal_px") != std::string::npos);
  std::string bad_levels = to_json(c);
  bad_levels.replace(bad_levels.find("\"num_disparities\": 16"), 21, "\"num_disparities\": 24");
  CHECK(message(bad_levels).find("multiple of 16") != std::string::npos);
  CHECK_THROWS_AS(read_calibration("/nonexistent/head.json"), std::runtime_error);

  // The matcher choice and the range-end rejection round-trip, and are optional.
  for (const auto m : {MultiresParams::Matcher::sad, MultiresParams::Matcher::stereo_bm}) {
    StereoCalibration other = c;
    other.pipeline.matcher = m;
    other.pipeline.reject_range_end = true;
    const StereoCalibration other_back = calibration_from_json(to_json(other));
    CHECK(other_back.pipeline.matcher == m);
    CHECK(other_back.pipeline.reject_range_end);
  }
  std::string old_file = to_json(c);
  old_file.replace(old_file.find("\"matcher\""), 9, "\"matchex\"");
  CHECK(calibration_from_json(old_file).pipeline.matcher == MultiresParams{}.matcher);
  std::string bad_matcher = to_json(c);
  bad_matcher.replace(bad_matcher.find("\"sad\""), 5, "\"sgbm\"");
  CHECK(message(bad_matcher).find("pipeline.matcher") != std::string::npos);

  // The fusion rule and its agreements round-trip, and are optional.
  StereoCalibration thesis = c;
  thesis.pipeline.fusion.rule = FusionRule::thresholds;
  thesis.pipeline.fusion.coarse_agreement = 3.0f;
  const StereoCalibration thesis_back = calibration_from_json(to_json(thesis));
  CHECK(thesis_back.pipeline.fusion.rule == FusionRule::thresholds);
  CHECK(thesis_back.pipeline.fusion.coarse_agreement == doctest::Approx(3.0));
  std::string no_fusion = to_json(thesis);
  no_fusion.replace(no_fusion.find("\"fusion\""), 8, "\"fusiox\"");
  CHECK(calibration_from_json(no_fusion).pipeline.fusion.rule == FusionRule::consistency);
  std::string bad_fusion = to_json(thesis);
  bad_fusion.replace(bad_fusion.find("\"thresholds\""), 12, "\"median\"");
  CHECK(message(bad_fusion).find("pipeline.fusion") != std::string::npos);
}

TEST_CASE("frame sources: file patterns and malformed specs") {
  const std::string dir = std::string(TINO_SOURCE_DIR) + "/tests/data/stereo/";
  auto src = open_frame_source("files:" + dir + "aloeL_320.png," + dir + "aloeR_320.png,0,0");
  auto f = src->next();
  REQUIRE(f.has_value());
  CHECK(f->left.cols == 320);
  CHECK_FALSE(src->next().has_value());
  CHECK_THROWS_AS(open_frame_source("camera"), std::invalid_argument);
  CHECK_THROWS_AS(open_frame_source("v4l2:a,b"), std::invalid_argument);
  // No camera here: a missing V4L2 device is a clear error, not a source that yields nothing.
  CHECK_THROWS_AS(open_frame_source("v4l2:97,98"), std::runtime_error);
  CHECK_THROWS_AS(open_frame_source("v4l2-sbs:97"), std::runtime_error);
  CallbackFrameSource cb([] { return std::optional<StereoFrame>{}; }, "simulator");
  CHECK(cb.describe() == "simulator");
  CHECK_FALSE(cb.next().has_value());
}

TEST_CASE("range sensor with a band: rectifying only the band gives the line of the whole frame") {
  SyntheticCamera cam;
  cam.left_lens = {0.08, 160.0, 60.0, 320, 120};
  cam.right_lens = {0.08, 160.0, 60.0, 320, 120};
  const auto frame = render_stereo(corridor_scene(1.8, 0.0, 0.1), cam, {0.0, 0.0, 0.4});
  StereoCalibration c;
  c.left = cam.left_lens;
  c.right = cam.right_lens;
  c.geometry.focal_px = cam.focal_px;
  c.geometry.baseline_m = cam.baseline_m;
  c.geometry.centre_x = cam.cx();
  c.pipeline.band_rows = 24;
  StereoRangeSensor sensor(c);
  const auto reading = sensor.process(frame);
  const auto [left, right] = sensor.rectify(frame);  // whole frames
  const auto whole = MultiresStereo(c.pipeline).compute(left, right).fused_line;
  REQUIRE(reading.disparity.disparity.size() == whole.disparity.size());
  int valid = 0, same = 0;
  for (std::size_t i = 0; i < whole.disparity.size(); ++i) {
    const float a = reading.disparity.disparity[i], b = whole.disparity[i];
    valid += is_valid(b);
    same += (is_valid(a) == is_valid(b)) && (!is_valid(a) || a == b);
  }
  CHECK(valid > 200);
  CHECK(same == static_cast<int>(whole.disparity.size()));
}
