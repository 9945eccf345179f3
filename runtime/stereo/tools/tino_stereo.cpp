// tino-stereo: the stereo pipeline on image files, so that anyone can score it
// with their own tools (the Middlebury way) or with ours.
//   disparity LEFT RIGHT -o OUT.png   the fused map of two rectified grey images,
//                                     16-bit PNG in 1/16 px (StereoBM's convention), 0 = none
//   score DISPARITY.png TRUTH.png     issue 11's criteria for any such map
//   compare LEFT RIGHT TRUTH          the fused map, its levels, the thesis's rule and an
//                                     oracle against one 64-disparity StereoBM run
// Exit codes: 0 done, 1 bad input (unreadable, not grey, sizes), 2 bad command line.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "stereo/disparity_score.hpp"
#include "stereo/fusion.hpp"
#include "stereo/multires.hpp"

using namespace tino::stereo;

namespace {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

cv::Mat read_image(const std::string& path) {
  cv::Mat img = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (img.empty()) throw InputError(fmt::format("cannot read image '{}'", path));
  return img;
}

cv::Mat read_grey(const std::string& path) {
  cv::Mat img = read_image(path);
  if (img.channels() != 1)
    throw InputError(fmt::format("'{}' is not a grey image ({} channels): give rectified grey images", path,
                                 img.channels()));
  if (img.depth() != CV_8U) throw InputError(fmt::format("'{}' is not an 8-bit image", path));
  return img;
}

/// A map of disparities (single channel, 8 or 16 bits) times `scale`; 0 = none.
cv::Mat read_disparities(const std::string& path, double scale) {
  const cv::Mat img = read_image(path);
  if (img.channels() != 1 || (img.depth() != CV_8U && img.depth() != CV_16U))
    throw InputError(fmt::format("'{}' is not a single-channel 8- or 16-bit disparity image", path));
  cv::Mat out(img.size(), CV_32F);
  for (int r = 0; r < img.rows; ++r)
    for (int c = 0; c < img.cols; ++c) {
      const double v = img.depth() == CV_8U ? img.at<uchar>(r, c) : img.at<uint16_t>(r, c);
      out.at<float>(r, c) = v == 0 ? kInvalid : static_cast<float>(v * scale);
    }
  return out;
}

struct Pair {
  cv::Mat left, right;
  int width;  ///< the images' own width; they are padded on the right to a multiple of 4
};

Pair read_pair(const std::string& left_path, const std::string& right_path, const MultiresParams& params) {
  Pair p{read_grey(left_path), read_grey(right_path), 0};
  if (p.left.size() != p.right.size())
    throw InputError(fmt::format("'{}' is {}x{} but '{}' is {}x{}: a rectified pair has one size", left_path,
                                 p.left.cols, p.left.rows, right_path, p.right.cols, p.right.rows));
  p.width = p.left.cols;
  if (p.width < params.smallest_width() || p.left.rows < params.levels[2].block_size)
    throw InputError(fmt::format("the images are {}x{}: these levels need at least {} columns and {} rows",
                                 p.left.cols, p.left.rows, params.smallest_width(), params.levels[2].block_size));
  if (const int pad = (4 - p.width % 4) % 4; pad > 0) {  // the pyramid halves twice
    cv::copyMakeBorder(p.left, p.left, 0, 0, 0, pad, cv::BORDER_REPLICATE);
    cv::copyMakeBorder(p.right, p.right, 0, 0, 0, pad, cv::BORDER_REPLICATE);
  }
  return p;
}

cv::Mat crop(const cv::Mat& map, int width) { return map(cv::Rect(0, 0, width, map.rows)).clone(); }

// --- disparity ---------------------------------------------------------------

void write_disparity_png(const cv::Mat& disparity, const std::string& path) {
  cv::Mat out(disparity.size(), CV_16U);
  for (int r = 0; r < disparity.rows; ++r)
    for (int c = 0; c < disparity.cols; ++c) {
      const float d = disparity.at<float>(r, c);
      out.at<uint16_t>(r, c) = is_valid(d) && d > 0.0f ? static_cast<uint16_t>(std::lround(d * 16.0f)) : 0;
    }
  bool written = false;
  try {
    written = cv::imwrite(path, out);
  } catch (const cv::Exception& e) {
    throw InputError(fmt::format("cannot write '{}': {}", path, e.err));
  }
  if (!written) throw InputError(fmt::format("cannot write '{}' (a .png name is needed)", path));
}

// --- score and compare -----------------------------------------------------------

std::string pct(double share) { return fmt::format("{:5.1f}", 100.0 * share); }

void print_score_header() {
  fmt::print("{:<34} | {:^37} | {:^13} | {:^25} | {:^19}\n", "", "A1 correct coverage %", "A2 gross %",
             "A3 bad at the level's res %", "lines within 5% %");
  fmt::print("{:<34} | {:>5} {:>6} {:>5} {:>5} {:>5} {:>5} | {:>5} {:>6} | {:>5} {:>5} {:>5} {:>5} | {:>5} {:>5} "
             "{:>5}\n",
             "map", "all", "c>=68", "far", "mid", "near", "dens", "all", "near", "all", "far", "mid", "near", "far",
             "mid", "near");
}

void print_score_row(const std::string& name, const cv::Mat& map, const cv::Mat& truth) {
  const ScoreParams bands = ScoreParams::for_width(map.cols);
  const DisparityScore s = score_disparity(map, truth, bands);
  const DisparityScore l = score_range_lines(map, truth, bands);
  const auto& far = s.band(DisparityBand::far);
  const auto& mid = s.band(DisparityBand::mid);
  const auto& near = s.band(DisparityBand::near);
  fmt::print("{:<34} | {} {:>6} {} {} {} {} | {} {:>6} | {} {} {} {} | {} {} {}\n", name, pct(s.all.coverage()),
             pct(s.inner.coverage()), pct(far.coverage()), pct(mid.coverage()), pct(near.coverage()),
             pct(s.all.density()), pct(s.all.gross_rate()), pct(near.gross_rate()), pct(s.all.bad_rate()),
             pct(far.bad_rate()), pct(mid.bad_rate()), pct(near.bad_rate()),
             pct(l.band(DisparityBand::far).coverage()), pct(l.band(DisparityBand::mid).coverage()),
             pct(l.band(DisparityBand::near).coverage()));
}

void check_truth_size(const cv::Mat& truth, const cv::Mat& map, const std::string& path) {
  if (truth.size() != map.size())
    throw InputError(fmt::format("the truth '{}' is {}x{}, the map {}x{}", path, truth.cols, truth.rows, map.cols,
                                 map.rows));
}

// Takes, per pixel, the level responsible for the pixel's true band: what the
// issue calls the band oracle, the reachable bound of a fusion rule.
cv::Mat band_oracle(const std::array<cv::Mat, 3>& full_width_levels, const cv::Mat& truth, const ScoreParams& bands) {
  cv::Mat out(truth.size(), CV_32F, cv::Scalar(kInvalid));
  for (int r = 0; r < truth.rows; ++r)
    for (int c = 0; c < truth.cols; ++c)
      if (const float t = truth.at<float>(r, c); is_valid(t))
        out.at<float>(r, c) = full_width_levels[static_cast<int>(bands.band_of(t))].at<float>(r, c);
  return out;
}

void verdicts(const cv::Mat& fused, const cv::Mat& single, const cv::Mat& truth) {
  const ScoreParams bands = ScoreParams::for_width(fused.cols);
  const DisparityScore f = score_disparity(fused, truth, bands), s = score_disparity(single, truth, bands);
  const auto& near = f.band(DisparityBand::near);
  const auto line = [](const char* what, double ours, const char* op, double bound) {
    const bool met = std::string(op) == ">=" ? ours >= bound : ours <= bound;
    fmt::print("  {:<46} {:6.2f} {} {:6.2f}  {}\n", what, 100 * ours, op, 100 * bound, met ? "met" : "NOT met");
  };
  fmt::print("\ncriteria of issue 11, fused against single:\n");
  line("A1 coverage, all >= single", f.all.coverage(), ">=", s.all.coverage());
  line("A1 coverage, columns >= 68 >= single - 2", f.inner.coverage(), ">=", s.inner.coverage() - 0.02);
  line("A1 coverage, near >= 50%", near.coverage(), ">=", 0.50);
  line("A2 gross, all <= single + 2", f.all.gross_rate(), "<=", s.all.gross_rate() + 0.02);
  line("A2 gross, near <= 12%", near.gross_rate(), "<=", 0.12);
  line("A3 bad, all <= 1.25 x single", f.all.bad_rate(), "<=", 1.25 * s.all.bad_rate());
}

void compare(const std::string& left, const std::string& right, const std::string& truth_path, double truth_scale) {
  const MultiresParams params;
  const Pair pair = read_pair(left, right, params);
  const cv::Mat truth = read_disparities(truth_path, truth_scale);
  if (truth.size() != cv::Size(pair.width, pair.left.rows))
    throw InputError(fmt::format("the truth '{}' is {}x{}, the images {}x{}", truth_path, truth.cols, truth.rows,
                                 pair.width, pair.left.rows));
  const MultiresResult result = MultiresStereo(params).compute(pair.left, pair.right);
  MultiresParams thesis = params;
  thesis.fusion.rule = FusionRule::thresholds;
  const cv::Mat by_thresholds = MultiresStereo(thesis).compute(pair.left, pair.right).fused;
  MultiresParams single_params = params;  // the same texture, uniqueness and filters
  single_params.matcher = MultiresParams::Matcher::stereo_bm;
  const cv::Mat single =
      match_stereo_bm(pair.left, pair.right, {params.largest_disparity(), params.levels[0].block_size}, single_params);
  std::array<cv::Mat, 3> levels;
  for (int k = 0; k < 3; ++k) levels[k] = crop(to_full_width(result.level_maps[k], k, pair.left.cols), pair.width);

  fmt::print("{}x{}, levels {}/{}/{} (blocks {}/{}/{}), texture {}, uniqueness {}; bands at this width: far < {:.1f}, "
             "near >= {:.1f} px\n\n",
             pair.width, pair.left.rows, params.levels[0].num_disparities, params.levels[1].num_disparities,
             params.levels[2].num_disparities, params.levels[0].block_size, params.levels[1].block_size,
             params.levels[2].block_size, params.texture_threshold, params.uniqueness_ratio,
             ScoreParams::for_width(pair.width).mid_from, ScoreParams::for_width(pair.width).near_from);
  print_score_header();
  const cv::Mat fused = crop(result.fused, pair.width), single_cropped = crop(single, pair.width);
  print_score_row(fmt::format("single StereoBM {}", params.largest_disparity()), single_cropped, truth);
  print_score_row("fused, consistency rule (default)", fused, truth);
  print_score_row("fused, thesis thresholds", crop(by_thresholds, pair.width), truth);
  for (int k = 0; k < 3; ++k) print_score_row(fmt::format("level {} alone", k), levels[k], truth);
  print_score_row("band oracle (uses the truth)", band_oracle(levels, truth, ScoreParams::for_width(pair.width)),
                  truth);
  verdicts(fused, single_cropped, truth);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Tino's multiresolution stereo on image files (thesis section 7.2, docs/stereo.md)"};
  app.require_subcommand(1);

  std::string left, right, output, disparity_path, truth_path;
  std::string fusion = "consistency";
  double truth_scale = 1.0, disparity_scale = 1.0 / 16.0;
  const std::map<std::string, FusionRule> rules{{"consistency", FusionRule::consistency},
                                                {"thresholds", FusionRule::thresholds}};

  auto* disparity = app.add_subcommand("disparity", "the fused disparity of a rectified grey pair as a 16-bit PNG");
  disparity->add_option("left", left, "left image (grey, rectified)")->required();
  disparity->add_option("right", right, "right image (grey, rectified, same size)")->required();
  disparity->add_option("-o,--output", output, "output .png: disparities in 1/16 px, 0 = none")->required();
  disparity->add_option("--fusion", fusion, "fusion rule")->check(CLI::IsMember({"consistency", "thresholds"}))
      ->capture_default_str();

  auto* score = app.add_subcommand("score", "issue 11's criteria (A1-A3 per band, range lines) for a disparity map");
  score->add_option("disparity", disparity_path, "disparity image (8 or 16 bits, 0 = none)")->required();
  score->add_option("truth", truth_path, "ground truth image (8 or 16 bits, 0 = unknown)")->required();
  score->add_option("--disparity-scale", disparity_scale, "pixels per unit of the disparity image")
      ->capture_default_str();
  score->add_option("--truth-scale", truth_scale,
                    "pixels of the scored map per unit of the truth (aloe at 320 wide: 320/1282 = 0.24961)")
      ->capture_default_str();

  auto* cmp = app.add_subcommand("compare", "the fused map, its levels and rules against one 64-disparity StereoBM run");
  cmp->add_option("left", left, "left image (grey, rectified)")->required();
  cmp->add_option("right", right, "right image (grey, rectified, same size)")->required();
  cmp->add_option("truth", truth_path, "ground truth image (8 or 16 bits, 0 = unknown)")->required();
  cmp->add_option("--truth-scale", truth_scale, "pixels of the images per unit of the truth")->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  cv::setNumThreads(1);
  try {
    if (*disparity) {
      MultiresParams params;
      params.fusion.rule = rules.at(fusion);
      const Pair pair = read_pair(left, right, params);
      write_disparity_png(crop(MultiresStereo(params).compute(pair.left, pair.right).fused, pair.width), output);
    } else if (*score) {
      const cv::Mat map = read_disparities(disparity_path, disparity_scale);
      const cv::Mat truth = read_disparities(truth_path, truth_scale);
      check_truth_size(truth, map, truth_path);
      print_score_header();
      print_score_row(disparity_path, map, truth);
    } else if (*cmp) {
      compare(left, right, truth_path, truth_scale);
    }
  } catch (const std::exception& e) {  // InputError, and the pipeline's std::invalid_argument
    fmt::print(stderr, "tino-stereo: error: {}\n", e.what());
    return 1;
  }
  return 0;
}
