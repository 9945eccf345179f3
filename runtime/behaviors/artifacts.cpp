#include "behaviors/artifacts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

namespace tino::behaviors {

namespace {
double distance(map::Point a, map::Point b) { return std::hypot(a.x - b.x, a.y - b.y); }

map::Point centre_of(const map::Map& map, std::string_view place) {
  if (const auto* room = map.find_room(place)) return {(room->min.x + room->max.x) / 2, (room->min.y + room->max.y) / 2};
  if (const auto* corridor = map.find_corridor(place)) return corridor->centre_line.midpoint();
  throw std::invalid_argument(fmt::format("the map has no room or corridor named `{}`", place));
}
}  // namespace

map::Point project(map::Point p, const map::Segment& s) {
  const double dx = s.b.x - s.a.x, dy = s.b.y - s.a.y;
  const double length2 = dx * dx + dy * dy;
  if (length2 == 0) return s.a;
  const double t = std::clamp(((p.x - s.a.x) * dx + (p.y - s.a.y) * dy) / length2, 0.0, 1.0);
  return {s.a.x + t * dx, s.a.y + t * dy};
}

const map::Corridor& corridor_named(const map::Map& map, std::string_view name) {
  if (const auto* corridor = map.find_corridor(name)) return *corridor;
  throw std::invalid_argument(fmt::format("the map has no corridor named `{}`", name));
}

const map::Door& door_named(const map::Map& map, std::string_view name) {
  if (const auto* door = map.find_door(name)) return *door;
  throw std::invalid_argument(fmt::format("the map has no door named `{}`", name));
}

const map::Room& room_named(const map::Map& map, std::string_view name) {
  if (const auto* room = map.find_room(name)) return *room;
  throw std::invalid_argument(fmt::format("the map has no room named `{}`", name));
}

map::Point door_approach(const map::Map&, const map::Corridor& corridor, const map::Door& door) {
  if (door.joins[0] != corridor.name && door.joins[1] != corridor.name)
    throw std::invalid_argument(fmt::format("{} does not open on {} (it joins {} and {})", door.name, corridor.name,
                                            door.joins[0], door.joins[1]));
  return project(door.gap.midpoint(), corridor.centre_line);
}

map::Point junction(const map::Corridor& from, const map::Corridor& to) {
  const map::Point ends_from[] = {from.centre_line.a, from.centre_line.b};
  const map::Point ends_to[] = {to.centre_line.a, to.centre_line.b};
  double best = std::numeric_limits<double>::infinity();
  map::Point where;
  for (const auto& a : ends_from)
    for (const auto& b : ends_to)
      if (const double d = distance(a, b); d < best) {
        best = d;
        where = {(a.x + b.x) / 2, (a.y + b.y) / 2};
      }
  if (best > std::max(from.width_mm, to.width_mm) / 2)
    throw std::invalid_argument(fmt::format("{} and {} do not meet (their centre lines end {:.0f} mm apart)",
                                            from.name, to.name, best));
  return where;
}

DoorPassage door_passage(const map::Map& map, const map::Door& door, double depth_mm) {
  DoorPassage passage;
  passage.door = &door;
  passage.gap_mid = door.gap.midpoint();
  const double length = door.gap.length();
  if (length <= 0) throw std::invalid_argument(fmt::format("{} has an empty gap", door.name));
  map::Point normal{-(door.gap.b.y - door.gap.a.y) / length, (door.gap.b.x - door.gap.a.x) / length};
  // Point it towards the second place.
  const map::Point second = centre_of(map, door.joins[1]);
  if ((second.x - passage.gap_mid.x) * normal.x + (second.y - passage.gap_mid.y) * normal.y < 0)
    normal = {-normal.x, -normal.y};
  passage.normal = normal;
  passage.inside = {passage.gap_mid.x + depth_mm * normal.x, passage.gap_mid.y + depth_mm * normal.y};
  passage.outside = {passage.gap_mid.x - depth_mm * normal.x, passage.gap_mid.y - depth_mm * normal.y};
  if (const auto* corridor = map.find_corridor(door.joins[0]))
    passage.outside = project(passage.gap_mid, corridor->centre_line);
  return passage;
}

map::Point place_point(const map::Map& map, std::string_view name) {
  if (const auto* door = map.find_door(name)) return door->gap.midpoint();
  return centre_of(map, name);
}

}  // namespace tino::behaviors
