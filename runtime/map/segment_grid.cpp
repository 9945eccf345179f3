#include "map/segment_grid.hpp"

#include <algorithm>
#include <stdexcept>

namespace tino::map {

namespace {

// A map is a building: a few hundred metres at most. Past this many cells the
// grid is coarsened rather than allowed to eat memory on a degenerate map.
constexpr double kMaxCells = 4e6;

}  // namespace

Box box_around(Point a, Point b, double margin) {
  return {{std::min(a.x, b.x) - margin, std::min(a.y, b.y) - margin},
          {std::max(a.x, b.x) + margin, std::max(a.y, b.y) + margin}};
}

SegmentGrid::SegmentGrid(const std::vector<Segment>& segments, double cell_mm)
    : cell_mm_(cell_mm), count_(segments.size()) {
  if (!(cell_mm > 0)) throw std::invalid_argument("a segment grid's cell must be wider than 0 mm");
  if (segments.empty()) return;
  bounds_ = box_around(segments.front().a, segments.front().b);
  for (const Segment& s : segments) {
    const Box b = box_around(s.a, s.b);
    bounds_.min = {std::min(bounds_.min.x, b.min.x), std::min(bounds_.min.y, b.min.y)};
    bounds_.max = {std::max(bounds_.max.x, b.max.x), std::max(bounds_.max.y, b.max.y)};
  }
  const double width = bounds_.max.x - bounds_.min.x, height = bounds_.max.y - bounds_.min.y;
  while ((width / cell_mm_ + 1) * (height / cell_mm_ + 1) > kMaxCells) cell_mm_ *= 2;
  columns_ = static_cast<int>(width / cell_mm_) + 1;
  rows_ = static_cast<int>(height / cell_mm_) + 1;

  // Two passes (count, then fill) keep every cell's indices in one array.
  const auto cells = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);
  offsets_.assign(cells + 1, 0);
  const auto for_each_cell = [&](const Segment& s, auto&& visit) {
    const Box b = box_around(s.a, s.b);
    for (int r = row(b.min.y); r <= row(b.max.y); ++r)
      for (int c = column(b.min.x); c <= column(b.max.x); ++c) visit(static_cast<std::size_t>(r) * columns_ + c);
  };
  for (const Segment& s : segments) for_each_cell(s, [&](std::size_t cell) { ++offsets_[cell + 1]; });
  for (std::size_t c = 0; c < cells; ++c) offsets_[c + 1] += offsets_[c];
  indices_.resize(offsets_.back());
  std::vector<std::uint32_t> filled(offsets_.begin(), offsets_.end() - 1);
  for (std::uint32_t i = 0; i < segments.size(); ++i)
    for_each_cell(segments[i], [&](std::size_t cell) { indices_[filled[cell]++] = i; });
}

namespace {

// The cell of a coordinate `offset` past the grid's edge, clamped to the
// grid (a NaN or an infinity too: a query box may be unbounded).
int cell_of(double offset, double cell_mm, int cells) {
  const double at = offset / cell_mm;
  if (!(at >= 0)) return 0;
  if (at >= cells) return cells - 1;
  return static_cast<int>(at);
}

}  // namespace

int SegmentGrid::column(double x) const { return cell_of(x - bounds_.min.x, cell_mm_, columns_); }

int SegmentGrid::row(double y) const { return cell_of(y - bounds_.min.y, cell_mm_, rows_); }

std::vector<std::uint32_t> SegmentGrid::candidates(const Box& box) const {
  std::vector<std::uint32_t> found;
  // A box that misses the walls' bounds meets no wall (the clamping below
  // would otherwise file it under the edge cells).
  if (count_ == 0 || box.max.x < bounds_.min.x || box.min.x > bounds_.max.x || box.max.y < bounds_.min.y ||
      box.min.y > bounds_.max.y)
    return found;
  for (int r = row(box.min.y); r <= row(box.max.y); ++r)
    for (int c = column(box.min.x); c <= column(box.max.x); ++c) {
      const std::size_t cell = static_cast<std::size_t>(r) * columns_ + c;
      found.insert(found.end(), indices_.begin() + offsets_[cell], indices_.begin() + offsets_[cell + 1]);
    }
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  return found;
}

}  // namespace tino::map
