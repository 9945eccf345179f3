// Plumb-line internal calibration (section 7.3.2) on the real, barrel-distorted
// chessboard head, judged against OpenCV's own chessboard calibration (issue 5, section 4).
#include <chrono>
#include <doctest/doctest.h>
#include <fmt/format.h>
#include <opencv2/calib3d.hpp>

#include "stereo/hough.hpp"
#include "stereo/lens.hpp"
#include "stereo/plumb_line.hpp"
#include "straightness.hpp"
#include "test_data.hpp"

using namespace tino::stereo;
using namespace tino::stereo::testing;

namespace {
const std::vector<std::string> kBoards = {"left01.jpg", "left02.jpg", "left03.jpg", "left04.jpg",
                                          "left05.jpg", "left06.jpg", "left07.jpg", "left08.jpg",
                                          "left09.jpg", "left11.jpg", "left12.jpg", "left13.jpg",
                                          "left14.jpg"};
}

TEST_CASE("plumb-line calibration straightens the chessboard head as well as OpenCV's calibration") {
  cv::FileStorage fs(data_path("left_intrinsics.yml"), cv::FileStorage::READ);
  REQUIRE(fs.isOpened());
  cv::Mat camera, dist;
  fs["camera_matrix"] >> camera;
  fs["distortion_coefficients"] >> dist;
  REQUIRE(camera.rows == 3);

  std::vector<cv::Mat> images;
  for (const auto& name : kBoards) images.push_back(load_grey(name));

  // Calibrate on the edges of the views (no board geometry), judge on all of them.
  // Every other view (7 of 13): the ASan build stays within a few seconds; with
  // fewer than about 7 views the centre, and then k1, are no longer reliable.
  std::vector<cv::Mat> calibration_views;
  for (std::size_t i = 0; i < images.size(); i += 2) calibration_views.push_back(images[i]);
  const auto t0 = std::chrono::steady_clock::now();
  const PlumbLineResult result = calibrate_plumb_line(calibration_views);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  Straightness raw, opencv, ours;
  int boards = 0;
  for (const auto& img : images) {
    cv::Mat by_opencv;
    cv::undistort(img, by_opencv, camera, dist);
    const cv::Mat by_us = undistort_image(img, result.lens);
    const auto r = board_straightness(img), o = board_straightness(by_opencv), u = board_straightness(by_us);
    if (!r || !o || !u) continue;
    ++boards;
    raw.sum_sq += r->sum_sq; raw.points += r->points;
    opencv.sum_sq += o->sum_sq; opencv.points += o->points;
    ours.sum_sq += u->sum_sq; ours.points += u->points;
  }
  const double f = camera.at<double>(0, 0);
  MESSAGE(fmt::format("plumb line: {} views, {} edge points, {} lines, {} evaluations, {:.2f} s; "
                      "chi measure {:.3f} -> {:.3f}",
                      calibration_views.size(), result.edge_points, result.lines, result.evaluations,
                      seconds, result.distortion_raw, result.distortion_final));
  MESSAGE(fmt::format("ours: k1 = {:.4f} (radius in half-widths) = {:.4f} (radius in focal lengths, "
                      "thesis sign), Ox = {:.1f}, Oy = {:.1f}; OpenCV: k1 = {:.4f}, cx = {:.1f}, cy = {:.1f}",
                      result.lens.k1, result.lens.k1_in_focal_units(f), result.lens.ox, result.lens.oy,
                      dist.at<double>(0), camera.at<double>(0, 2), camera.at<double>(1, 2)));
  MESSAGE(fmt::format("straightness over {} boards (mean squared corner-to-line distance, px^2): "
                      "raw {:.4f}, OpenCV {:.4f}, ours {:.4f} (ours/OpenCV = {:.3f})",
                      boards, raw.mean(), opencv.mean(), ours.mean(), ours.mean() / opencv.mean()));
  REQUIRE(boards >= 10);
  CHECK(ours.mean() < 0.2 * raw.mean());
  CHECK(ours.mean() <= 1.15 * opencv.mean());
}

TEST_CASE("chi_hat of equation 7.3 is zero for a straight line and grows with curvature") {
  HoughAccumulator straight(200, 0.25, 180), bent(200, 0.25, 180);
  for (int i = 0; i < 200; ++i) {
    straight.add({static_cast<double>(i), 50.0});
    bent.add({static_cast<double>(i), 50.0 + 0.0002 * (i - 100) * (i - 100)});
  }
  const auto ps = straight.peaks(1, 10, 8, 4), pb = bent.peaks(1, 10, 8, 4);
  REQUIRE(ps.size() == 1);
  REQUIRE(pb.size() == 1);
  CHECK(ps[0].theta == doctest::Approx(CV_PI / 2).epsilon(0.01));
  CHECK(ps[0].rho == doctest::Approx(50.0).epsilon(0.01));
  CHECK(chi_hat(straight, ps, 3.0) < 1e-9);
  CHECK(chi_hat(bent, pb, 3.0) > 10 * chi_hat(straight, ps, 3.0) + 1.0);
}

TEST_CASE("thesis lens model: distort and undistort are inverse") {
  LensParams lens{0.12, 330.0, 250.0, 640, 480};
  for (const cv::Point2d p : {cv::Point2d{10, 20}, cv::Point2d{600, 400}, cv::Point2d{330, 250}}) {
    const auto back = undistort_point(lens, distort_point(lens, p));
    CHECK(back.x == doctest::Approx(p.x).epsilon(1e-6));
    CHECK(back.y == doctest::Approx(p.y).epsilon(1e-6));
  }
  const auto half = lens.scaled_to(320, 240);
  CHECK(half.ox == doctest::Approx(164.75));
  CHECK(half.k1 == lens.k1);
}
