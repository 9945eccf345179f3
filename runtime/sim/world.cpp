#include "sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

namespace tino::sim {

double distance_to_segment(Point p, const Segment& s) {
  const double dx = s.b.x - s.a.x, dy = s.b.y - s.a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - s.a.x) * dx + (p.y - s.a.y) * dy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (s.a.x + t * dx), p.y - (s.a.y + t * dy));
}

World::World(map::Map map) : map_(std::move(map)) {
  for (const auto& d : map_.doors) door_open_[d.name] = true;
  for (const auto& l : map_.lights) {
    light_on_[l.room] = l.on;
    lamps_[l.room] = l.where;
  }
  for (const auto& p : map_.packages) packages_[p.name] = p.where;
  rebuild();
}

void World::set_light_on(std::string_view room, bool on) {
  const auto* r = map_.find_room(room);
  if (!r) throw std::invalid_argument(fmt::format("the map has no room `{}` to light", room));
  light_on_[std::string(room)] = on;
  lamps_.try_emplace(std::string(room), Point{(r->min.x + r->max.x) / 2, (r->min.y + r->max.y) / 2});
}

bool World::light_on(std::string_view room) const {
  const auto it = light_on_.find(room);
  return it != light_on_.end() && it->second;
}

std::optional<Point> World::lit_lamp_seen_from(Point p) const {
  // The walls keep a lamp's light in its room; what leaks through an open
  // door is left out (a simplification, in docs/pioneer.md).
  for (const auto& [room, where] : lamps_) {
    if (!light_on(room)) continue;
    if (map_.find_room(room)->contains(p)) return where;
  }
  return std::nullopt;
}

void World::put_package_in_room(std::string_view package, std::string_view room) {
  const auto* r = map_.find_room(room);
  if (!r) throw std::invalid_argument(fmt::format("the map has no room `{}` for package `{}`", room, package));
  packages_[std::string(package)] = Point{(r->min.x + r->max.x) / 2, (r->min.y + r->max.y) / 2};
}

void World::take_package(std::string_view package) {
  const auto it = packages_.find(package);
  if (it == packages_.end()) throw std::invalid_argument(fmt::format("no package `{}`", package));
  it->second.reset();
}

void World::drop_package(std::string_view package, Point where) {
  const auto it = packages_.find(package);
  if (it == packages_.end()) throw std::invalid_argument(fmt::format("no package `{}`", package));
  it->second = where;
}

std::optional<std::string> World::package_within_reach(Point p) const {
  // As the thesis simulated PickUp: a package is within reach anywhere in its
  // room (the robot does not search for it).
  const std::string here = map_.place_at(p);
  if (here.empty() || !map_.find_room(here)) return std::nullopt;
  for (const auto& [name, where] : packages_)
    if (where && map_.place_at(*where) == here) return name;
  return std::nullopt;
}

std::string World::package_place(std::string_view package) const {
  const auto it = packages_.find(package);
  if (it == packages_.end()) throw std::invalid_argument(fmt::format("no package `{}`", package));
  return it->second ? map_.place_at(*it->second) : "held";
}

void World::set_door_open(std::string_view door, bool open) {
  const auto it = door_open_.find(door);
  if (it == door_open_.end()) throw std::invalid_argument(fmt::format("the map has no door `{}`", door));
  it->second = open;
  rebuild();
}

bool World::door_open(std::string_view door) const {
  const auto it = door_open_.find(door);
  return it != door_open_.end() && it->second;
}

void World::add_obstacle(Obstacle obstacle) {
  obstacles_.push_back(obstacle);
  rebuild();
}

void World::add_panel(Panel panel) {
  panels_.push_back(panel);
  rebuild();
}

void World::rebuild() {
  walls_ = map_.lines;
  // DATA points are walls too: a small cross the size of the map's resolution.
  const double half = std::max(map_.resolution_mm / 2, 10.0);
  for (const auto& p : map_.points) {
    walls_.push_back({{p.x - half, p.y}, {p.x + half, p.y}});
    walls_.push_back({{p.x, p.y - half}, {p.x, p.y + half}});
  }
  for (const auto& d : map_.doors)
    if (!door_open(d.name)) walls_.push_back(d.gap);
  for (const auto& o : obstacles_) {
    const Point a = o.min, b{o.max.x, o.min.y}, c = o.max, e{o.min.x, o.max.y};
    walls_.insert(walls_.end(), {{a, b}, {b, c}, {c, e}, {e, a}});
  }
  first_panel_ = walls_.size();  // the panels last: a hit tells its surface by its index
  for (const auto& p : panels_) walls_.push_back(p.surface);
  grid_ = map::SegmentGrid(walls_);
}

std::optional<RayHit> World::cast_ray(Point o, double heading, double max_range) const {
  const double rx = std::cos(heading), ry = std::sin(heading);
  std::optional<RayHit> best;
  // Only the walls near the ray's path; in the walls' order, as a scan of them all would be.
  for (const std::uint32_t i : grid_.candidates(map::box_around(o, {o.x + max_range * rx, o.y + max_range * ry}))) {
    const Segment& s = walls_[i];
    const double sx = s.b.x - s.a.x, sy = s.b.y - s.a.y;
    const double denom = rx * sy - ry * sx;
    if (std::abs(denom) < 1e-12) continue;  // parallel
    const double qx = s.a.x - o.x, qy = s.a.y - o.y;
    const double t = (qx * sy - qy * sx) / denom;   // along the ray
    const double u = (qx * ry - qy * rx) / denom;   // along the segment
    if (t < 0 || t > max_range || u < 0 || u > 1) continue;
    if (best && t >= best->distance_mm) continue;
    const double len = std::hypot(sx, sy);
    // Angle between the ray and the surface normal.
    const double cos_to_normal = std::abs(rx * (-sy) + ry * sx) / len;
    best = RayHit{t, std::acos(std::clamp(cos_to_normal, 0.0, 1.0)), {o.x + t * rx, o.y + t * ry}, i >= first_panel_};
  }
  return best;
}

double World::clearance(Point p) const {
  // The walls in a box around p, the box doubled until the nearest of them
  // lies within it: a wall nearer than the box's half-width meets the box.
  double best = std::numeric_limits<double>::infinity();
  const map::Box& bounds = grid_.bounds();
  for (double reach = 500;; reach *= 2) {
    for (const std::uint32_t i : grid_.candidates(map::box_around(p, p, reach)))
      best = std::min(best, distance_to_segment(p, walls_[i]));
    const bool covers_all = p.x - reach <= bounds.min.x && p.x + reach >= bounds.max.x &&
                            p.y - reach <= bounds.min.y && p.y + reach >= bounds.max.y;
    if (best <= reach || covers_all || reach > 1e12) return best;  // the limit ends it for a NaN point
  }
}

}  // namespace tino::sim
