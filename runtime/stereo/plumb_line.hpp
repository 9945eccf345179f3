#pragma once
// Internal calibration by the plumb-line method of section 7.3.2: find
// (k1, Ox, Oy) that make the straight lines of a drawing straight again, by
// minimising the Hough-transform distortion measure chi_hat of equation (7.3).
// No chessboard geometry and no point correspondences are used.
#include <opencv2/core.hpp>
#include <vector>

#include "stereo/lens.hpp"

namespace tino::stereo {

struct PlumbLineParams {
  double edge_scale = 1.0;  ///< edges are found on the images resized by this factor
  double canny_low = 100.0, canny_high = 250.0;
  int max_lines_per_image = 20;
  int min_line_votes = 200;  ///< edge pixels (before thinning) a Hough peak needs to be a line
  double window = 1.0;       ///< the Delta_rho half-width of eq. (7.3), pixels at edge scale
  double theta_span_deg = 1.0;  ///< local search of each line's direction, +-
  double k1_min = -0.25, k1_max = 0.6;  ///< search range (radii in half-widths)
  int k1_grid = 18;
  double centre_range = 0.12;  ///< Ox, Oy searched within +-this fraction of the size
  int point_stride = 2;        ///< keep every n-th edge point (speed)
  int rounds = 3;              ///< line extraction / minimisation alternations
  /// Count window^2 for each member point outside its line's window. Without
  /// it the measure is the thesis's chi_hat over the windows only, divided by
  /// the votes inside them.
  bool penalise_outliers = false;
};

/// The binarised image's edge points (Canny) of one calibration image, at edge scale.
struct EdgeSet {
  std::vector<cv::Point2d> points;
  cv::Size size;
};

EdgeSet extract_edges(const cv::Mat& grey, const PlumbLineParams& params);

struct PlumbLineResult {
  LensParams lens;           ///< at the size of the input images
  double distortion_raw = 0;    ///< measure at k1 = 0, centre = image centre
  double distortion_final = 0;  ///< measure at the result (mean squared px, edge scale)
  int lines = 0;
  int edge_points = 0;
  int evaluations = 0;
};

/// Distortion measure for given lens parameters (lens at edge scale): chi_hat
/// of eq. (7.3) per line, plus window^2 per edge point that left its line's
/// window (so that pushing points out cannot lower it), divided by the points
/// considered; coordinates are rescaled so that the mean magnification is 1.
double distortion_measure(const std::vector<EdgeSet>& edges, const LensParams& lens,
                          const PlumbLineParams& params, int* lines_found = nullptr);

/// Throws std::invalid_argument when there are no images, sizes differ, or no lines are found.
PlumbLineResult calibrate_plumb_line(const std::vector<cv::Mat>& grey_images,
                                     const PlumbLineParams& params = {});

}  // namespace tino::stereo
