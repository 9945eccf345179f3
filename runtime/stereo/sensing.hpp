#pragma once
// Interpretation routines behind the sensing actions (sections 7.4.1 and 8.2).
// They are functions of data: the behaviors that move the robot to a good
// viewpoint and retry on "unknown" live in the runtime.
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "stereo/types.hpp"

namespace tino::stereo {

enum class SensedState { open_or_on, closed_or_off, unknown };

// ---- Door open (section 7.4.1) ---------------------------------------------

/// The doorway as the local map expects it, in the robot frame (metres).
struct DoorwayGeometry {
  cv::Point2d jamb_a, jamb_b;
};

struct DoorSensingParams {
  double clearance_m = 0.08;    ///< ignore rays this close to either jamb (pose error, jamb depth)
  double on_line_tolerance_m = 0.12;  ///< a reading this close to the door line is the door leaf
  double beyond_margin_m = 0.30;      ///< a reading this far behind the line looks through an open door
  int min_readings = 6;               ///< fewer usable readings -> unknown
  double min_coverage = 0.3;          ///< fraction of the doorway's columns that must have a reading
  double decision_purity = 0.75;      ///< share of readings that must agree
};

enum class DoorState { open, closed, unknown };

struct DoorReport {
  DoorState state = DoorState::unknown;
  double confidence = 0.0;  ///< 0..1: agreement of the readings times the doorway's coverage
  int columns_in_doorway = 0;
  int beyond = 0, on_line = 0, in_front = 0, invalid = 0;
};

DoorReport sense_door_open(const RangeLine& range, const DoorwayGeometry& doorway,
                           const DoorSensingParams& params = {});

// ---- Light on (section 8.2) -------------------------------------------------

struct LightSensingParams {
  double on_mean = 110.0;   ///< mean grey level at or above which the room is lit
  double off_mean = 60.0;   ///< at or below which it is dark (between: unknown)
  int bright_level = 240;   ///< a pixel this bright is a light source
  double lamp_fraction = 0.01;  ///< a visible lamp: this share of bright pixels means "on"
};

struct LightReport {
  SensedState state = SensedState::unknown;
  double confidence = 0.0;
  double mean_brightness = 0.0;
  double bright_fraction = 0.0;
};

/// Throws std::invalid_argument on an empty image; colour images are converted to grey.
LightReport sense_light_on(const cv::Mat& image, const LightSensingParams& params = {});

// ---- Corridor width and orientation (section 7.4.1, Fig. 7.7) ---------------

struct CorridorSensingParams {
  double max_range_m = 8.0;
  double rho_step_m = 0.04;
  int theta_bins = 180;
  double min_width_m = 0.7, max_width_m = 5.0;
  double parallel_tolerance_rad = 0.05;
  int min_votes = 12;       ///< points a wall needs
  std::size_t candidate_lines = 12;
};

struct CorridorEstimate {
  double width_m = 0.0;
  /// Direction of the corridor's axis in the robot frame, in (-pi/2, pi/2].
  double orientation_rad = 0.0;
  /// Signed distances of the two walls from the robot (left positive).
  double left_wall_m = 0.0, right_wall_m = 0.0;
  int left_votes = 0, right_votes = 0;
};

/// Valid samples of several range lines (e.g. a pan of the camera) as points.
std::vector<cv::Point2d> panorama_points(const std::vector<RangeLine>& lines, double max_range_m = 8.0);

/// Two parallel walls on either side of the robot, by a Hough transform over the
/// points; nullopt when no such pair has enough support.
std::optional<CorridorEstimate> sense_corridor(const std::vector<cv::Point2d>& points,
                                               const CorridorSensingParams& params = {});

}  // namespace tino::stereo
