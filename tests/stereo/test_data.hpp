#pragma once
// Paths of the stereo test data (copied into tests/data/stereo, see SOURCE.md there).
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>

namespace tino::stereo::testing {

inline std::string data_path(const std::string& name) {
  return std::string(TINO_SOURCE_DIR) + "/tests/data/stereo/" + name;
}

inline cv::Mat load_grey(const std::string& name) {
  cv::Mat img = cv::imread(data_path(name), cv::IMREAD_GRAYSCALE);
  if (img.empty()) throw std::runtime_error("missing test image " + data_path(name));
  return img;
}

}  // namespace tino::stereo::testing
