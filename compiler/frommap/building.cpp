#include "frommap/building.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "grammars/kb/syntax_errors.hpp"

namespace tino::frommap {

namespace {

using map::Point;
using map::Segment;

double distance(Point a, Point b) { return std::hypot(a.x - b.x, a.y - b.y); }

// The point of the segment nearest to p (runtime/behaviors/artifacts.cpp's project()).
Point project(Point p, const Segment& s) {
  const double dx = s.b.x - s.a.x, dy = s.b.y - s.a.y;
  const double length2 = dx * dx + dy * dy;
  if (length2 == 0) return s.a;
  const double t = std::clamp(((p.x - s.a.x) * dx + (p.y - s.a.y) * dy) / length2, 0.0, 1.0);
  return {s.a.x + t * dx, s.a.y + t * dy};
}

// Two corridors meet where ends of their centre lines touch, within half the
// wider one's width: the rule the runtime's FollowCorridor(a, b) follows
// (runtime/behaviors/artifacts.cpp's junction()).
std::optional<Point> junction_point(const map::Corridor& a, const map::Corridor& b) {
  double best = std::numeric_limits<double>::infinity();
  Point where;
  for (const Point& p : {a.centre_line.a, a.centre_line.b})
    for (const Point& q : {b.centre_line.a, b.centre_line.b})
      if (const double d = distance(p, q); d < best) {
        best = d;
        where = {(p.x + q.x) / 2, (p.y + q.y) / 2};
      }
  if (best > std::max(a.width_mm, b.width_mm) / 2) return std::nullopt;
  return where;
}

// Both ends of the gap on one side of the room's rectangle.
bool on_boundary(const map::Room& room, const Segment& gap) {
  const double tol = placement_tolerance_mm;
  const auto within = [&](double v, double lo, double hi) { return v >= lo - tol && v <= hi + tol; };
  const auto on_vertical = [&](double x) {
    return std::abs(gap.a.x - x) <= tol && std::abs(gap.b.x - x) <= tol && within(gap.a.y, room.min.y, room.max.y) &&
           within(gap.b.y, room.min.y, room.max.y);
  };
  const auto on_horizontal = [&](double y) {
    return std::abs(gap.a.y - y) <= tol && std::abs(gap.b.y - y) <= tol && within(gap.a.x, room.min.x, room.max.x) &&
           within(gap.b.x, room.min.x, room.max.x);
  };
  return on_vertical(room.min.x) || on_vertical(room.max.x) || on_horizontal(room.min.y) || on_horizontal(room.max.y);
}

bool overlap(const map::Room& a, const map::Room& b) {
  const double tol = placement_tolerance_mm;
  return std::min(a.max.x, b.max.x) - std::max(a.min.x, b.min.x) > tol &&
         std::min(a.max.y, b.max.y) - std::max(a.min.y, b.min.y) > tol;
}

bool is_kb_name(std::string_view text) {
  const auto start = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; };
  if (text.empty() || !start(text.front())) return false;
  const bool chars = std::all_of(text.begin(), text.end(), [&](char c) { return start(c) || (c >= '0' && c <= '9'); });
  return chars && !grammar::is_reserved_word(text);
}

std::string metres(double mm) { return fmt::format("{:.2f} m", mm / 1000); }

class Reader {
 public:
  Reader(const bindings::LocatedMap& located, const SourceManager& sources, DiagnosticEngine& diagnostics)
      : located_(located), map_(located.map), sources_(sources), diagnostics_(diagnostics) {}

  std::optional<Building> read() {
    building_.map = &map_;
    for (const auto& c : map_.corridors) building_.corridors.push_back(&c);
    for (const auto& r : map_.rooms) building_.rooms.push_back(&r);
    if (map_.corridors.empty())
      diagnostics_.error(
          fmt::format("the map {} has no TinoCorridor: --from-map needs at least one corridor", located_.path),
          SourceLoc{located_.file, 0, 0, 0});
    check_names();
    for (const auto& door : map_.doors) read_door(door);
    check_rooms();
    find_junctions();
    if (diagnostics_.error_count() > errors_before_) return std::nullopt;
    return std::move(building_);
  }

 private:
  SourceLoc at(std::string_view label) const { return located_.object_loc(sources_, label); }

  void check_names() {
    const auto check = [&](const std::string& name, std::string_view type) {
      if (!is_kb_name(name))
        diagnostics_.error(fmt::format("the {} `{}` cannot be a KB name", type, name), at(name))
            .note("a KB name is letters, digits and `_`, not starting with a digit, and not a "
                              "reserved word (docs/language.md)");
    };
    for (const auto& c : map_.corridors) check(c.name, "TinoCorridor");
    for (const auto& r : map_.rooms) check(r.name, "TinoRoom");
    for (const auto& d : map_.doors) check(d.name, "TinoDoor");
  }

  void read_door(const map::Door& door) {
    // The map reader has checked that both places exist.
    const map::Corridor* corridor = map_.find_corridor(door.joins[0]);
    const map::Room* room = map_.find_room(door.joins[1]);
    if (!corridor || !room) {
      Diagnostic& d = diagnostics_.error(fmt::format("door `{}` joins `{}` and `{}`, not a corridor and a room",
                                                     door.name, door.joins[0], door.joins[1]),
                                         at(door.name));
      if (map_.find_room(door.joins[0]) && map_.find_corridor(door.joins[1]))
        d.help(fmt::format("write the corridor first, `joins={},{}`: EnterDoor goes from a door's "
                                       "first place into its second",
                                       door.joins[1], door.joins[0]));
      else
        d.note("the standard vocabulary's EnterDoor and ExitDoor go between a corridor and a room");
      return;
    }
    bool placed = true;
    if (!on_boundary(*room, door.gap)) {
      diagnostics_
          .error(fmt::format("the gap of door `{}` is not on the boundary of its room `{}`", door.name, room->name),
                 at(door.name))
          .note(fmt::format("`{}` is the rectangle ({}, {}) to ({}, {})", room->name, room->min.x,
                                        room->min.y, room->max.x, room->max.y), at(room->name));
      placed = false;
    }
    const Point gap_mid = door.gap.midpoint();
    const Point approach = project(gap_mid, corridor->centre_line);
    if (const double off = distance(gap_mid, approach); off > corridor->width_mm / 2 + placement_tolerance_mm) {
      diagnostics_
          .error(fmt::format("the gap of door `{}` is {} from the centre line of `{}`, not on its side ({} "
                             "from it, half the corridor's width)",
                             door.name, metres(off), corridor->name, metres(corridor->width_mm / 2)),
                 at(door.name))
          .note(fmt::format("`{}` is defined here", corridor->name), at(corridor->name));
      placed = false;
    }
    if (!placed) return;
    // Into the room: along the gap's normal, on the side of the room's centre.
    const double length = door.gap.length();
    Point normal{-(door.gap.b.y - door.gap.a.y) / length, (door.gap.b.x - door.gap.a.x) / length};
    const Point centre{(room->min.x + room->max.x) / 2, (room->min.y + room->max.y) / 2};
    if ((centre.x - gap_mid.x) * normal.x + (centre.y - gap_mid.y) * normal.y < 0) normal = {-normal.x, -normal.y};
    building_.doors.push_back({door.name,
                               corridor->name,
                               room->name,
                               gap_mid,
                               approach,
                               {gap_mid.x + door_depth_mm * normal.x, gap_mid.y + door_depth_mm * normal.y}});
  }

  void check_rooms() {
    for (std::size_t i = 0; i < map_.rooms.size(); ++i) {
      const map::Room& room = map_.rooms[i];
      const bool has_door = std::any_of(map_.doors.begin(), map_.doors.end(), [&](const map::Door& d) {
        return d.joins[0] == room.name || d.joins[1] == room.name;
      });
      if (!has_door)
        diagnostics_.error(fmt::format("room `{}` has no door", room.name), at(room.name))
            .help("add a TinoDoor with `joins=<corridor>,<room>` in its description");
      for (std::size_t j = 0; j < i; ++j) {
        if (!overlap(map_.rooms[j], room)) continue;
        diagnostics_.error(fmt::format("room `{}` overlaps room `{}`", room.name, map_.rooms[j].name), at(room.name))
            .note(fmt::format("`{}` is defined here", map_.rooms[j].name), at(map_.rooms[j].name));
      }
    }
  }

  void find_junctions() {
    const auto& corridors = map_.corridors;
    for (std::size_t i = 0; i < corridors.size(); ++i) {
      for (std::size_t j = i + 1; j < corridors.size(); ++j) {
        if (auto where = junction_point(corridors[i], corridors[j])) {
          building_.junctions.push_back({corridors[i].name, corridors[j].name, *where});
          continue;
        }
        warn_if_t_junction(corridors[i], corridors[j]);
        warn_if_t_junction(corridors[j], corridors[i]);
      }
    }
    for (const auto& c : corridors)
      if (building_.doors_of_corridor(c.name).empty() && building_.junctions_of(c.name).empty())
        diagnostics_.warning(fmt::format("corridor `{}` has no door and meets no other corridor", c.name), at(c.name));
  }

  // An end of `a` on the middle of `b`: a junction the runtime cannot follow.
  void warn_if_t_junction(const map::Corridor& a, const map::Corridor& b) {
    for (const Point& end : {a.centre_line.a, a.centre_line.b}) {
      if (distance(end, project(end, b.centre_line)) > std::max(a.width_mm, b.width_mm) / 2) continue;
      diagnostics_
          .warning(fmt::format("corridor `{}` ends on the middle of `{}`: no move is generated between them", a.name,
                               b.name),
                   at(a.name))
          .note(fmt::format("the runtime's FollowCorridor meets corridors at the ends of their centre "
                           "lines; split `{}` there into two corridors",
                           b.name));
      return;
    }
  }

  const bindings::LocatedMap& located_;
  const map::Map& map_;
  const SourceManager& sources_;
  DiagnosticEngine& diagnostics_;
  std::size_t errors_before_ = diagnostics_.error_count();
  Building building_;
};

}  // namespace

std::vector<const DoorLink*> Building::doors_of_corridor(const std::string& corridor) const {
  std::vector<const DoorLink*> out;
  for (const DoorLink& d : doors)
    if (d.corridor == corridor) out.push_back(&d);
  return out;
}

std::vector<const DoorLink*> Building::doors_of_room(const std::string& room) const {
  std::vector<const DoorLink*> out;
  for (const DoorLink& d : doors)
    if (d.room == room) out.push_back(&d);
  return out;
}

std::vector<const Junction*> Building::junctions_of(const std::string& corridor) const {
  std::vector<const Junction*> out;
  for (const Junction& j : junctions)
    if (j.a == corridor || j.b == corridor) out.push_back(&j);
  return out;
}

std::optional<Building> read_building(const bindings::LocatedMap& located, const SourceManager& sources,
                                      DiagnosticEngine& diagnostics) {
  return Reader(located, sources, diagnostics).read();
}

}  // namespace tino::frommap
