// Delta_Tx (hence Z0) from the two parallel walls of a rendered corridor
// (section 7.3.3): the offset is put in by shifting the right image, as a
// toe-in of the right camera would, and must come back out.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "stereo/external_calibration.hpp"
#include "stereo/multires.hpp"
#include "stereo/synthetic_scene.hpp"

using namespace tino::stereo;

namespace {

// Every disparity grows by `offset` px: right'(x) = right(x + offset).
cv::Mat shift_right_image(const cv::Mat& right, double offset) {
  const cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, -offset, 0, 1, 0);
  cv::Mat out;
  cv::warpAffine(right, out, m, right.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return out;
}

StereoGeometry geometry_of(const SyntheticCamera& cam) {
  StereoGeometry g;
  g.focal_px = cam.focal_px;
  g.baseline_m = cam.baseline_m;
  g.centre_x = cam.cx();
  return g;
}

struct Case {
  double width, orientation, offset_y, yaw, offset_px;
};

}  // namespace

TEST_CASE("disparity offset and Z0 from the parallel walls of rendered corridors") {
  const SyntheticCamera cam;
  const StereoGeometry g = geometry_of(cam);
  MultiresStereo stereo;
  // Corridors 1.6-2.4 m wide, seen along the axis and obliquely, robot off-centre;
  // offsets of both signs (a divergent head gives a negative one).
  const Case cases[] = {{1.8, 0.0, 0.0, 0.0, 2.0},   {1.8, 0.0, 0.2, 0.15, 1.0}, {2.4, 0.1, -0.3, -0.1, 3.0},
                        {1.6, 0.0, 0.1, 0.05, -1.0}, {2.0, 0.0, 0.0, 0.25, 0.0}, {2.2, -0.05, 0.25, 0.0, 1.5}};
  double worst_unknown = 0.0, worst_known = 0.0, sum_unknown = 0.0;
  for (const auto& c : cases) {
    const auto frame = render_stereo(corridor_scene(c.width, c.orientation, c.offset_y), cam, {0.0, 0.0, c.yaw});
    const auto line = stereo.compute(frame.left, shift_right_image(frame.right, c.offset_px)).fused_line;

    const auto unknown = estimate_offset_from_corridor(line, g);
    REQUIRE(unknown.has_value());
    CorridorOffsetParams known_params;
    known_params.known_width_m = c.width;
    const auto known = estimate_offset_from_corridor(line, g, known_params);
    REQUIRE(known.has_value());
    MESSAGE(fmt::format("corridor {:.1f} m, axis {:+.2f} rad, robot y {:+.2f} m, yaw {:+.2f}: offset {:+.2f} px -> "
                        "{:+.3f} (width unknown, walls {}/{} columns, {:.3f} -> {:.4f} rad apart, width {:.3f} m), "
                        "{:+.3f} (width known), Z0 {:.1f} m",
                        c.width, c.orientation, c.offset_y, c.yaw, c.offset_px, unknown->disparity_offset_px,
                        unknown->left_wall_columns, unknown->right_wall_columns, unknown->wall_angle_before_rad,
                        unknown->wall_angle_after_rad, unknown->width_m, known->disparity_offset_px,
                        unknown->fixation_depth_m));
    worst_unknown = std::max(worst_unknown, std::abs(unknown->disparity_offset_px - c.offset_px));
    worst_known = std::max(worst_known, std::abs(known->disparity_offset_px - c.offset_px));
    // 0.6 px is 4% of the disparity at 1.5 m (the thesis's Fig. 7.6 allows 5%);
    // the worst cases are views where one wall shows in fewer than 40 columns.
    // With the thesis's threshold fusion the worst was 0.39 px and the mean
    // 0.16: the consistency fusion (fusion.hpp), chosen for aloe's criteria,
    // leaves a wall at the frame's edge fewer columns (docs/stereo.md).
    CHECK(std::abs(unknown->disparity_offset_px - c.offset_px) < 0.6);
    CHECK(std::abs(known->disparity_offset_px - c.offset_px) < 0.6);
    sum_unknown += std::abs(unknown->disparity_offset_px - c.offset_px);
    CHECK(unknown->wall_angle_after_rad < 0.02);
    CHECK(std::abs(unknown->width_m - c.width) < 0.1 * c.width);
    if (std::abs(c.offset_px) > 0.5) CHECK(unknown->wall_angle_before_rad > 5 * unknown->wall_angle_after_rad);
  }
  const double mean_unknown = sum_unknown / std::size(cases);
  MESSAGE(fmt::format("offset error: mean {:.3f} px, worst {:.3f} px (width unknown); worst {:.3f} px (width known)",
                      mean_unknown, worst_unknown, worst_known));
  CHECK(mean_unknown < 0.25);
}

TEST_CASE("corridor offset: no answer without two side walls") {
  const SyntheticCamera cam;
  const StereoGeometry g = geometry_of(cam);
  MultiresStereo stereo;
  // A doorway wall square to the camera: one flat line, no pair of converging walls.
  const auto frame = render_stereo(doorway_scene(1.5, 0.9, 0.0, false), cam, {});
  CHECK_FALSE(estimate_offset_from_corridor(stereo.compute(frame.left, frame.right).fused_line, g).has_value());
  CHECK_FALSE(estimate_offset_from_corridor(DisparityLine{}, g).has_value());
  StereoGeometry bad = g;
  bad.baseline_m = 0.0;
  CHECK_THROWS_AS(estimate_offset_from_corridor(DisparityLine{}, bad), std::invalid_argument);
}
