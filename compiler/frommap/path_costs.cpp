#include "frommap/path_costs.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tino::frommap {

namespace {

double distance(map::Point a, map::Point b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Where p falls along the segment, in mm from its first end.
double along(const map::Segment& s, map::Point p) {
  const double length = s.length();
  if (length == 0) return 0;
  const double t = ((p.x - s.a.x) * (s.b.x - s.a.x) + (p.y - s.a.y) * (s.b.y - s.a.y)) / length;
  return std::clamp(t, 0.0, length);
}

// Points closer than this are one place.
constexpr double same_point_mm = 1;

}  // namespace

double follow_cost_m(const Building& building, const map::Corridor& corridor, map::Point target) {
  const map::Segment& line = corridor.centre_line;
  std::vector<double> starts{0, line.length()};
  for (const Junction* j : building.junctions_of(corridor.name)) starts.push_back(along(line, j->at));
  for (const DoorLink* d : building.doors_of_corridor(corridor.name)) starts.push_back(along(line, d->approach));
  const double goal = along(line, target);
  std::sort(starts.begin(), starts.end());
  double total = 0;
  int count = 0;
  double previous = -same_point_mm * 2;
  for (double s : starts) {
    const bool repeated = s - previous < same_point_mm;
    previous = s;
    if (repeated || std::abs(s - goal) < same_point_mm) continue;
    total += std::abs(s - goal);
    ++count;
  }
  return count == 0 ? 0 : total / count / 1000;
}

double enter_cost_m(const DoorLink& door) {
  return (distance(door.approach, door.gap_mid) + distance(door.gap_mid, door.inside)) / 1000;
}

double exit_cost_m(const Building& building, const DoorLink& door) {
  double in_room = 0;
  const auto doors = building.doors_of_room(door.room);
  for (const DoorLink* other : doors) in_room += distance(other->inside, door.inside);
  in_room /= static_cast<double>(doors.size());  // `door` is one of them
  return (in_room + distance(door.inside, door.gap_mid) + distance(door.gap_mid, door.approach)) / 1000;
}

}  // namespace tino::frommap
