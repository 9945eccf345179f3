#include "stereo/synthetic_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <opencv2/imgproc.hpp>

#include "stereo/value_noise.hpp"

namespace tino::stereo {
namespace {

struct Hit {
  double t = 0.0;  // distance along the horizontal unit ray
  double s = 0.0;  // position along the wall
  const WallSegment* wall = nullptr;
};

std::optional<Hit> cast(const SyntheticScene& scene, cv::Point2d origin, cv::Point2d dir) {
  std::optional<Hit> best;
  for (const auto& w : scene.walls) {
    const cv::Point2d e = w.b - w.a;
    const double denom = dir.x * e.y - dir.y * e.x;
    if (std::abs(denom) < 1e-12) continue;
    const cv::Point2d ao = w.a - origin;
    const double t = (ao.x * e.y - ao.y * e.x) / denom;
    const double u = (ao.x * dir.y - ao.y * dir.x) / denom;
    if (t <= 1e-6 || u < 0.0 || u > 1.0) continue;
    if (!best || t < best->t) best = Hit{t, u * std::hypot(e.x, e.y), &w};
  }
  return best;
}

// Grey level of the world along one pinhole ray (xn, yn = normalised image coordinates).
double shade(const SyntheticScene& scene, const SyntheticCamera& cam, Pose2D pose, double xn, double yn) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  // Camera: forward = (c, s); image x to the right = (s, -c) in the world.
  const cv::Point2d dir{c + xn * s, s - xn * c};
  const double horiz = std::hypot(dir.x, dir.y);
  const cv::Point2d unit = dir * (1.0 / horiz);
  const auto hit = cast(scene, {pose.x, pose.y}, unit);
  // Height of the ray at horizontal distance t: image y grows downwards.
  if (hit) {
    const double depth = hit->t / horiz;  // along the optical axis
    const double z = cam.height_m - yn * depth;
    if (z >= 0.0 && z <= scene.wall_height_m) {
      const double cell = scene.texture_cell_m;
      const double n = 0.65 * value_noise(hit->wall->seed, hit->s / cell, z / cell) +
                       0.35 * value_noise(hit->wall->seed + 101, hit->s / (0.37 * cell), z / (0.37 * cell));
      return hit->wall->albedo * (kWallGreyBase + kWallGreyContrast * n);
    }
  }
  if (yn > 0.0) {  // the floor
    const double t = cam.height_m / yn;
    const double fx = pose.x + unit.x * t * horiz, fy = pose.y + unit.y * t * horiz;
    return 60.0 + 60.0 * value_noise(99, fx / 0.05, fy / 0.05);
  }
  return 200.0;  // ceiling
}

}  // namespace

cv::Mat render_view(const SyntheticScene& scene, const SyntheticCamera& cam, const LensParams& lens_in,
                    Pose2D pose, unsigned noise_seed) {
  const LensParams lens = lens_in.width > 0 ? lens_in.scaled_to(cam.width, cam.height)
                                            : LensParams::ideal(cam.width, cam.height);
  cv::Mat img(cam.height, cam.width, CV_8U);
  cv::RNG rng(noise_seed);
  constexpr int kSub = 2;  // supersampling per axis, against aliasing of the texture
  for (int r = 0; r < cam.height; ++r)
    for (int col = 0; col < cam.width; ++col) {
      double sum = 0.0;
      for (int sy = 0; sy < kSub; ++sy)
        for (int sx = 0; sx < kSub; ++sx) {
          const cv::Point2d distorted{col - 0.25 + 0.5 * sx, r - 0.25 + 0.5 * sy};
          const cv::Point2d p = undistort_point(lens, distorted);
          // The lens centre is the principal point (the thesis's (Ox, Oy)).
          sum += shade(scene, cam, pose, (p.x - lens.ox) / cam.focal_px, (p.y - lens.oy) / cam.focal_px);
        }
      const double v = cam.brightness * sum / (kSub * kSub) + rng.gaussian(cam.noise_sigma);
      img.at<uchar>(r, col) = cv::saturate_cast<uchar>(v);
    }
  return img;
}

StereoFrame render_stereo(const SyntheticScene& scene, const SyntheticCamera& cam, Pose2D left) {
  Pose2D right = left;
  right.x += cam.baseline_m * std::sin(left.theta);
  right.y -= cam.baseline_m * std::cos(left.theta);
  return {render_view(scene, cam, cam.left_lens, left, cam.noise_seed),
          render_view(scene, cam, cam.right_lens, right, cam.noise_seed + 1), 0.0};
}

std::optional<double> true_depth(const SyntheticScene& scene, const SyntheticCamera& cam, Pose2D pose,
                                 double column) {
  const double xn = (column - cam.cx()) / cam.focal_px;
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const cv::Point2d dir{c + xn * s, s - xn * c};
  const double horiz = std::hypot(dir.x, dir.y);
  const auto hit = cast(scene, {pose.x, pose.y}, dir * (1.0 / horiz));
  if (!hit) return std::nullopt;
  return hit->t / horiz;
}

cv::Mat render_line_chart(const SyntheticCamera& cam, const LensParams& lens_in, double spacing,
                          double angle) {
  const LensParams lens = lens_in.width > 0 ? lens_in.scaled_to(cam.width, cam.height)
                                            : LensParams::ideal(cam.width, cam.height);
  cv::Mat img(cam.height, cam.width, CV_8U);
  const double ca = std::cos(angle), sa = std::sin(angle);
  constexpr int kSub = 2;
  // Lines an eighth of the spacing wide: their two edges stay apart after downscaling.
  const double half_width = std::max(1.5, spacing / 16.0);
  for (int r = 0; r < cam.height; ++r)
    for (int col = 0; col < cam.width; ++col) {
      double dark = 0.0;
      for (int sy = 0; sy < kSub; ++sy)
        for (int sx = 0; sx < kSub; ++sx) {
          const cv::Point2d d{col - 0.25 + 0.5 * sx, r - 0.25 + 0.5 * sy};
          const cv::Point2d p = undistort_point(lens, d);
          const double u = (p.x - lens.ox) * ca + (p.y - lens.oy) * sa;
          const double v = -(p.x - lens.ox) * sa + (p.y - lens.oy) * ca;
          const double fu = std::abs(u - spacing * std::nearbyint(u / spacing));
          const double fv = std::abs(v - spacing * std::nearbyint(v / spacing));
          dark += (fu < half_width || fv < half_width) ? 1.0 : 0.0;
        }
      img.at<uchar>(r, col) = cv::saturate_cast<uchar>(230.0 - 200.0 * dark / (kSub * kSub));
    }
  return img;
}

SyntheticScene doorway_scene(double distance, double width, double centre_y, bool open) {
  SyntheticScene scene;
  const double left_jamb = centre_y + width / 2.0, right_jamb = centre_y - width / 2.0;
  scene.walls.push_back({{distance, 3.0}, {distance, left_jamb}, 11, 1.0});
  scene.walls.push_back({{distance, right_jamb}, {distance, -3.0}, 12, 1.0});
  if (open) {
    scene.walls.push_back({{distance + 3.0, 4.0}, {distance + 3.0, -4.0}, 13, 0.9});
    scene.walls.push_back({{distance, left_jamb}, {distance + 3.0, left_jamb}, 14, 0.8});
    scene.walls.push_back({{distance, right_jamb}, {distance + 3.0, right_jamb}, 15, 0.8});
  } else {
    scene.walls.push_back({{distance + 0.03, left_jamb}, {distance + 0.03, right_jamb}, 16, 0.85});
  }
  return scene;
}

SyntheticScene corridor_scene(double width, double orientation, double offset_y) {
  SyntheticScene scene;
  const cv::Point2d axis{std::cos(orientation), std::sin(orientation)};
  const cv::Point2d normal{-axis.y, axis.x};
  const double half = width / 2.0;
  auto at = [&](double along, double across) { return axis * along + normal * (across + offset_y); };
  scene.walls.push_back({at(-8.0, half), at(8.0, half), 21, 1.0});
  scene.walls.push_back({at(-8.0, -half), at(8.0, -half), 22, 1.0});
  scene.walls.push_back({at(8.0, half), at(8.0, -half), 23, 0.9});
  scene.walls.push_back({at(-8.0, half), at(-8.0, -half), 24, 0.9});
  return scene;
}

}  // namespace tino::stereo
