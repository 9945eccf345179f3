#include "stereo/plumb_line.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "stereo/hough.hpp"

namespace tino::stereo {

EdgeSet extract_edges(const cv::Mat& grey, const PlumbLineParams& params) {
  if (grey.empty() || grey.type() != CV_8UC1)
    throw std::invalid_argument("plumb-line calibration needs 8-bit grey images");
  cv::Mat small;
  if (params.edge_scale == 1.0)
    small = grey;
  else
    cv::resize(grey, small, cv::Size(), params.edge_scale, params.edge_scale, cv::INTER_AREA);
  cv::Mat edges, gx, gy, mag;
  cv::Canny(small, edges, params.canny_low, params.canny_high, 3, true);
  cv::Sobel(small, gx, CV_32F, 1, 0, 3);
  cv::Sobel(small, gy, CV_32F, 0, 1, 3);
  cv::magnitude(gx, gy, mag);
  EdgeSet set;
  set.size = small.size();
  // Integer edge pixels quantise a line's position by half a pixel, which hides
  // the curvature we measure: move each one to the peak of the gradient
  // magnitude across the edge (parabola through three samples).
  int seen = 0;
  for (int r = 1; r + 1 < edges.rows; ++r)
    for (int c = 1; c + 1 < edges.cols; ++c) {
      if (!edges.at<uchar>(r, c)) continue;
      if (seen++ % std::max(1, params.point_stride) != 0) continue;
      const float ax = gx.at<float>(r, c), ay = gy.at<float>(r, c);
      const int dx = std::abs(ax) >= std::abs(ay) ? (ax > 0 ? 1 : -1) : 0;
      const int dy = std::abs(ay) > std::abs(ax) ? (ay > 0 ? 1 : -1) : 0;
      const double m0 = mag.at<float>(r - dy, c - dx), m1 = mag.at<float>(r, c),
                   m2 = mag.at<float>(r + dy, c + dx);
      const double denom = m0 - 2.0 * m1 + m2;
      double offset = denom < 0.0 ? 0.5 * (m0 - m2) / denom : 0.0;
      offset = std::clamp(offset, -0.5, 0.5);
      set.points.emplace_back(c + offset * dx, r + offset * dy);
    }
  return set;
}

namespace {

// Edge points moved to pinhole coordinates, relative to the centre and divided
// by the mean magnification: straightness is then compared at one scale.
std::vector<cv::Point2d> corrected(const EdgeSet& set, const LensParams& lens) {
  std::vector<cv::Point2d> out;
  out.reserve(set.points.size());
  const double unit = lens.width / 2.0;
  double mean_gain = 0.0;
  for (const auto& p : set.points) {
    const double dx = p.x - lens.ox, dy = p.y - lens.oy;
    const double g = 1.0 + lens.k1 * (dx * dx + dy * dy) / (unit * unit);
    out.emplace_back(dx * g, dy * g);
    mean_gain += g;
  }
  mean_gain = set.points.empty() ? 1.0 : mean_gain / static_cast<double>(set.points.size());
  for (auto& p : out) p *= 1.0 / mean_gain;
  return out;
}

struct Line {
  double rho, theta;
  std::vector<int> members;  // indices into the edge set
  std::shared_ptr<HoughAccumulator> local;  // the fine accumulator of line_measure, reused
};

// The lines of one image under the current parameters: peaks of the full
// accumulator, each with the edge points near it.
std::vector<Line> find_lines(const std::vector<cv::Point2d>& pts, HoughAccumulator& ht,
                             const PlumbLineParams& params) {
  ht.clear();
  ht.add(pts);
  // min_line_votes counts edge pixels before thinning by point_stride.
  const int min_votes = std::max(10, params.min_line_votes / std::max(1, params.point_stride));
  const auto peaks = ht.peaks(static_cast<std::size_t>(params.max_lines_per_image), min_votes, static_cast<int>(4 * params.window), 4);
  std::vector<Line> lines;
  std::vector<char> taken(pts.size(), 0);
  const double gate = 3.0 * params.window;
  for (const auto& pk : peaks) {
    Line line{pk.rho, pk.theta, {}, nullptr};
    const double c = std::cos(pk.theta), s = std::sin(pk.theta);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (taken[i]) continue;
      if (std::abs(pts[i].x * c + pts[i].y * s - pk.rho) < gate) line.members.push_back(static_cast<int>(i));
    }
    if (static_cast<int>(line.members.size()) < min_votes) continue;
    for (int i : line.members) taken[static_cast<std::size_t>(i)] = 1;
    lines.push_back(std::move(line));
  }
  return lines;
}

// chi_hat of one line (eq. 7.3 on a fine local accumulator), the line's
// direction being the one with the smallest measure within +-theta_span.
struct LineScore {
  double chi = 0.0, votes = 0.0;
};

LineScore line_measure(const std::vector<cv::Point2d>& pts, Line& line,
                       const PlumbLineParams& params) {
  const double span = params.theta_span_deg * CV_PI / 180.0;
  const int theta_bins = 2 * static_cast<int>(params.theta_span_deg * 10.0) + 1;  // 0.1 degree
  const double gate = 4.0 * params.window;
  // Translate so that the line passes near the origin: rho stays small.
  const cv::Point2d foot{line.rho * std::cos(line.theta), line.rho * std::sin(line.theta)};
  if (!line.local)
    line.local = std::make_shared<HoughAccumulator>(gate, 0.25, theta_bins, line.theta - span,
                                                    2.0 * span * theta_bins / (theta_bins - 1));
  HoughAccumulator& ht = *line.local;
  ht.clear();
  for (int i : line.members) ht.add(pts[static_cast<std::size_t>(i)] - foot);
  const double n = static_cast<double>(line.members.size());
  const int radius = static_cast<int>(std::ceil(params.window / ht.rho_step()));
  LineScore best{std::numeric_limits<double>::infinity(), 1.0};
  for (int t = 0; t < ht.theta_bins(); ++t) {
    // The densest window at this direction is the line's rho (the HT maximum, smoothed).
    double window_votes = 0.0, best_votes = -1.0;
    int best_r = 0;
    for (int r = 0; r < ht.rho_bins(); ++r) {
      window_votes += ht.votes(r, t);
      if (r - 2 * radius - 1 >= 0) window_votes -= ht.votes(r - 2 * radius - 1, t);
      if (window_votes > best_votes) {
        best_votes = window_votes;
        best_r = r - radius;
      }
    }
    best_r = std::clamp(best_r, 0, ht.rho_bins() - 1);
    const std::vector<HoughPeak> peak{{ht.rho_of(best_r), ht.theta_of(t), 0.0, best_r, t}};
    const double inside = votes_in_windows(ht, peak, params.window);
    const LineScore score =
        params.penalise_outliers
            ? LineScore{chi_hat(ht, peak, params.window) + params.window * params.window * (n - inside), n}
            : LineScore{chi_hat(ht, peak, params.window), inside};
    if (score.votes > 0 && score.chi / score.votes < best.chi / best.votes) best = score;
  }
  return best;
}

struct Problem {
  const std::vector<EdgeSet>& edges;
  const PlumbLineParams& params;
  std::vector<std::vector<Line>> lines;  // per image, fixed during one minimisation
  int evaluations = 0;
  std::vector<HoughAccumulator> coarse;  // one per image, reused by every extraction

  void extract(const LensParams& lens) {
    if (coarse.empty())
      for (const auto& set : edges) coarse.emplace_back(std::hypot(set.size.width, set.size.height), 1.0, 180);
    lines.clear();
    for (std::size_t i = 0; i < edges.size(); ++i)
      lines.push_back(find_lines(corrected(edges[i], lens), coarse[i], params));
  }
  int line_count() const {
    int n = 0;
    for (const auto& l : lines) n += static_cast<int>(l.size());
    return n;
  }
  double measure(const LensParams& lens) {
    ++evaluations;
    double chi = 0.0, n = 0.0;
    for (std::size_t i = 0; i < edges.size(); ++i) {
      const auto pts = corrected(edges[i], lens);
      for (auto& line : lines[i]) {
        const LineScore score = line_measure(pts, line, params);
        chi += score.chi;
        n += score.votes;
      }
    }
    return n > 0 ? chi / n : std::numeric_limits<double>::infinity();
  }
};

bool admissible(const LensParams& lens, const PlumbLineParams& params) {
  // The correction must not fold the image over itself: 1 + k1 r^2 stays well above 0 in the corners.
  const double r2 = 1.0 + static_cast<double>(lens.height * lens.height) / (lens.width * lens.width);
  return lens.k1 >= params.k1_min && lens.k1 <= params.k1_max && 1.0 + lens.k1 * r2 > 0.3 &&
         std::abs(lens.ox - (lens.width - 1) / 2.0) <= params.centre_range * lens.width &&
         std::abs(lens.oy - (lens.height - 1) / 2.0) <= params.centre_range * lens.height;
}

}  // namespace

double distortion_measure(const std::vector<EdgeSet>& edges, const LensParams& lens,
                          const PlumbLineParams& params, int* lines_found) {
  Problem problem{edges, params, {}, 0, {}};
  problem.extract(lens);
  if (lines_found) *lines_found = problem.line_count();
  return problem.measure(lens);
}

PlumbLineResult calibrate_plumb_line(const std::vector<cv::Mat>& images,
                                     const PlumbLineParams& params) {
  if (images.empty()) throw std::invalid_argument("plumb-line calibration needs at least one image");
  std::vector<EdgeSet> edges;
  for (const auto& img : images) {
    if (img.size() != images.front().size())
      throw std::invalid_argument("plumb-line calibration images must all have the same size");
    edges.push_back(extract_edges(img, params));
  }
  const cv::Size small = edges.front().size;
  Problem problem{edges, params, {}, 0, {}};
  LensParams lens = LensParams::ideal(small.width, small.height);

  PlumbLineResult result;
  problem.extract(lens);
  if (problem.line_count() == 0)
    throw std::invalid_argument("no straight lines found in the calibration images");
  result.distortion_raw = problem.measure(lens);

  // Coarse: k1 on a grid with the centre in the middle, lines re-extracted per candidate
  // so that strongly curved lines are found whole near the right k1.
  double best = std::numeric_limits<double>::infinity();
  LensParams best_lens = lens;
  for (int g = 0; g < params.k1_grid; ++g) {
    LensParams cand = lens;
    cand.k1 = params.k1_min + (params.k1_max - params.k1_min) * g / (params.k1_grid - 1);
    if (!admissible(cand, params)) continue;
    problem.extract(cand);
    if (problem.line_count() == 0) continue;
    const double m = problem.measure(cand);
    if (m < best) {
      best = m;
      best_lens = cand;
    }
  }
  lens = best_lens;

  // The centre is weakly determined and the measure is rough in it: a coarse
  // grid (lines re-extracted per candidate) before the local search.
  const LensParams centre_seed = lens;
  for (int gx = -2; gx <= 2; ++gx)
    for (int gy = -2; gy <= 2; ++gy) {
      if (gx == 0 && gy == 0) continue;
      LensParams cand = centre_seed;
      cand.ox += gx * params.centre_range * small.width / 2.5;
      cand.oy += gy * params.centre_range * small.height / 2.5;
      if (!admissible(cand, params)) continue;
      problem.extract(cand);
      if (problem.line_count() == 0) continue;
      const double m = problem.measure(cand);
      if (m < best) {
        best = m;
        lens = cand;
      }
    }

  // Fine: pattern search over (k1, Ox, Oy) with the lines fixed, steps halving.
  for (int round = 0; round < params.rounds; ++round) {
    problem.extract(lens);
    if (problem.line_count() == 0) break;
    double current = problem.measure(lens);
    double step_k = (params.k1_max - params.k1_min) / (params.k1_grid - 1) / 2.0;
    double step_c = params.centre_range * small.width / 2.0;
    while (step_k > 1e-4 || step_c > 0.05) {
      bool improved = false;
      for (int axis = 0; axis < 3; ++axis) {
        for (int sign : {-1, 1}) {
          LensParams cand = lens;
          if (axis == 0) cand.k1 += sign * step_k;
          if (axis == 1) cand.ox += sign * step_c;
          if (axis == 2) cand.oy += sign * step_c;
          if (!admissible(cand, params)) continue;
          const double m = problem.measure(cand);
          if (m < current) {
            current = m;
            lens = cand;
            improved = true;
          }
        }
      }
      if (!improved) {
        step_k /= 2.0;
        step_c /= 2.0;
      }
    }
    best = current;
  }

  if (problem.line_count() == 0)
    throw std::invalid_argument("plumb-line calibration lost all lines while minimising");
  result.lens = lens.scaled_to(images.front().cols, images.front().rows);
  result.distortion_final = best;
  result.lines = problem.line_count();
  for (const auto& e : edges) result.edge_points += static_cast<int>(e.points.size());
  result.evaluations = problem.evaluations;
  return result;
}

}  // namespace tino::stereo
