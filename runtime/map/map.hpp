#pragma once
// The 2D-Map world format (MobileSim's and the vendor's mapping tools'):
// walls as LINES and DATA points, named objects as Cairn entries. Tino adds
// three Cairn types for what the KB talks about (see docs/pioneer.md):
//
//   Cairn: TinoCorridor X Y Th "width=2000" ICON "Corridor1" x1 y1 x2 y2   (centre line)
//   Cairn: TinoRoom     X Y Th ""           ICON "Room10"    x1 y1 x2 y2   (rectangle corners)
//   Cairn: TinoDoor     X Y Th "joins=Corridor1,Room10" ICON "Door2" x1 y1 x2 y2  (gap ends)
//   Cairn: TinoLight    X Y Th "room=Room10 state=on" ICON "LightRoom10"  (the lamp; off by default)
//   Cairn: TinoPackage  X Y Th "" ICON "Package1"                          (where it lies)
//
// Extra values ride in the standard four trailing coordinates and the
// description string, so ARIA's map reader and MobileSim load the file.

#include <array>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/geometry.hpp"

namespace tino::map {

using Point = geometry::Point;
struct Segment {
  Point a, b;
  double length() const;
  Point midpoint() const { return {(a.x + b.x) / 2, (a.y + b.y) / 2}; }
};
// A cairn's pose as the map file writes it, in degrees; the runtime's pose
// is geometry::Pose (a map reader keeps the file's words, the runtime
// converts them once, where it places the robot).
struct Pose {
  double x_mm = 0, y_mm = 0, th_deg = 0;
};

struct Cairn {
  std::string type;            // "RobotHome", "TinoDoor", ...
  Pose pose;
  std::string description;
  std::string icon;            // the word after the description, "ICON" in practice
  std::string label;           // the object's name
  std::vector<double> extra;   // trailing numbers (four for lines and areas)
  int line = 0;                // 1-based line in the file
};

struct Corridor {
  std::string name;
  Segment centre_line;         // end points at the corridor's ends or junctions
  double width_mm = 0;
};
struct Room {
  std::string name;
  Point min, max;              // axis-aligned rectangle
  bool contains(Point p) const { return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y; }
};
struct Door {
  std::string name;
  Segment gap;                 // the opening; a closed door is a wall across it
  std::array<std::string, 2> joins;  // the two places, as named in the KB
  double width_mm() const { return gap.length(); }
};

// A room's lamp, seen by the robot's photocell (DetectLight). One per room.
struct Light {
  std::string name;
  std::string room;            // the TinoRoom it lights; the lamp stands inside it
  Point where;
  bool on = false;             // at the start of a run
};
// A package the robot can pick up with its gripper (PickUp/PutDown).
struct Package {
  std::string name;
  Point where;                 // in a room or corridor of the map
};

struct Map {
  std::optional<Point> min_pos, max_pos, line_min_pos, line_max_pos;
  double resolution_mm = 0;
  std::vector<std::string> map_info;
  std::vector<Segment> lines;
  std::vector<Point> points;
  std::vector<Cairn> cairns;
  std::vector<Corridor> corridors;
  std::vector<Room> rooms;
  std::vector<Door> doors;
  std::vector<Light> lights;
  std::vector<Package> packages;

  std::optional<Pose> robot_home() const;  // the first RobotHome, as MobileSim picks it
  const Corridor* find_corridor(std::string_view name) const;
  const Room* find_room(std::string_view name) const;
  const Door* find_door(std::string_view name) const;
  const Light* light_of(std::string_view room) const;
  const Package* find_package(std::string_view name) const;
  const Cairn* find_cairn(std::string_view label) const;
  // Bounding box of lines, points and Tino objects.
  std::pair<Point, Point> bounds() const;
  // The corridor or room containing a point ("" if none); rooms win ties.
  std::string place_at(Point p) const;
};

class MapError : public std::runtime_error {
 public:
  MapError(std::string file, int line, std::string message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& message() const { return message_; }
 private:
  std::string file_, message_;
  int line_;
};

// Throws MapError ("file:line: message") on anything it cannot read.
Map parse_map(std::string_view text, std::string_view file_name = "<map>");
Map load_map(const std::filesystem::path& path);

}  // namespace tino::map
