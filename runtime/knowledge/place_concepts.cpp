#include "knowledge/place_concepts.hpp"

#include <algorithm>
#include <cmath>

#include "behaviors/artifacts.hpp"

namespace tino::knowledge {

namespace {

double distance_to_area(const map::Map& map, const std::string& name, map::Point p) {
  if (const map::Room* room = map.find_room(name)) {
    const double dx = std::max({room->min.x - p.x, 0.0, p.x - room->max.x});
    const double dy = std::max({room->min.y - p.y, 0.0, p.y - room->max.y});
    return std::hypot(dx, dy);
  }
  if (const map::Corridor* corridor = map.find_corridor(name)) {
    const map::Point nearest = behaviors::project(p, corridor->centre_line);
    return std::max(0.0, std::hypot(p.x - nearest.x, p.y - nearest.y) - corridor->width_mm / 2);
  }
  return INFINITY;
}

map::Point approach_point(const map::Map& map, const PlaceConcept& place) {
  const map::Door* door = map.find_door(place.artifact);
  if (!place.corridor.empty()) {
    if (const map::Corridor* corridor = map.find_corridor(place.corridor)) {
      return behaviors::door_approach(map, *corridor, *door);
    }
  }
  return door->gap.midpoint();
}

}  // namespace

double distance_to(const map::Map& map, const PlaceConcept& place, map::Point p, const PlaceTolerance& tolerance) {
  if (place.kind == PlaceConcept::Kind::area) return distance_to_area(map, place.artifact, p);
  if (!map.find_door(place.artifact)) return INFINITY;
  const map::Point target = approach_point(map, place);
  return std::max(0.0, std::hypot(p.x - target.x, p.y - target.y) - tolerance.near_door_mm);
}

std::vector<std::string> places_at(const map::Map& map, const std::vector<PlaceConcept>& places, map::Point p,
                                   const PlaceTolerance& tolerance) {
  const std::string area = map.place_at(p);
  std::vector<std::string> holding;
  for (const PlaceConcept& place : places) {
    const bool holds = place.kind == PlaceConcept::Kind::area ? place.artifact == area
                                                              : distance_to(map, place, p, tolerance) <= 0;
    if (holds) holding.push_back(place.name);
  }
  return holding;
}

}  // namespace tino::knowledge
