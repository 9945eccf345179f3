#include "stereo/calibration_file.hpp"

#include <cmath>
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

const json& member(const json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key))
    throw std::runtime_error(fmt::format("calibration: missing '{}{}'", where, key));
  return j.at(key);
}

// Numbers are range-checked here: converting an out-of-range double to int or
// float is undefined behaviour, and a calibration file is user input.
double number(const json& j, const char* key, const std::string& where) {
  const json& v = member(j, key, where);
  if (!v.is_number()) throw std::runtime_error(fmt::format("calibration: '{}{}' must be a number", where, key));
  const double d = v.get<double>();
  if (!std::isfinite(d) || std::abs(d) > 1e9)
    throw std::runtime_error(fmt::format("calibration: '{}{}' is out of range", where, key));
  return d;
}

int integer(const json& j, const char* key, const std::string& where) {
  const double d = number(j, key, where);
  if (d != std::floor(d) || std::abs(d) > 1e6)
    throw std::runtime_error(fmt::format("calibration: '{}{}' must be an integer below 1e6", where, key));
  return static_cast<int>(d);
}

std::string text(const json& j, const char* key, const std::string& where) {
  const json& v = member(j, key, where);
  if (!v.is_string()) throw std::runtime_error(fmt::format("calibration: '{}{}' must be a string", where, key));
  return v.get<std::string>();
}

const json& object(const json& j, const char* key, const std::string& where) {
  const json& v = member(j, key, where);
  if (!v.is_object()) throw std::runtime_error(fmt::format("calibration: '{}{}' must be an object", where, key));
  return v;
}

LensParams lens_from(const json& j, const std::string& where) {
  LensParams l;
  l.k1 = number(j, "k1", where);
  l.ox = number(j, "ox", where);
  l.oy = number(j, "oy", where);
  l.width = integer(j, "width", where);
  l.height = integer(j, "height", where);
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
        {"fusion", c.pipeline.fusion.rule == FusionRule::consistency ? "consistency" : "thresholds"},
        {"fine_agreement_px", c.pipeline.fusion.fine_agreement},
        {"coarse_agreement_px", c.pipeline.fusion.coarse_agreement},
        {"low_threshold_px", c.pipeline.fusion.low_threshold},
        {"mid_threshold_px", c.pipeline.fusion.mid_threshold},
        {"line_rows", c.pipeline.line_rows},
        {"band_rows", c.pipeline.band_rows},
        {"texture_threshold", c.pipeline.texture_threshold},
        {"uniqueness_ratio", c.pipeline.uniqueness_ratio},
        {"matcher", c.pipeline.matcher == MultiresParams::Matcher::sad ? "sad" : "stereo_bm"},
        {"reject_range_end", c.pipeline.reject_range_end}}}};
  return j.dump(2) + "\n";
}

StereoCalibration calibration_from_json(const std::string& input) {
  json j;
  try {
    j = json::parse(input);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for numbers like 9E99999
    throw std::runtime_error(fmt::format("calibration: not JSON: {}", e.what()));
  }
  if (text(j, "format", "") != "tino-stereo-calibration")
    throw std::runtime_error("calibration: 'format' is not \"tino-stereo-calibration\"");
  if (const int v = integer(j, "version", ""); v != 1)
    throw std::runtime_error(fmt::format("calibration: unsupported version {}", v));
  StereoCalibration c;
  const json& image = object(j, "image", "");
  c.image_width = integer(image, "width", "image.");
  c.image_height = integer(image, "height", "image.");
  if (c.image_width <= 0 || c.image_height <= 0)
    throw std::runtime_error("calibration: image size must be positive");
  c.left = lens_from(object(j, "left_lens", ""), "left_lens.");
  c.right = lens_from(object(j, "right_lens", ""), "right_lens.");
  const json& align = object(j, "right_alignment", "");
  c.right_alignment.delta_ty = number(align, "delta_ty_px", "right_alignment.");
  c.right_alignment.psi = number(align, "psi_rad", "right_alignment.");
  const json& g = object(j, "geometry", "");
  c.geometry.focal_px = number(g, "focal_px", "geometry.");
  c.geometry.baseline_m = number(g, "baseline_m", "geometry.");
  c.geometry.centre_x = number(g, "centre_x_px", "geometry.");
  c.geometry.disparity_offset = number(g, "disparity_offset_px", "geometry.");
  c.geometry.min_disparity = number(g, "min_disparity_px", "geometry.");
  const json& mount = object(g, "mount", "geometry.");
  c.geometry.mount_x = number(mount, "x_m", "geometry.mount.");
  c.geometry.mount_y = number(mount, "y_m", "geometry.mount.");
  c.geometry.mount_pan = number(mount, "pan_rad", "geometry.mount.");
  try {
    c.geometry.validate();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(fmt::format("calibration: {}", e.what()));
  }
  const json& p = object(j, "pipeline", "");
  const json& levels = member(p, "levels", "pipeline.");
  if (!levels.is_array() || levels.size() != 3)
    throw std::runtime_error("calibration: 'pipeline.levels' must list 3 levels");
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string where = fmt::format("pipeline.levels[{}].", i);
    c.pipeline.levels[i].num_disparities = integer(levels[i], "num_disparities", where);
    c.pipeline.levels[i].block_size = integer(levels[i], "block_size", where);
  }
  c.pipeline.fusion.low_threshold = static_cast<float>(number(p, "low_threshold_px", "pipeline."));
  c.pipeline.fusion.mid_threshold = static_cast<float>(number(p, "mid_threshold_px", "pipeline."));
  c.pipeline.line_rows = integer(p, "line_rows", "pipeline.");
  c.pipeline.band_rows = integer(p, "band_rows", "pipeline.");
  c.pipeline.texture_threshold = integer(p, "texture_threshold", "pipeline.");
  c.pipeline.uniqueness_ratio = integer(p, "uniqueness_ratio", "pipeline.");
  // Optional (absent in files written before they existed): the defaults of MultiresParams,
  // so an older file gets the consistency fusion with its own levels.
  if (p.contains("matcher")) {
    const std::string m = text(p, "matcher", "pipeline.");
    if (m == "sad")
      c.pipeline.matcher = MultiresParams::Matcher::sad;
    else if (m == "stereo_bm")
      c.pipeline.matcher = MultiresParams::Matcher::stereo_bm;
    else
      throw std::runtime_error(fmt::format("calibration: 'pipeline.matcher' is '{}', not 'stereo_bm' or 'sad'", m));
  }
  if (p.contains("fusion")) {
    const std::string rule = text(p, "fusion", "pipeline.");
    if (rule == "consistency")
      c.pipeline.fusion.rule = FusionRule::consistency;
    else if (rule == "thresholds")
      c.pipeline.fusion.rule = FusionRule::thresholds;
    else
      throw std::runtime_error(
          fmt::format("calibration: 'pipeline.fusion' is '{}', not 'consistency' or 'thresholds'", rule));
  }
  if (p.contains("fine_agreement_px"))
    c.pipeline.fusion.fine_agreement = static_cast<float>(number(p, "fine_agreement_px", "pipeline."));
  if (p.contains("coarse_agreement_px"))
    c.pipeline.fusion.coarse_agreement = static_cast<float>(number(p, "coarse_agreement_px", "pipeline."));
  if (p.contains("reject_range_end")) {
    if (!p.at("reject_range_end").is_boolean())
      throw std::runtime_error("calibration: 'pipeline.reject_range_end' must be true or false");
    c.pipeline.reject_range_end = p.at("reject_range_end").get<bool>();
  }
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
