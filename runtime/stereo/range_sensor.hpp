#pragma once
// The whole on-robot chain of Fig. 7.5: undistort and align both images, run
// the multiresolution matcher, fuse, triangulate into a range line.
#include <opencv2/core.hpp>

#include "stereo/calibration_file.hpp"
#include "stereo/frame_source.hpp"
#include "stereo/lens.hpp"
#include "stereo/multires.hpp"
#include "stereo/types.hpp"

namespace tino::stereo {

struct RangeReading {
  RangeLine range;
  DisparityLine disparity;  ///< the fused line the range came from
  double timestamp_s = 0.0;
};

class StereoRangeSensor {
 public:
  /// Throws std::invalid_argument when the calibration's pipeline or geometry is unusable.
  explicit StereoRangeSensor(StereoCalibration calibration);

  /// Converts to grey, resizes to the calibrated frame size, rectifies and ranges.
  /// Throws std::invalid_argument on an empty frame. Reuses internal buffers
  /// from frame to frame: one sensor per thread.
  RangeReading process(const StereoFrame& frame);
  /// The rectified grey pair, for inspection.
  std::pair<cv::Mat, cv::Mat> rectify(const StereoFrame& frame) const;

  const StereoCalibration& calibration() const { return calibration_; }

 private:
  StereoCalibration calibration_;
  RemapTables left_maps_, right_maps_;
  MultiresStereo matcher_;
  MultiresResult work_;
  cv::Mat left_grey_, right_grey_, left_rect_, right_rect_;
};

}  // namespace tino::stereo
