#pragma once
// A uniform grid over a set of segments (a map's walls), so that the
// geometry queries of the simulator (sonar rays, a robot's clearance) and of
// the localiser (the walls near the robot) look at the walls near a point
// instead of every wall of the building: on a ring of 1,000 rooms (5,000
// walls) a sonar ray meets a few dozen candidates. Each segment is filed in
// every cell its bounding box overlaps, so a query over a box returns every
// segment that can meet the box (and some that do not: callers test them).

#include <cstdint>
#include <vector>

#include "map/map.hpp"

namespace tino::map {

struct Box {
  Point min, max;
};

class SegmentGrid {
 public:
  SegmentGrid() = default;
  // `cell_mm` > 0; the indices returned are positions in `segments`.
  explicit SegmentGrid(const std::vector<Segment>& segments, double cell_mm = 1000);

  // The segments whose bounding boxes overlap `box`, each once, in ascending
  // order (so a caller that keeps the first of equal candidates behaves as a
  // scan of the whole list would).
  std::vector<std::uint32_t> candidates(const Box& box) const;
  // The bounding box of every segment; empty (min > max) when there is none.
  const Box& bounds() const { return bounds_; }
  std::size_t size() const { return count_; }

 private:
  int column(double x) const;
  int row(double y) const;

  Box bounds_{{1, 1}, {0, 0}};
  double cell_mm_ = 1000;
  int columns_ = 0, rows_ = 0;
  std::size_t count_ = 0;
  // The cells' contents, row-major: the indices of cell c are
  // indices_[offsets_[c] .. offsets_[c + 1]).
  std::vector<std::uint32_t> offsets_;
  std::vector<std::uint32_t> indices_;
};

// The box around a segment from `a` to `b`, grown by `margin` on every side.
Box box_around(Point a, Point b, double margin = 0);

}  // namespace tino::map
