#include "generator/ring_building.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

namespace tino::bench {

namespace {

// Millimetres. A column is a room's width; corridors are 2 m wide.
constexpr int column_width = 5000;
constexpr int margin = 2000;  // the vertical corridors' strip on either side
constexpr int room_depth = 5000;
constexpr int corridor_width = 2000;
constexpr int gap = 900;                                                 // a door's opening
constexpr int bottom_centre = room_depth + corridor_width / 2;           // y of the bottom row
constexpr int top_centre = bottom_centre + corridor_width + room_depth;  // y of the top row
constexpr int height = top_centre + corridor_width / 2 + room_depth;

struct Wall {
  int x1, y1, x2, y2;
};

class Generator {
 public:
  explicit Generator(int rooms) : rooms_(std::max(rooms, 1)), columns_((rooms_ + 2) / 3) {}

  RingBuilding run() {
    const int width = 2 * margin + columns_ * column_width;
    // Corridors: the top row 1..n, the bottom row n+1..2n, then the left and right ones.
    for (int c = 0; c < columns_; ++c) row_segment(c, top_centre);
    for (int c = 0; c < columns_; ++c) row_segment(c, bottom_centre);
    vertical(margin / 2);
    vertical(width - margin / 2);
    for (int k = 0; k < rooms_; ++k) room(k / 3, k % 3);
    walls_.push_back({0, 0, width, 0});
    walls_.push_back({width, 0, width, height});
    walls_.push_back({width, height, 0, height});
    walls_.push_back({0, height, 0, 0});

    std::string text = "2D-Map\n";
    text += fmt::format(
        "MinPos: 0 0\nMaxPos: {0} {1}\nLineMinPos: 0 0\nLineMaxPos: {0} {1}\nNumLines: {2}\n"
        "Resolution: 100\n",
        width, height, walls_.size());
    text +=
        "MapInfo: BoundaryType Name=TinoCorridor \"Label=Corridor\" \"Desc=centre line; width=<mm> in the description\"\n"
        "MapInfo: SectorType Name=TinoRoom \"Label=Room\" \"Desc=room rectangle\"\n"
        "MapInfo: BoundaryType Name=TinoDoor \"Label=Door\" \"Desc=door gap; joins=<place>,<place> in the description\"\n";
    text += fmt::format("Cairn: RobotHome {} {} 0 \"\" ICON \"RobotHome\"\n", margin + column_width / 2, top_centre);
    text += cairns_;
    text += "LINES\n";
    for (const Wall& w : walls_) text += fmt::format("{} {} {} {}\n", w.x1, w.y1, w.x2, w.y2);
    text += "DATA\n";
    return {std::move(text), corridor_count_, door_count_, "Corridor1",
            fmt::format("Room{}", (rooms_ - 1) / 3 * 3 + 1)};
  }

 private:
  static int left(int column) { return margin + column * column_width; }
  std::string top_segment(int column) const { return fmt::format("Corridor{}", column + 1); }
  std::string bottom_segment(int column) const { return fmt::format("Corridor{}", columns_ + column + 1); }

  void corridor(int x1, int y1, int x2, int y2) {
    ++corridor_count_;
    cairns_ += fmt::format("Cairn: TinoCorridor {} {} {} \"width={}\" ICON \"Corridor{}\" {} {} {} {}\n", (x1 + x2) / 2,
                           (y1 + y2) / 2, x1 == x2 ? 90 : 0, corridor_width, corridor_count_, x1, y1, x2, y2);
  }

  // The row's segments meet end to end; the outer ones reach the vertical corridors' centre lines.
  void row_segment(int column, int y) {
    const int x1 = column == 0 ? margin / 2 : left(column);
    const int x2 = column == columns_ - 1 ? left(columns_) + margin / 2 : left(column + 1);
    corridor(x1, y, x2, y);
  }

  void vertical(int x) { corridor(x, bottom_centre, x, top_centre); }

  // slot 0: between the rows, doors onto both; 1: above the top row; 2: below the bottom row.
  void room(int column, int slot) {
    const int x1 = left(column), x2 = left(column + 1);
    const int low = slot == 0 ? bottom_centre + corridor_width / 2 : slot == 1 ? top_centre + corridor_width / 2 : 0;
    const int high = low + room_depth;
    const std::string name = fmt::format("Room{}", ++room_count_);
    cairns_ += fmt::format("Cairn: TinoRoom {} {} 0 \"\" ICON \"{}\" {} {} {} {}\n", (x1 + x2) / 2, (low + high) / 2,
                           name, x1, low, x2, high);
    // A room between the rows opens onto the top row in even columns and the
    // bottom row in odd ones; the far room onto both.
    const bool far = slot == 0 && column == columns_ - 1;
    const bool door_below = slot == 1 || (slot == 0 && (far || column % 2 == 1));
    const bool door_above = slot == 2 || (slot == 0 && (far || column % 2 == 0));
    if (door_below) door(column, low, slot == 0 ? bottom_segment(column) : top_segment(column), name);
    if (door_above) door(column, high, slot == 0 ? top_segment(column) : bottom_segment(column), name);
    side(x1, low, x2, low, door_below);
    side(x1, high, x2, high, door_above);
    walls_.push_back({x1, low, x1, high});
    walls_.push_back({x2, low, x2, high});
  }

  void door(int column, int y, const std::string& corridor, const std::string& room) {
    const int mid = left(column) + column_width / 2;
    cairns_ += fmt::format("Cairn: TinoDoor {} {} 90 \"joins={},{}\" ICON \"Door{}\" {} {} {} {}\n", mid, y, corridor,
                           room, ++door_count_, mid - gap / 2, y, mid + gap / 2, y);
  }

  // A horizontal wall, with the door's gap in its middle when it has one.
  void side(int x1, int y, int x2, int, bool with_door) {
    if (!with_door) {
      walls_.push_back({x1, y, x2, y});
      return;
    }
    const int mid = (x1 + x2) / 2;
    walls_.push_back({x1, y, mid - gap / 2, y});
    walls_.push_back({mid + gap / 2, y, x2, y});
  }

  int rooms_, columns_;
  int corridor_count_ = 0, door_count_ = 0, room_count_ = 0;
  std::string cairns_;
  std::vector<Wall> walls_;
};

}  // namespace

RingBuilding ring_building_map(int rooms) { return Generator(rooms).run(); }

}  // namespace tino::bench
