// Speed of the multiresolution pipeline, measured as issue 11 section 4 asks
// (not a test: it prints, and says which criterion is met):
//  - 320x120 rendered frames, and the middle 24-row band the line is sampled from;
//  - cv::setNumThreads(1); every contender keeps its objects and buffers;
//  - the contenders are interleaved call by call, 3 warm-up and 300 timed calls
//    each, every call timed by its thread's CPU clock (CLOCK_THREAD_CPUTIME_ID,
//    so that another engineer's load on this shared machine does not count);
//  - median and 95th percentile per contender; the whole run 3 times, each ratio
//    reported as its min to max over the runs;
//  - the fused pipeline is timed whole: halving, all levels, fusion and line
//    sampling. The single runs are timed with their line sampling too, so that
//    every contender delivers the same thing, a disparity line.
// B1: fused >= 1.0x the single StereoBM-64 run (frame and band, all runs), and
//     >= 0.9x the single 64-disparity run of its own matcher (SAD).
// B2: fused <= 2.0x its level 0 alone.
// B3: one range line from the band (rectification, three levels, fusion,
//     triangulation) <= 0.5 ms median and <= 1 ms 95th percentile.
#include <algorithm>
#include <cmath>
#include <ctime>
#include <fmt/format.h>
#include <functional>
#include <memory>
#include <opencv2/core/utility.hpp>
#include <string>
#include <vector>

#include "stereo/disparity_score.hpp"
#include "stereo/multires.hpp"
#include "stereo/range_sensor.hpp"
#include "stereo/synthetic_scene.hpp"

using namespace tino::stereo;

namespace {

constexpr int kBandRows = 24;
constexpr int kWarmUpCalls = 3;
constexpr int kTimedCalls = 300;
constexpr int kRuns = 3;

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Frame {
  StereoFrame pair;
  cv::Mat truth;  ///< CV_32F per pixel (a wall's disparity is the same down a column), NaN = none
};

std::vector<Frame> make_frames(const SyntheticCamera& cam) {
  std::vector<Frame> frames;
  auto add = [&](const SyntheticScene& scene, Pose2D pose) {
    Frame f{render_stereo(scene, cam, pose), cv::Mat(cam.height, cam.width, CV_32F)};
    for (int c = 0; c < cam.width; ++c) {
      const auto z = true_depth(scene, cam, pose, c);
      f.truth.col(c).setTo(z ? cam.baseline_m * cam.focal_px / *z : std::nan(""));
    }
    frames.push_back(std::move(f));
  };
  // Near and far structure: doorways at 0.6..2.5 m, corridors seen obliquely, a box at 0.45 m.
  add(doorway_scene(0.6, 0.9, 0.1, true), {});
  add(doorway_scene(1.2, 0.9, -0.2, false), {});
  add(doorway_scene(2.5, 1.0, 0.0, true), {});
  add(corridor_scene(1.8, 0.0, 0.1), {0, 0, 0.5});
  add(corridor_scene(1.8, 0.0, 0.1), {0, 0, 1.2});
  add(corridor_scene(2.4, 0.2, -0.3), {0, 0, -0.9});
  SyntheticScene box;
  box.walls.push_back({{3.0, 3.0}, {3.0, -3.0}, 31, 1.0});
  box.walls.push_back({{0.45, 0.15}, {0.45, -0.25}, 32, 0.9});
  add(box, {});
  return frames;
}

/// One thing being timed: `run` does one call on a frame and returns the length
/// of what it produced (checked, so that the work cannot be optimised away).
struct Contender {
  std::string name;
  std::function<std::size_t(const StereoFrame&)> run;
  std::vector<double> seconds;
  double median() const { return seconds[seconds.size() / 2]; }
  double p95() const { return seconds[seconds.size() * 95 / 100]; }
};

cv::Rect band_of(const cv::Mat& image) { return {0, (image.rows - kBandRows) / 2, image.cols, kBandRows}; }

auto fused(MultiresParams p, bool band) {
  p.band_rows = band ? kBandRows : 0;  // the pipeline crops the band itself
  return [ms = std::make_shared<MultiresStereo>(p), out = std::make_shared<MultiresResult>()](const StereoFrame& f) {
    ms->compute_into(f.left, f.right, *out);
    return out->fused_line.disparity.size();
  };
}

auto single(LevelParams level, const MultiresParams& p, bool band) {
  return [bm = std::make_shared<BlockMatcher>(level, p), out = std::make_shared<cv::Mat>(), band,
          rows = p.line_rows](const StereoFrame& f) {
    if (band)
      bm->compute(f.left(band_of(f.left)), f.right(band_of(f.right)), *out);
    else
      bm->compute(f.left, f.right, *out);
    return sample_line(*out, rows).disparity.size();
  };
}

auto level_zero(const MultiresParams& p, bool band) {  // the matcher alone: no line
  return [bm = std::make_shared<BlockMatcher>(p.levels[0], p), out = std::make_shared<cv::Mat>(),
          band](const StereoFrame& f) {
    if (band)
      bm->compute(f.left(band_of(f.left)), f.right(band_of(f.right)), *out);
    else
      bm->compute(f.left, f.right, *out);
    return static_cast<std::size_t>(out->cols);
  };
}

auto range_line(const SyntheticCamera& cam, const MultiresParams& p) {
  StereoCalibration c;
  c.left = {0.08, cam.cx(), cam.cy(), cam.width, cam.height};  // rectification does real work
  c.right = c.left;
  c.geometry.focal_px = cam.focal_px;
  c.geometry.baseline_m = cam.baseline_m;
  c.geometry.centre_x = cam.cx();
  c.pipeline = p;
  c.pipeline.band_rows = kBandRows;  // only the band is rectified and matched
  return [sensor = std::make_shared<StereoRangeSensor>(c)](const StereoFrame& f) {
    return sensor->process(f).range.samples.size();
  };
}

std::vector<Contender> make_contenders(const SyntheticCamera& cam) {
  const MultiresParams sad;  // the defaults: SAD levels 16/32/16
  MultiresParams bm = sad;
  bm.matcher = MultiresParams::Matcher::stereo_bm;
  const LevelParams wide{64, sad.levels[0].block_size};
  std::vector<Contender> c;
  for (const bool band : {false, true}) {
    const std::string where = band ? "band" : "frame";
    c.push_back({"fused SAD levels, " + where, fused(sad, band), {}});
    c.push_back({"fused StereoBM levels, " + where, fused(bm, band), {}});
    c.push_back({"level 0 alone (SAD), " + where, level_zero(sad, band), {}});
    c.push_back({"level 0 alone (StereoBM), " + where, level_zero(bm, band), {}});
    c.push_back({"single StereoBM 64, " + where, single(wide, bm, band), {}});
    c.push_back({"single SAD 64, " + where, single(wide, sad, band), {}});
  }
  c.push_back({"range line from the band (SAD)", range_line(cam, sad), {}});
  c.push_back({"range line from the band (StereoBM)", range_line(cam, bm), {}});
  return c;
}

enum Index : std::size_t {
  kFusedFrame, kFusedBmFrame, kLevel0Frame, kLevel0BmFrame, kBmFrame, kSadFrame,
  kFusedBand, kFusedBmBand, kLevel0Band, kLevel0BmBand, kBmBand, kSadBand,
  kLine, kLineBm
};

struct RunFigures {
  std::vector<Contender> contenders;
};

RunFigures timed_run(const SyntheticCamera& cam, const std::vector<Frame>& frames) {
  RunFigures run{make_contenders(cam)};
  for (int call = 0; call < kWarmUpCalls + kTimedCalls; ++call) {
    const StereoFrame& frame = frames[static_cast<std::size_t>(call) % frames.size()].pair;
    for (auto& c : run.contenders) {
      const double t0 = thread_cpu_seconds();
      const std::size_t produced = c.run(frame);
      const double t1 = thread_cpu_seconds();
      if (produced == 0) throw std::runtime_error(c.name + " produced nothing");
      if (call >= kWarmUpCalls) c.seconds.push_back(t1 - t0);
    }
  }
  for (auto& c : run.contenders) std::sort(c.seconds.begin(), c.seconds.end());
  return run;
}

struct Ratio {
  std::string name;
  std::function<double(const RunFigures&)> of;
  std::function<bool(double)> meets;
  std::string criterion;
};

double time_ratio(const RunFigures& r, Index slower, Index faster) {
  return r.contenders[slower].median() / r.contenders[faster].median();
}

void print_accuracy(const std::vector<Frame>& frames) {
  // A second scene beside aloe (tino-stereo compare): lines against the rendered truth.
  const MultiresParams p;
  MultiresStereo multires(p);
  MultiresParams bm = p;
  bm.matcher = MultiresParams::Matcher::stereo_bm;
  ScoreCounts fused_all, single_all;
  std::array<ScoreCounts, 3> fused_bands{}, single_bands{};
  for (const auto& f : frames) {
    const cv::Mat fused = multires.compute(f.pair.left, f.pair.right).fused;
    const cv::Mat single = match_stereo_bm(f.pair.left, f.pair.right, {64, p.levels[0].block_size}, bm);
    const ScoreParams bands = ScoreParams::for_width(fused.cols);
    // One line from the middle rows, as the robot takes it.
    const cv::Rect middle(0, (fused.rows - p.line_rows) / 2, fused.cols, p.line_rows);
    const DisparityScore a = score_range_lines(fused(middle), f.truth(middle), bands, p.line_rows);
    const DisparityScore b = score_range_lines(single(middle), f.truth(middle), bands, p.line_rows);
    fused_all += a.all;
    single_all += b.all;
    for (std::size_t k = 0; k < 3; ++k) {
      fused_bands[k] += a.bands[k];
      single_bands[k] += b.bands[k];
    }
  }
  fmt::print("accuracy of the middle line on the {} rendered frames (columns within 5% of the true range):\n",
             frames.size());
  fmt::print("  fused {:.1f}% (far {:.1f}, mid {:.1f}, near {:.1f}), gross {:.1f}% of its values\n",
             100 * fused_all.coverage(), 100 * fused_bands[0].coverage(), 100 * fused_bands[1].coverage(),
             100 * fused_bands[2].coverage(), 100 * fused_all.gross_rate());
  fmt::print("  single StereoBM 64 {:.1f}% (far {:.1f}, mid {:.1f}, near {:.1f}), gross {:.1f}%\n",
             100 * single_all.coverage(), 100 * single_bands[0].coverage(), 100 * single_bands[1].coverage(),
             100 * single_bands[2].coverage(), 100 * single_all.gross_rate());
}

}  // namespace

int main() {
  cv::setNumThreads(1);
  const SyntheticCamera cam;  // 320x120, f = 240 px, Tx = 9 cm
  const auto frames = make_frames(cam);
  print_accuracy(frames);

  std::vector<RunFigures> runs;
  for (int r = 0; r < kRuns; ++r) runs.push_back(timed_run(cam, frames));

  fmt::print("\nspeed: {} rendered {}x{} frames cycled, {}-row band, 1 thread, {} warm-up + {} timed calls per "
             "contender, interleaved call by call, thread CPU time, {} runs\n",
             frames.size(), cam.width, cam.height, kBandRows, kWarmUpCalls, kTimedCalls, kRuns);
  fmt::print("  {:<38} {}\n", "contender", "median / 95th percentile (ms), run by run");
  for (std::size_t i = 0; i < runs[0].contenders.size(); ++i) {
    std::string cells;
    for (const auto& run : runs)
      cells += fmt::format("  {:6.3f} / {:6.3f}", 1e3 * run.contenders[i].median(), 1e3 * run.contenders[i].p95());
    fmt::print("  {:<38}{}\n", runs[0].contenders[i].name, cells);
  }

  const std::vector<Ratio> ratios{
      {"B1 fused SAD vs single StereoBM 64, frame (speed = their time / ours)",
       [](const RunFigures& r) { return time_ratio(r, kBmFrame, kFusedFrame); }, [](double v) { return v >= 1.0; },
       ">= 1.0"},
      {"B1 fused SAD vs single StereoBM 64, band",
       [](const RunFigures& r) { return time_ratio(r, kBmBand, kFusedBand); }, [](double v) { return v >= 1.0; },
       ">= 1.0"},
      {"B1 fused SAD vs single SAD 64, frame (like for like)",
       [](const RunFigures& r) { return time_ratio(r, kSadFrame, kFusedFrame); }, [](double v) { return v >= 0.9; },
       ">= 0.9"},
      {"B1 fused SAD vs single SAD 64, band",
       [](const RunFigures& r) { return time_ratio(r, kSadBand, kFusedBand); }, [](double v) { return v >= 0.9; },
       ">= 0.9"},
      {"    fused StereoBM levels vs single StereoBM 64, frame",
       [](const RunFigures& r) { return time_ratio(r, kBmFrame, kFusedBmFrame); }, nullptr, ""},
      {"    fused StereoBM levels vs single StereoBM 64, band",
       [](const RunFigures& r) { return time_ratio(r, kBmBand, kFusedBmBand); }, nullptr, ""},
      {"B2 fused SAD / its level 0 alone, frame (time)",
       [](const RunFigures& r) { return time_ratio(r, kFusedFrame, kLevel0Frame); }, [](double v) { return v <= 2.0; },
       "<= 2.0"},
      {"B2 fused SAD / its level 0 alone, band",
       [](const RunFigures& r) { return time_ratio(r, kFusedBand, kLevel0Band); }, [](double v) { return v <= 2.0; },
       "<= 2.0"},
      {"    fused StereoBM levels / level 0 alone, frame",
       [](const RunFigures& r) { return time_ratio(r, kFusedBmFrame, kLevel0BmFrame); }, nullptr, ""},
      {"    fused StereoBM levels / level 0 alone, band",
       [](const RunFigures& r) { return time_ratio(r, kFusedBmBand, kLevel0BmBand); }, nullptr, ""},
      {"B3 range line from the band, median (ms)",
       [](const RunFigures& r) { return 1e3 * r.contenders[kLine].median(); }, [](double v) { return v <= 0.5; },
       "<= 0.5"},
      {"B3 range line from the band, 95th percentile (ms)",
       [](const RunFigures& r) { return 1e3 * r.contenders[kLine].p95(); }, [](double v) { return v <= 1.0; },
       "<= 1.0"},
      {"    range line, StereoBM levels, median (ms)",
       [](const RunFigures& r) { return 1e3 * r.contenders[kLineBm].median(); }, nullptr, ""},
  };
  fmt::print("\n  {:<62} {:>13}  {:<8} {}\n", "criterion", "min - max", "target", "verdict (every run)");
  for (const auto& ratio : ratios) {
    double lo = 1e300, hi = -1e300;
    bool all_met = true;
    for (const auto& run : runs) {
      const double v = ratio.of(run);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      if (ratio.meets) all_met = all_met && ratio.meets(v);
    }
    fmt::print("  {:<62} {:5.2f} - {:5.2f}  {:<8} {}\n", ratio.name, lo, hi, ratio.criterion,
               ratio.meets ? (all_met ? "met" : "NOT met") : "");
  }
  return 0;
}
