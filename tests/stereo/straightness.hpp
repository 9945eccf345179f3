#pragma once
// The tests' straightness measure: mean squared distance (px^2) of the
// chessboard's detected corners to the straight line fitted through each row
// and each column of the board. It uses the board only to *measure*; the
// plumb-line calibration under test never sees it.
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <vector>

namespace tino::stereo::testing {

struct Straightness {
  double sum_sq = 0.0;
  int points = 0;
  double mean() const { return points ? sum_sq / points : 0.0; }
};

inline double line_residual_sq(const std::vector<cv::Point2f>& pts, double* sum_sq) {
  cv::Vec4f line;
  cv::fitLine(pts, line, cv::DIST_L2, 0, 0.01, 0.01);
  double s = 0.0;
  for (const auto& p : pts) {
    const double d = (p.x - line[2]) * line[1] - (p.y - line[3]) * line[0];
    s += d * d;
  }
  *sum_sq += s;
  return s;
}

/// nullopt when the board is not found in the image.
inline std::optional<Straightness> board_straightness(const cv::Mat& grey, cv::Size board = {9, 6}) {
  std::vector<cv::Point2f> corners;
  if (!cv::findChessboardCorners(grey, board, corners,
                                 cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE))
    return std::nullopt;
  cv::cornerSubPix(grey, corners, {5, 5}, {-1, -1},
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 40, 0.001));
  Straightness s;
  for (int r = 0; r < board.height; ++r) {
    std::vector<cv::Point2f> row(corners.begin() + r * board.width, corners.begin() + (r + 1) * board.width);
    line_residual_sq(row, &s.sum_sq);
    s.points += board.width;
  }
  for (int c = 0; c < board.width; ++c) {
    std::vector<cv::Point2f> col;
    for (int r = 0; r < board.height; ++r) col.push_back(corners[static_cast<std::size_t>(r * board.width + c)]);
    line_residual_sq(col, &s.sum_sq);
    s.points += board.height;
  }
  return s;
}

}  // namespace tino::stereo::testing
