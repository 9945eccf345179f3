#include "stereo/sensing.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace tino::stereo {

LightReport sense_light_on(const cv::Mat& image, const LightSensingParams& params) {
  if (image.empty()) throw std::invalid_argument("light sensing needs a non-empty image");
  cv::Mat grey;
  if (image.channels() == 3)
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else if (image.channels() == 1)
    grey = image;
  else
    throw std::invalid_argument("light sensing needs a grey or BGR image");
  if (grey.depth() != CV_8U) grey.convertTo(grey, CV_8U);
  LightReport r;
  r.mean_brightness = cv::mean(grey)[0];
  r.bright_fraction = static_cast<double>(cv::countNonZero(grey >= params.bright_level)) / grey.total();
  const double band = std::max(1.0, params.on_mean - params.off_mean);
  if (r.bright_fraction >= params.lamp_fraction || r.mean_brightness >= params.on_mean) {
    r.state = SensedState::open_or_on;
    const double by_mean = std::clamp(0.5 + (r.mean_brightness - params.on_mean) / band, 0.0, 1.0);
    const double by_lamp = std::clamp(r.bright_fraction / (2.0 * params.lamp_fraction), 0.0, 1.0);
    r.confidence = std::max({by_mean, by_lamp, 0.5});
  } else if (r.mean_brightness <= params.off_mean) {
    r.state = SensedState::closed_or_off;
    r.confidence = std::clamp(0.5 + (params.off_mean - r.mean_brightness) / band, 0.5, 1.0);
  }
  return r;
}

}  // namespace tino::stereo
