#include "frommap/kb_writer.hpp"

#include <fmt/format.h>

#include "frommap/path_costs.hpp"

namespace tino::frommap {

namespace {

constexpr std::size_t line_width = 100;

using Row = std::vector<std::string>;

// `head` then the items separated by ", ", wrapped at line_width with
// continuation lines indented by `indent`, then `tail`.
std::string wrapped(const std::string& head, const std::vector<std::string>& items, const std::string& tail,
                    std::size_t indent = 4) {
  std::string out = head;
  std::size_t column = head.size();
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string piece = items[i] + (i + 1 < items.size() ? "," : "");
    if (i > 0) {
      if (column + 1 + piece.size() > line_width) {
        out += '\n';
        out.append(indent, ' ');
        column = indent;
      } else {
        out += ' ';
        ++column;
      }
    }
    out += piece;
    column += piece.size();
  }
  return out + tail;
}

// `${V}` replaced by the row's values.
std::string substitute(std::string text, const std::vector<std::string>& variables, const Row& row) {
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const std::string reference = "${" + variables[i] + "}";
    for (auto at = text.find(reference); at != std::string::npos; at = text.find(reference, at + row[i].size()))
      text.replace(at, reference.size(), row[i]);
  }
  return text;
}

// The body once per row: as a family when there are two rows or more (it is
// shorter), written out for a single row.
std::string family(const std::vector<std::string>& variables, const std::vector<Row>& rows,
                   const std::vector<std::string>& body) {
  if (rows.empty()) return "";
  std::string out;
  if (rows.size() == 1) {
    for (const std::string& line : body) out += substitute(line, variables, rows.front()) + "\n";
    return out;
  }
  std::vector<std::string> items;
  for (const Row& row : rows)
    items.push_back(row.size() == 1 ? row.front() : fmt::format("({})", fmt::join(row, ", ")));
  out += wrapped(fmt::format("for {} in ", fmt::join(variables, ", ")), items, " {\n");
  for (const std::string& line : body) out += line.empty() ? "\n" : "  " + tidy_references(line) + "\n";
  return out + "}\n";
}

std::string disjoint(const std::vector<std::string>& names) {
  if (names.size() < 2) return "";
  return wrapped("disjoint ", names, ";\n", 2);
}

std::string cost(double metres) { return fmt::format("{:.2f}", metres); }

class Writer {
 public:
  Writer(const Building& building, const Names& names) : b_(building), n_(names) {}

  std::string run(const KbText& text) {
    header(text);
    concepts();
    corridor_moves();
    door_moves();
    doors();
    for (const std::string& init : text.init) out_ += fmt::format("\ninit {};\n", init);
    if (!text.goals.empty()) out_ += "\n";
    for (const std::string& goal : text.goals) out_ += fmt::format("goal {};\n", goal);
    return std::move(out_);
  }

 private:
  void header(const KbText& text) {
    out_ += fmt::format(
        "// Written by `tinoc --from-map {0}` (docs/from-map.md): the building of the map,\n"
        "// {1} corridor{2}, {3} room{4}, {5} door{6}. Costs are path lengths in metres, so that a\n"
        "// plan's expected cost is the distance the robot is expected to drive; sensing costs\n"
        "// nothing. A move's start is averaged over the points the robot can be at in its place.\n",
        text.map_path, b_.corridors.size(), b_.corridors.size() == 1 ? "" : "s", b_.rooms.size(),
        b_.rooms.size() == 1 ? "" : "s", b_.doors.size(), b_.doors.size() == 1 ? "" : "s");
    if (text.init.empty() || text.goals.empty()) {
      // The examples name the place of the map's RobotHome, and its last room.
      std::string start = b_.corridors.front()->name;
      if (const auto home = b_.map->robot_home())
        if (std::string place = b_.map->place_at({home->x_mm, home->y_mm}); !place.empty()) start = place;
      out_ += fmt::format(
          "// Write the initial state and the goals (`init {};`{}) or give them to\n"
          "// --from-map with --init and --goal.\n",
          start, b_.rooms.empty() ? "" : fmt::format(", `goal {};`", b_.rooms.back()->name));
    }
  }

  void concepts() {
    out_ += "\nconcept Corridor, Room;\ndisjoint Corridor, Room;\n\n";
    std::vector<Row> rows;
    std::vector<std::string> corridor_names, room_names;
    for (const auto* c : b_.corridors) {
      rows.push_back({n_.corridors.value(c->name)});
      corridor_names.push_back(c->name);
    }
    out_ += family({"C"}, rows, {n_.corridors.full_template("C") + " ≤ Corridor;"});
    out_ += disjoint(corridor_names);
    rows.clear();
    for (const auto* r : b_.rooms) {
      rows.push_back({n_.rooms.value(r->name)});
      room_names.push_back(r->name);
    }
    if (!rows.empty()) out_ += "\n";
    out_ += family({"R"}, rows, {n_.rooms.full_template("R") + " ≤ Room;"});
    out_ += disjoint(room_names);
    if (b_.doors.empty()) return;
    out_ += "\n// Close to a door: where the robot following its corridor stops for it.\n";
    rows.clear();
    for (const DoorLink& d : b_.doors) rows.push_back({n_.doors.value(d.door), n_.corridors.value(d.corridor)});
    out_ += family({"D", "C"}, rows,
                   {"CloseTo" + n_.doors.full_template("D") + " ≤ " + n_.corridors.full_template("C") + ";"});
    for (const auto* c : b_.corridors) {
      std::vector<std::string> close;
      for (const DoorLink* d : b_.doors_of_corridor(c->name)) close.push_back(n_.close_to(d->door));
      out_ += disjoint(close);
    }
  }

  void corridor_moves() {
    if (b_.junctions.empty()) return;
    out_ += "\n// Following a corridor to another, up to their junction (FollowCorridor).\n";
    std::vector<Row> rows;
    for (const Junction& j : b_.junctions) {
      for (const auto& [from, to] : {std::pair{j.a, j.b}, std::pair{j.b, j.a}}) {
        out_ += fmt::format("moving {} = FollowCorridor({}, {}) cost {};\n", n_.follow_to_corridor(from, to), from, to,
                            cost(junction_cost_m(b_, *b_.map->find_corridor(from), j)));
        rows.push_back({n_.corridors.value(from), n_.corridors.value(to)});
      }
    }
    const std::string a = n_.corridors.full_template("A"), b = n_.corridors.full_template("B");
    const std::string action = "Follow" + n_.corridors.short_template("A") + "To" + n_.corridors.short_template("B");
    out_ += family({"A", "B"}, rows, {fmt::format("{} ↦ ∃ₖ {} ⊓ ∀{}.{};", a, action, action, b)});
  }

  void door_moves() {
    if (b_.doors.empty()) return;
    out_ += "\n// Following a corridor to one of its doors.\n";
    std::vector<Row> rows;
    for (const DoorLink& d : b_.doors) {
      out_ += fmt::format("moving {} = FollowCorridor({}, {}) cost {};\n", n_.follow_to_door(d.corridor, d.door),
                          d.corridor, d.door, cost(door_approach_cost_m(b_, *b_.map->find_corridor(d.corridor), d)));
      rows.push_back({n_.corridors.value(d.corridor), n_.doors.value(d.door)});
    }
    const std::string c = n_.corridors.full_template("C");
    const std::string action = "Follow" + n_.corridors.short_template("C") + "To" + n_.doors.short_template("D");
    out_ += family({"C", "D"}, rows,
                   {fmt::format("{} ↦ ∃ₖ {} ⊓ ∀{}.CloseTo{};", c, action, action, n_.doors.full_template("D"))});
  }

  void doors() {
    if (b_.doors.empty()) return;
    out_ +=
        "\n// Each door joins a corridor and a room: it can be entered and exited when it is\n"
        "// known to be open, and sensed from either side; knowing that it is open persists\n"
        "// through moving, knowing that it is closed does not (as in kb/office.kb).\n";
    std::vector<Row> rows;
    for (const DoorLink& d : b_.doors) {
      out_ += fmt::format("moving {} = EnterDoor({}) cost {};\n", n_.enter(d.door), d.door, cost(enter_cost_m(d)));
      out_ += fmt::format("moving {} = ExitDoor({}) cost {};\n", n_.exit(d.door), d.door, cost(exit_cost_m(b_, d)));
      rows.push_back({n_.doors.value(d.door), n_.rooms.value(d.room)});
    }
    const std::string door = n_.doors.full_template("D"), room = n_.rooms.full_template("R");
    const std::string enter = "Enter" + n_.doors.short_template("D"), exit = "Exit" + n_.doors.short_template("D");
    const std::string sense = "SenseOpen" + door, close = "CloseTo" + door, open = "Open" + door;
    out_ += family({"D", "R"}, rows,
                   {fmt::format("sensing {} senses {} / Closed{} = SenseDoor({}) cost 0;", sense, open, door, door), "",
                    fmt::format("{} ⊓ {} ↦ ∃ₖ {} ⊓ ∀{}.{};", close, open, enter, enter, room),
                    fmt::format("{} ⊓ {} ↦ ∃ₖ {} ⊓ ∀{}.{};", room, open, exit, exit, close), "",
                    fmt::format("sense {} when {};", sense, close), fmt::format("sense {} when {};", sense, room), "",
                    fmt::format("persist {} through moving;", open)});
  }

  const Building& b_;
  const Names& n_;
  std::string out_;
};

}  // namespace

std::string write_kb(const Building& building, const Names& names, const KbText& text) {
  return Writer(building, names).run(text);
}

}  // namespace tino::frommap
