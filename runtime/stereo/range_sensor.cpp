#include "stereo/range_sensor.hpp"

#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "stereo/triangulation.hpp"

namespace tino::stereo {

StereoRangeSensor::StereoRangeSensor(StereoCalibration c)
    : calibration_(std::move(c)),
      left_maps_(make_remap_tables(calibration_.left, {calibration_.image_width, calibration_.image_height})),
      right_maps_(make_remap_tables(calibration_.right, {calibration_.image_width, calibration_.image_height},
                                    calibration_.right_alignment)),
      matcher_(calibration_.pipeline) {
  calibration_.geometry.validate();
}

namespace {
cv::Mat to_grey_size(const cv::Mat& img, cv::Size size) {
  if (img.empty()) throw std::invalid_argument("empty image in stereo frame");
  cv::Mat grey;
  if (img.channels() == 3)
    cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
  else if (img.channels() == 4)
    cv::cvtColor(img, grey, cv::COLOR_BGRA2GRAY);
  else
    grey = img;
  if (grey.depth() != CV_8U) grey.convertTo(grey, CV_8U);
  if (grey.size() != size) cv::resize(grey, grey, size, 0, 0, cv::INTER_AREA);
  return grey;
}
}  // namespace

std::pair<cv::Mat, cv::Mat> StereoRangeSensor::rectify(const StereoFrame& frame) const {
  const cv::Size size{calibration_.image_width, calibration_.image_height};
  return {left_maps_.apply(to_grey_size(frame.left, size)),
          right_maps_.apply(to_grey_size(frame.right, size))};
}

RangeReading StereoRangeSensor::process(const StereoFrame& frame) const {
  const auto [left, right] = rectify(frame);
  const auto result = matcher_.compute(left, right);
  return {triangulate(result.fused_line, calibration_.geometry), result.fused_line, frame.timestamp_s};
}

}  // namespace tino::stereo
