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

// The mean distance along the corridor's centre line from `starts` to
// `target`, starts at the target itself left out.
double mean_distance_m(const map::Corridor& corridor, std::vector<map::Point> starts, map::Point target) {
  const map::Segment& line = corridor.centre_line;
  std::vector<double> at;
  for (const map::Point& p : starts) at.push_back(along(line, p));
  std::sort(at.begin(), at.end());
  const double goal = along(line, target);
  double total = 0;
  int count = 0;
  double previous = -same_point_mm * 2;
  for (double s : at) {
    const bool repeated = s - previous < same_point_mm;
    previous = s;
    if (repeated || std::abs(s - goal) < same_point_mm) continue;
    total += std::abs(s - goal);
    ++count;
  }
  return count == 0 ? 0 : total / count / 1000;
}

}  // namespace

double junction_cost_m(const Building& building, const map::Corridor& corridor, const Junction& junction) {
  std::vector<map::Point> starts;
  for (const Junction* j : building.junctions_of(corridor.name))
    if (j != &junction) starts.push_back(j->at);
  if (starts.empty()) {
    // A dead end: the robot comes from one of the corridor's doors or its far end.
    starts = {corridor.centre_line.a, corridor.centre_line.b};
    for (const DoorLink* d : building.doors_of_corridor(corridor.name)) starts.push_back(d->approach);
  }
  return mean_distance_m(corridor, std::move(starts), junction.at);
}

double door_approach_cost_m(const Building& building, const map::Corridor& corridor, const DoorLink& door) {
  std::vector<map::Point> starts{corridor.centre_line.a, corridor.centre_line.b};
  for (const Junction* j : building.junctions_of(corridor.name)) starts.push_back(j->at);
  for (const DoorLink* d : building.doors_of_corridor(corridor.name)) starts.push_back(d->approach);
  return mean_distance_m(corridor, std::move(starts), door.approach);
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
