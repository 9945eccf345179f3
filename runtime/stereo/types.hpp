#pragma once
// Plain value types shared by the stereo pipeline, triangulation and the sensing routines.
#include <cmath>
#include <limits>
#include <vector>

namespace tino::stereo {

/// Marks a disparity or range that the matcher could not establish. It is never
/// turned into a number by any later stage.
inline constexpr float kInvalid = std::numeric_limits<float>::quiet_NaN();

inline bool is_valid(float v) { return !std::isnan(v); }

/// One disparity per image column of the full-width image, in full-width pixels.
struct DisparityLine {
  std::vector<float> disparity;  ///< kInvalid where no match was accepted
  int image_width = 0;
};

/// One range reading, in the robot frame (x forward, y left, metres; angle from x, counter-clockwise).
struct RangeSample {
  double angle = 0.0;     ///< bearing in the robot frame [rad]
  double distance = 0.0;  ///< from the robot origin [m]; meaningless when !valid
  double x = 0.0, y = 0.0;
  bool valid = false;
  int column = 0;  ///< image column the sample came from
};

/// A 1-D range line: the thesis's "2-D range information" from one stereo frame.
struct RangeLine {
  std::vector<RangeSample> samples;
  std::size_t valid_count() const {
    std::size_t n = 0;
    for (const auto& s : samples) n += s.valid ? 1 : 0;
    return n;
  }
};

}  // namespace tino::stereo
