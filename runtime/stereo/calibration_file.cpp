#include "stereo/calibration_file.hpp"

#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace tino::stereo {
namespace {

using nlohmann::json;

json lens_json(const LensParams& l) {
  return {{"k1", l.k1}, {"ox", l.ox}, {"oy", l.oy}, {"width", l.width}, {"height", l.height}};
}

template <class T>
T field(const json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key))
    throw std::runtime_error(fmt::format("calibration: missing '{}{}'", where, key));
  try {
    return j.at(key).get<T>();
  } catch (const json::exception&) {
    throw std::runtime_error(fmt::format("calibration: '{}{}' has the wrong type", where, key));
  }
}

LensParams lens_from(const json& j, const std::string& where) {
  LensParams l;
  l.k1 = field<double>(j, "k1", where);
  l.ox = field<double>(j, "ox", where);
  l.oy = field<double>(j, "oy", where);
  l.width = field<int>(j, "width", where);
  l.height = field<int>(j, "height", where);
  if (l.width <= 0 || l.height <= 0)
    throw std::runtime_error(fmt::format("calibration: '{}width/height' must be positive", where));
  return l;
}

}  // namespace

std::string to_json(const StereoCalibration& c) {
  json levels = json::array();
  for (const auto& l : c.pipeline.levels)
    levels.push_back({{"num_disparities", l.num_disparities}, {"block_size", l.block_size}});
  const auto& g = c.geometry;
  json j = {
      {"format", "tino-stereo-calibration"},
      {"version", 1},
      {"image", {{"width", c.image_width}, {"height", c.image_height}}},
      {"left_lens", lens_json(c.left)},
      {"right_lens", lens_json(c.right)},
      {"right_alignment", {{"delta_ty_px", c.right_alignment.delta_ty}, {"psi_rad", c.right_alignment.psi}}},
      {"geometry",
       {{"focal_px", g.focal_px},
        {"baseline_m", g.baseline_m},
        {"centre_x_px", g.centre_x},
        {"disparity_offset_px", g.disparity_offset},
        {"min_disparity_px", g.min_disparity},
        {"mount", {{"x_m", g.mount_x}, {"y_m", g.mount_y}, {"pan_rad", g.mount_pan}}}}},
      {"pipeline",
       {{"levels", levels},
        {"low_threshold_px", c.pipeline.low_threshold},
        {"mid_threshold_px", c.pipeline.mid_threshold},
        {"line_rows", c.pipeline.line_rows},
        {"band_rows", c.pipeline.band_rows},
        {"texture_threshold", c.pipeline.texture_threshold},
        {"uniqueness_ratio", c.pipeline.uniqueness_ratio}}}};
  return j.dump(2) + "\n";
}

StereoCalibration calibration_from_json(const std::string& text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw std::runtime_error(fmt::format("calibration: not JSON: {}", e.what()));
  }
  if (field<std::string>(j, "format", "") != "tino-stereo-calibration")
    throw std::runtime_error("calibration: 'format' is not \"tino-stereo-calibration\"");
  if (const int v = field<int>(j, "version", ""); v != 1)
    throw std::runtime_error(fmt::format("calibration: unsupported version {}", v));
  StereoCalibration c;
  const auto image = j.value("image", json::object());
  c.image_width = field<int>(image, "width", "image.");
  c.image_height = field<int>(image, "height", "image.");
  if (c.image_width <= 0 || c.image_height <= 0)
    throw std::runtime_error("calibration: image size must be positive");
  c.left = lens_from(j.value("left_lens", json::object()), "left_lens.");
  c.right = lens_from(j.value("right_lens", json::object()), "right_lens.");
  const auto align = j.value("right_alignment", json::object());
  c.right_alignment.delta_ty = field<double>(align, "delta_ty_px", "right_alignment.");
  c.right_alignment.psi = field<double>(align, "psi_rad", "right_alignment.");
  const auto g = j.value("geometry", json::object());
  c.geometry.focal_px = field<double>(g, "focal_px", "geometry.");
  c.geometry.baseline_m = field<double>(g, "baseline_m", "geometry.");
  c.geometry.centre_x = field<double>(g, "centre_x_px", "geometry.");
  c.geometry.disparity_offset = field<double>(g, "disparity_offset_px", "geometry.");
  c.geometry.min_disparity = field<double>(g, "min_disparity_px", "geometry.");
  const auto mount = g.value("mount", json::object());
  c.geometry.mount_x = field<double>(mount, "x_m", "geometry.mount.");
  c.geometry.mount_y = field<double>(mount, "y_m", "geometry.mount.");
  c.geometry.mount_pan = field<double>(mount, "pan_rad", "geometry.mount.");
  try {
    c.geometry.validate();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(fmt::format("calibration: {}", e.what()));
  }
  const auto p = j.value("pipeline", json::object());
  const auto levels = p.value("levels", json::array());
  if (!levels.is_array() || levels.size() != 3)
    throw std::runtime_error("calibration: 'pipeline.levels' must list 3 levels");
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string where = fmt::format("pipeline.levels[{}].", i);
    c.pipeline.levels[i].num_disparities = field<int>(levels[i], "num_disparities", where);
    c.pipeline.levels[i].block_size = field<int>(levels[i], "block_size", where);
  }
  c.pipeline.low_threshold = field<float>(p, "low_threshold_px", "pipeline.");
  c.pipeline.mid_threshold = field<float>(p, "mid_threshold_px", "pipeline.");
  c.pipeline.line_rows = field<int>(p, "line_rows", "pipeline.");
  c.pipeline.band_rows = field<int>(p, "band_rows", "pipeline.");
  c.pipeline.texture_threshold = field<int>(p, "texture_threshold", "pipeline.");
  c.pipeline.uniqueness_ratio = field<int>(p, "uniqueness_ratio", "pipeline.");
  try {
    c.pipeline.validate();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(fmt::format("calibration: {}", e.what()));
  }
  return c;
}

void write_calibration(const std::filesystem::path& path, const StereoCalibration& c) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(fmt::format("cannot write calibration file '{}'", path.string()));
  out << to_json(c);
  if (!out) throw std::runtime_error(fmt::format("error writing calibration file '{}'", path.string()));
}

StereoCalibration read_calibration(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("cannot open calibration file '{}'", path.string()));
  std::stringstream buffer;
  buffer << in.rdbuf();
  try {
    return calibration_from_json(buffer.str());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(fmt::format("{}: {}", path.string(), e.what()));
  }
}

}  // namespace tino::stereo
