// The multiresolution pipeline on the Middlebury aloe pair at 320 wide,
// against one 64-disparity StereoBM run with the same matcher settings and
// filters, by the criteria of issue 11, section 3 (docs/stereo.md). The
// figures are printed in the CTest log; `tino-stereo compare` prints the full table.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include "stereo/disparity_score.hpp"
#include "stereo/multires.hpp"
#include "aloe_score.hpp"
#include "test_data.hpp"

using namespace tino::stereo;
using tino::stereo::testing::aloe_truth;
using tino::stereo::testing::load_grey;

namespace {

std::string figures(const DisparityScore& s) {
  const auto pct = [](double v) { return 100.0 * v; };
  return fmt::format(
      "A1 {:.2f}% (columns >= 68: {:.2f}%; far {:.1f} mid {:.1f} near {:.1f}), A2 {:.2f}% (near {:.1f}), "
      "A3 {:.2f}% (far {:.1f} mid {:.1f} near {:.1f})",
      pct(s.all.coverage()), pct(s.inner.coverage()), pct(s.band(DisparityBand::far).coverage()),
      pct(s.band(DisparityBand::mid).coverage()), pct(s.band(DisparityBand::near).coverage()),
      pct(s.all.gross_rate()), pct(s.band(DisparityBand::near).gross_rate()), pct(s.all.bad_rate()),
      pct(s.band(DisparityBand::far).bad_rate()), pct(s.band(DisparityBand::mid).bad_rate()),
      pct(s.band(DisparityBand::near).bad_rate()));
}

}  // namespace

TEST_CASE("aloe 320 wide: the fused map meets A1-A3 against one 64-disparity StereoBM run") {
  const cv::Mat left = load_grey("aloeL_320.png"), right = load_grey("aloeR_320.png");
  const cv::Mat truth = aloe_truth();
  REQUIRE(left.size() == truth.size());
  const MultiresParams params;  // the defaults the robot runs
  const MultiresResult result = MultiresStereo(params).compute(left, right);
  MultiresParams single_params = params;  // the same texture, uniqueness and filters
  single_params.matcher = MultiresParams::Matcher::stereo_bm;
  const cv::Mat single = match_stereo_bm(left, right, {64, params.levels[0].block_size}, single_params);

  const ScoreParams bands = ScoreParams::for_width(left.cols);
  const DisparityScore fused = score_disparity(result.fused, truth, bands);
  const DisparityScore wide = score_disparity(single, truth, bands);
  MESSAGE("single StereoBM 64: " << figures(wide));
  MESSAGE("fused (default):    " << figures(fused));

  // A1: correct coverage.
  CHECK(fused.all.coverage() >= wide.all.coverage());
  CHECK(fused.inner.coverage() >= wide.inner.coverage() - 0.02);
  CHECK(fused.band(DisparityBand::near).coverage() >= 0.50);
  // A2: gross errors in range.
  CHECK(fused.all.gross_rate() <= wide.all.gross_rate() + 0.02);
  CHECK(fused.band(DisparityBand::near).gross_rate() <= 0.12);
  // A3: bad rate at each level's own resolution.
  CHECK(fused.all.bad_rate() <= 1.25 * wide.all.bad_rate());

  // The thesis's threshold rule on the same levels misses A2 and A3: what the
  // consistency rule is for (kept so that a change to it shows in the log).
  MultiresParams thesis = params;
  thesis.fusion.rule = FusionRule::thresholds;
  const DisparityScore by_thresholds = score_disparity(MultiresStereo(thesis).compute(left, right).fused, truth, bands);
  MESSAGE("fused (thresholds): " << figures(by_thresholds));
  CHECK(by_thresholds.all.gross_rate() > fused.all.gross_rate());
}

TEST_CASE("aloe range lines: the share of columns within 5% of the true range") {
  const cv::Mat left = load_grey("aloeL_320.png"), right = load_grey("aloeR_320.png");
  const cv::Mat truth = aloe_truth();
  const MultiresParams params;
  const MultiresResult result = MultiresStereo(params).compute(left, right);
  MultiresParams single_params = params;
  single_params.matcher = MultiresParams::Matcher::stereo_bm;
  const cv::Mat single = match_stereo_bm(left, right, {64, params.levels[0].block_size}, single_params);
  const ScoreParams bands = ScoreParams::for_width(left.cols);
  const DisparityScore fused = score_range_lines(result.fused, truth, bands);
  const DisparityScore wide = score_range_lines(single, truth, bands);
  for (const auto band : kDisparityBands)
    MESSAGE(fmt::format("lines, {}: fused {:.1f}%, single {:.1f}%", band_name(band), 100 * fused.band(band).coverage(),
                        100 * wide.band(band).coverage()));
  // Reported, not a criterion of the issue; guarded against regressions:
  // more columns right overall (the single run is blind in its first 67 columns).
  CHECK(fused.all.coverage() > wide.all.coverage());
  CHECK(fused.band(DisparityBand::near).coverage() > 0.55);
}
