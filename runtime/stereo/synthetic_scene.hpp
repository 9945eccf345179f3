#pragma once
// Ray-cast stereo pairs of a 2-D world of vertical textured walls, with a
// known depth per column and an optional thesis-model lens distortion. Used by
// the tests and the benchmark; the simulator's camera can render through it.
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "stereo/frame_source.hpp"
#include "stereo/lens.hpp"

namespace tino::stereo {

struct Pose2D {
  double x = 0.0, y = 0.0, theta = 0.0;  ///< world frame, metres and radians
};

/// A vertical wall from a to b (world floor coordinates, metres), textured with
/// band-limited value noise drawn from `seed`.
struct WallSegment {
  cv::Point2d a, b;
  unsigned seed = 1;
  double albedo = 1.0;
};

struct SyntheticScene {
  std::vector<WallSegment> walls;
  double wall_height_m = 2.5;
  double texture_cell_m = 0.02;
};

struct SyntheticCamera {
  int width = 320, height = 120;
  double focal_px = 240.0;   ///< the thesis's head: 24 disparities <-> 0.9 m with Tx = 9 cm
  double baseline_m = 0.09;
  double height_m = 0.6;     ///< optical centre above the floor
  LensParams left_lens, right_lens;  ///< distortion applied when rendering (width 0 = none)
  double brightness = 1.0;   ///< scene illumination factor (the light-on routine reads it)
  double noise_sigma = 1.5;  ///< grey levels of sensor noise
  unsigned noise_seed = 7;
  double cx() const { return (width - 1) / 2.0; }
  double cy() const { return (height - 1) / 2.0; }
};

/// One view from a camera at `pose` (optical centre, looking along theta).
cv::Mat render_view(const SyntheticScene& scene, const SyntheticCamera& camera, const LensParams& lens,
                    Pose2D pose, unsigned noise_seed);

/// Left camera at `left_pose`; the right one is baseline_m to its right.
StereoFrame render_stereo(const SyntheticScene& scene, const SyntheticCamera& camera, Pose2D left_pose);

/// Depth Z (along the optical axis) of the wall seen by an undistorted pinhole
/// column of the left camera, nullopt when the ray hits nothing.
std::optional<double> true_depth(const SyntheticScene& scene, const SyntheticCamera& camera,
                                 Pose2D left_pose, double column);

/// A drawing of straight dark lines on white, square to the camera, seen
/// through `lens`: the plumb-line calibration target of Fig. 7.3a.
cv::Mat render_line_chart(const SyntheticCamera& camera, const LensParams& lens, double spacing_px,
                          double angle_rad = 0.0);

/// A wall at `distance` m ahead (x = distance, spanning y in [-3, 3]) with a
/// doorway of `width` m centred at lateral offset `centre_y`; when closed the
/// door leaf fills it (set back by 3 cm), when open a room wall 3 m further back shows.
SyntheticScene doorway_scene(double distance, double width, double centre_y, bool open);

/// Two parallel walls `width` m apart along a corridor whose axis makes
/// `orientation` rad with the world x axis, through the origin; an end wall far away.
SyntheticScene corridor_scene(double width, double orientation, double offset_y = 0.0);

}  // namespace tino::stereo
