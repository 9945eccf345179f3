#include "localisation/distance_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tino::localisation {

namespace {

double distance_to_segment(map::Point p, const map::Segment& s) {
  const double dx = s.b.x - s.a.x, dy = s.b.y - s.a.y;
  const double length2 = dx * dx + dy * dy;
  const double t = length2 > 0 ? std::clamp(((p.x - s.a.x) * dx + (p.y - s.a.y) * dy) / length2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - (s.a.x + t * dx), p.y - (s.a.y + t * dy));
}

}  // namespace

DistanceField::DistanceField(const WallMap& walls, double cell_mm, double cap_mm) : cell_mm_(cell_mm), cap_mm_(cap_mm) {
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x, max_x = -min_x, max_y = -min_x;
  for (const auto& wall : walls.walls()) {
    min_x = std::min({min_x, wall.segment.a.x, wall.segment.b.x});
    min_y = std::min({min_y, wall.segment.a.y, wall.segment.b.y});
    max_x = std::max({max_x, wall.segment.a.x, wall.segment.b.x});
    max_y = std::max({max_y, wall.segment.a.y, wall.segment.b.y});
  }
  if (min_x > max_x) return;
  origin_ = {min_x - cap_mm_, min_y - cap_mm_};
  columns_ = static_cast<int>(std::ceil((max_x - min_x + 2 * cap_mm_) / cell_mm_)) + 1;
  rows_ = static_cast<int>(std::ceil((max_y - min_y + 2 * cap_mm_) / cell_mm_)) + 1;
  cells_.assign(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_), static_cast<float>(cap_mm_));
  // Each wall lowers the cells within the cap of it: the work is the walls'
  // length times the cap, not the building's area times its walls.
  for (const auto& wall : walls.walls()) {
    if (wall.door) continue;
    const auto& s = wall.segment;
    const int c0 = std::max(0, static_cast<int>((std::min(s.a.x, s.b.x) - cap_mm_ - origin_.x) / cell_mm_));
    const int c1 = std::min(columns_ - 1, static_cast<int>((std::max(s.a.x, s.b.x) + cap_mm_ - origin_.x) / cell_mm_) + 1);
    const int r0 = std::max(0, static_cast<int>((std::min(s.a.y, s.b.y) - cap_mm_ - origin_.y) / cell_mm_));
    const int r1 = std::min(rows_ - 1, static_cast<int>((std::max(s.a.y, s.b.y) + cap_mm_ - origin_.y) / cell_mm_) + 1);
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        const map::Point centre{origin_.x + c * cell_mm_, origin_.y + r * cell_mm_};
        float& cell = cells_[static_cast<std::size_t>(r) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(c)];
        cell = std::min(cell, static_cast<float>(std::min(cap_mm_, distance_to_segment(centre, s))));
      }
    }
  }
}

double DistanceField::distance(map::Point p) const {
  // The nearest cell centre; a search reads millions of these, so no libm rounding.
  const double u = (p.x - origin_.x) / cell_mm_ + 0.5, v = (p.y - origin_.y) / cell_mm_ + 0.5;
  if (!(u >= 0 && v >= 0)) return cap_mm_;
  const int c = static_cast<int>(u), r = static_cast<int>(v);
  if (c >= columns_ || r >= rows_) return cap_mm_;
  return cells_[static_cast<std::size_t>(r) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(c)];
}

}  // namespace tino::localisation
