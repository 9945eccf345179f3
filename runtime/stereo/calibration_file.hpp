#pragma once
// The stereo head's parameter file (JSON), written by tino_stereo_calib and read
// by the runtime. Format in docs/stereo.md; "format": "tino-stereo-calibration", "version": 1.
#include <filesystem>
#include <string>

#include "stereo/lens.hpp"
#include "stereo/multires.hpp"
#include "stereo/triangulation.hpp"

namespace tino::stereo {

struct StereoCalibration {
  int image_width = 320;   ///< the full-width frame the pipeline runs on
  int image_height = 120;
  LensParams left, right;  ///< may refer to a different (calibration) image size
  ImageAlignment right_alignment;
  StereoGeometry geometry;
  MultiresParams pipeline;
};

std::string to_json(const StereoCalibration& calibration);
/// Throws std::runtime_error naming the field on a malformed or incomplete document.
StereoCalibration calibration_from_json(const std::string& text);

void write_calibration(const std::filesystem::path& path, const StereoCalibration& calibration);
/// Throws std::runtime_error with the path on I/O or format errors.
StereoCalibration read_calibration(const std::filesystem::path& path);

}  // namespace tino::stereo
