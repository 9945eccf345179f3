// tino-stereo as a user runs it: the disparity PNG is the pipeline's fused map
// at the images' width, scores come back, bad images are refused with a reason.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "stereo/multires.hpp"
#include "support/run_command.hpp"
#include "test_data.hpp"

using namespace tino::stereo;
using tino::stereo::testing::data_path;
using tino::stereo::testing::load_grey;
using tino::test::run_command;

namespace {

const std::string kTool = TINO_STEREO_PATH;

std::filesystem::path scratch() {
  const auto dir = std::filesystem::path(TINO_BINARY_DIR) / "tests" / "stereo" / "tino_stereo_scratch";
  std::filesystem::create_directories(dir);
  return dir;
}

// fmt rather than "'" + s + "'", which trips GCC 12's false -Wrestrict warning.
std::string quoted(const std::filesystem::path& p) { return fmt::format("'{}'", p.string()); }

// Values written in 1/16 px against the map computed here; counts mismatches.
int mismatches(const cv::Mat& png, const cv::Mat& fused) {
  int bad = 0;
  for (int r = 0; r < png.rows; ++r)
    for (int c = 0; c < png.cols; ++c) {
      const float d = fused.at<float>(r, c);
      const int expected = is_valid(d) && d > 0.0f ? static_cast<int>(std::lround(d * 16.0f)) : 0;
      bad += png.at<uint16_t>(r, c) != expected;
    }
  return bad;
}

}  // namespace

TEST_CASE("tino-stereo disparity writes the fused map as a 16-bit PNG in 1/16 px") {
  const auto out = scratch() / "aloe_disparity.png";
  std::filesystem::remove(out);
  const auto run = run_command(kTool + " disparity " + data_path("aloeL_320.png") + " " + data_path("aloeR_320.png") +
                               " -o " + quoted(out));
  INFO(run.output);
  REQUIRE(run.code == 0);
  const cv::Mat png = cv::imread(out.string(), cv::IMREAD_UNCHANGED);
  REQUIRE(png.type() == CV_16UC1);
  REQUIRE(png.size() == cv::Size(320, 277));
  const cv::Mat fused = MultiresStereo().compute(load_grey("aloeL_320.png"), load_grey("aloeR_320.png")).fused;
  CHECK(mismatches(png, fused) == 0);
  CHECK(cv::countNonZero(png) > png.total() / 2);

  // Scored by the tool itself, the PNG gives the criteria of the in-memory map.
  const auto scored = run_command(kTool + " score " + quoted(out) + " " + data_path("aloeGT_320.png") +
                                  " --truth-scale 0.249610");
  INFO(scored.output);
  CHECK(scored.code == 0);
  CHECK(scored.output.find(" 67.4 ") != std::string::npos);  // A1 overall, as test_multires_aloe measures it
}

TEST_CASE("tino-stereo disparity keeps a width that is not a multiple of 4") {
  const auto dir = scratch();
  const cv::Rect part(0, 0, 318, 120);
  cv::imwrite((dir / "l318.png").string(), load_grey("aloeL_320.png")(part));
  cv::imwrite((dir / "r318.png").string(), load_grey("aloeR_320.png")(part));
  const auto run = run_command(kTool + " disparity " + quoted(dir / "l318.png") + " " + quoted(dir / "r318.png") +
                               " -o " + quoted(dir / "d318.png"));
  INFO(run.output);
  REQUIRE(run.code == 0);
  CHECK(cv::imread((dir / "d318.png").string(), cv::IMREAD_UNCHANGED).size() == cv::Size(318, 120));
}

TEST_CASE("tino-stereo refuses bad images and command lines with a reason") {
  const auto dir = scratch();
  const std::string left = data_path("aloeL_320.png"), right = data_path("aloeR_320.png");
  cv::Mat colour;
  cv::cvtColor(load_grey("aloeL_320.png"), colour, cv::COLOR_GRAY2BGR);
  cv::imwrite((dir / "colour.png").string(), colour);
  cv::imwrite((dir / "small.png").string(), load_grey("aloeL_320.png")(cv::Rect(0, 0, 100, 100)));
  cv::imwrite((dir / "narrow.png").string(), load_grey("aloeL_320.png")(cv::Rect(0, 0, 64, 277)));
  std::filesystem::remove(dir / "never.png");
  struct Case {
    std::string arguments, says;
    int code;
  };
  const Case cases[] = {
      {"disparity /nonexistent/l.png " + right + " -o " + quoted(dir / "never.png"), "cannot read image", 1},
      {"disparity " + quoted(dir / "colour.png") + " " + right + " -o " + quoted(dir / "never.png"),
       "is not a grey image", 1},
      {"disparity " + left + " " + quoted(dir / "small.png") + " -o " + quoted(dir / "never.png"), "one size", 1},
      {"disparity " + quoted(dir / "narrow.png") + " " + quoted(dir / "narrow.png") + " -o " +
           quoted(dir / "never.png"),
       "at least", 1},
      {"disparity " + left + " " + right + " -o /nonexistent/dir/out.png", "cannot write", 1},
      {"disparity " + left + " " + right + " -o " + quoted(dir / "out.txt"), "cannot write", 1},
      {"disparity " + left + " " + right, "--output is required", 2},
      {"disparity " + left + " " + right + " -o " + quoted(dir / "never.png") + " --fusion median", "fusion", 2},
      {"score " + left + " " + quoted(dir / "small.png"), "the truth", 1},
      {"compare " + left + " " + right + " " + quoted(dir / "small.png"), "the truth", 1},
      {"", "subcommand", 2},
  };
  for (const auto& c : cases) {
    const auto run = run_command(kTool + " " + c.arguments);
    INFO(c.arguments, "\n", run.output);
    CHECK(run.code == c.code);
    CHECK(run.output.find(c.says) != std::string::npos);
  }
  CHECK_FALSE(std::filesystem::exists(dir / "never.png"));
}
