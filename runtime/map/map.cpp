#include "map/map.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "map/tokens.hpp"

namespace tino::map {

double Segment::length() const { return std::hypot(b.x - a.x, b.y - a.y); }

MapError::MapError(std::string file, int line, std::string message)
    : std::runtime_error(line > 0 ? fmt::format("{}:{}: {}", file, line, message) : fmt::format("{}: {}", file, message)),
      file_(std::move(file)), message_(std::move(message)), line_(line) {}

namespace {

// key=value pairs of a Tino Cairn's description: "width=2000", "joins=A,B".
std::map<std::string, std::string, std::less<>> description_fields(std::string_view text) {
  std::map<std::string, std::string, std::less<>> out;
  for (const auto& word : split_words(text, " ;")) {
    const auto eq = word.find('=');
    if (eq == std::string::npos) continue;
    out[word.substr(0, eq)] = word.substr(eq + 1);
  }
  return out;
}

class Parser {
 public:
  Parser(std::string_view text, std::string_view file) : text_(text), file_(file) {}

  Map run() {
    Map map;
    std::istringstream in{std::string(text_)};
    std::string raw;
    enum class Section { header, lines, data } section = Section::header;
    while (std::getline(in, raw)) {
      ++line_;
      if (!raw.empty() && raw.back() == '\r') raw.pop_back();
      const std::string_view l = trim(raw);
      if (line_ == 1) {
        if (l != "2D-Map") fail("the first line must be `2D-Map`");
        continue;
      }
      if (l.empty() || l.front() == '#' || l.front() == ';') continue;
      if (l == "LINES") { section = Section::lines; continue; }
      if (l == "DATA") { section = Section::data; continue; }
      if (section == Section::lines) {
        const auto v = numbers(l, "wall line");
        if (v.size() != 4) fail(fmt::format("a wall line needs 4 numbers (x1 y1 x2 y2), found {}", v.size()));
        map.lines.push_back({{v[0], v[1]}, {v[2], v[3]}});
        continue;
      }
      if (section == Section::data) {
        const auto v = numbers(l, "data point");
        if (v.size() != 2) fail(fmt::format("a data point needs 2 numbers (x y), found {}", v.size()));
        map.points.push_back({v[0], v[1]});
        continue;
      }
      header(map, l);
    }
    if (line_ == 0) fail("empty file: the first line must be `2D-Map`");
    build_objects(map);
    return map;
  }

 private:
  [[noreturn]] void fail(std::string message, int line = 0) const {
    throw MapError(std::string(file_), line ? line : line_, std::move(message));
  }

  std::vector<double> numbers(std::string_view text, std::string_view what) const {
    std::vector<double> out;
    for (const auto& word : split_words(text, " \t")) {
      const auto v = parse_number(word);
      if (!v) fail(fmt::format("`{}` is not a number in a {}", word, what));
      out.push_back(*v);
    }
    return out;
  }

  Point point_value(std::string_view rest, std::string_view key) const {
    const auto v = numbers(rest, key);
    if (v.size() != 2) fail(fmt::format("`{}` needs two numbers", key));
    return {v[0], v[1]};
  }

  void header(Map& map, std::string_view l) {
    const auto colon = l.find(':');
    if (colon == std::string_view::npos) fail(fmt::format("unexpected line `{}` before LINES", l));
    const auto key = l.substr(0, colon);
    const auto rest = trim(l.substr(colon + 1));
    if (key == "MinPos") map.min_pos = point_value(rest, key);
    else if (key == "MaxPos") map.max_pos = point_value(rest, key);
    else if (key == "LineMinPos") map.line_min_pos = point_value(rest, key);
    else if (key == "LineMaxPos") map.line_max_pos = point_value(rest, key);
    else if (key == "Resolution") {
      const auto v = numbers(rest, key);
      if (v.size() != 1) fail("`Resolution` needs one number");
      map.resolution_mm = v[0];
    } else if (key == "MapInfo") map.map_info.emplace_back(rest);
    else if (key == "Cairn") map.cairns.push_back(cairn(rest));
    // NumPoints, NumLines, PointsAreSorted, Sources and the rest are hints
    // for readers that preallocate: the sections themselves are the truth.
  }

  Cairn cairn(std::string_view rest) const {
    std::vector<Token> tokens;
    try {
      tokens = tokenize(rest);
    } catch (const std::invalid_argument& e) {
      fail(fmt::format("in a Cairn: {}", e.what()));
    }
    // Type X Y Th "desc" ICON "label" [extra numbers]
    if (tokens.size() < 7) fail("a Cairn needs: Type X Y Th \"description\" ICON \"label\"");
    Cairn c;
    c.line = line_;
    c.type = tokens[0].text;
    const auto x = parse_number(tokens[1].text), y = parse_number(tokens[2].text), th = parse_number(tokens[3].text);
    if (!x || !y || !th) fail(fmt::format("Cairn `{}`: X, Y and Th must be numbers", c.type));
    c.pose = {*x, *y, *th};
    if (!tokens[4].quoted) fail(fmt::format("Cairn `{}`: the description must be quoted (\"\" for none)", c.type));
    c.description = tokens[4].text;
    c.icon = tokens[5].text;
    if (!tokens[6].quoted) fail(fmt::format("Cairn `{}`: the label must be quoted", c.type));
    c.label = tokens[6].text;
    for (std::size_t i = 7; i < tokens.size(); ++i) {
      const auto v = parse_number(tokens[i].text);
      if (!v) fail(fmt::format("Cairn `{}` \"{}\": `{}` is not a number", c.type, c.label, tokens[i].text));
      c.extra.push_back(*v);
    }
    return c;
  }

  void build_objects(Map& map) const {
    std::map<std::string, int, std::less<>> names;  // name -> line, for duplicates
    const auto claim = [&](const Cairn& c) {
      if (c.label.empty()) fail(fmt::format("a {} needs a name in its label", c.type), c.line);
      const auto [it, fresh] = names.emplace(c.label, c.line);
      if (!fresh) fail(fmt::format("`{}` is defined twice (first on line {})", c.label, it->second), c.line);
    };
    const auto four = [&](const Cairn& c) {
      if (c.extra.size() != 4)
        fail(fmt::format("{} \"{}\" needs 4 trailing numbers (x1 y1 x2 y2), found {}", c.type, c.label, c.extra.size()), c.line);
    };
    for (const auto& c : map.cairns) {
      if (c.type == "TinoCorridor") {
        claim(c);
        four(c);
        const auto fields = description_fields(c.description);
        const auto width = fields.find("width");
        const auto w = width == fields.end() ? std::nullopt : parse_number(width->second);
        if (!w || *w <= 0) fail(fmt::format("TinoCorridor \"{}\" needs \"width=<mm>\" in its description", c.label), c.line);
        map.corridors.push_back({c.label, {{c.extra[0], c.extra[1]}, {c.extra[2], c.extra[3]}}, *w});
      } else if (c.type == "TinoRoom") {
        claim(c);
        four(c);
        map.rooms.push_back({c.label,
                             {std::min(c.extra[0], c.extra[2]), std::min(c.extra[1], c.extra[3])},
                             {std::max(c.extra[0], c.extra[2]), std::max(c.extra[1], c.extra[3])}});
      } else if (c.type == "TinoDoor") {
        claim(c);
        four(c);
        const auto fields = description_fields(c.description);
        const auto joins = fields.find("joins");
        const auto places = joins == fields.end() ? std::vector<std::string>{} : split_words(joins->second, ",");
        if (places.size() != 2)
          fail(fmt::format("TinoDoor \"{}\" needs \"joins=<place>,<place>\" in its description", c.label), c.line);
        map.doors.push_back({c.label, {{c.extra[0], c.extra[1]}, {c.extra[2], c.extra[3]}}, {places[0], places[1]}});
      } else if (c.type == "TinoLight") {
        claim(c);
        const auto fields = description_fields(c.description);
        const auto room = fields.find("room");
        if (room == fields.end() || room->second.empty())
          fail(fmt::format("TinoLight \"{}\" needs \"room=<room>\" in its description", c.label), c.line);
        const auto state = fields.find("state");
        if (state != fields.end() && state->second != "on" && state->second != "off")
          fail(fmt::format("TinoLight \"{}\": state is `on` or `off`, not `{}`", c.label, state->second), c.line);
        map.lights.push_back({c.label, room->second, {c.pose.x_mm, c.pose.y_mm}, state != fields.end() && state->second == "on"});
      } else if (c.type == "TinoPackage") {
        claim(c);
        map.packages.push_back({c.label, {c.pose.x_mm, c.pose.y_mm}});
      }
    }
    for (const auto& d : map.doors) {
      const Cairn* c = map.find_cairn(d.name);
      for (const auto& place : d.joins)
        if (!map.find_corridor(place) && !map.find_room(place))
          fail(fmt::format("door \"{}\" joins `{}`, which is no TinoCorridor or TinoRoom of this map", d.name, place), c->line);
      if (d.width_mm() <= 0) fail(fmt::format("door \"{}\" has an empty gap", d.name), c->line);
    }
    std::map<std::string, std::string, std::less<>> lit;  // room -> its light
    for (const auto& l : map.lights) {
      const int line = map.find_cairn(l.name)->line;
      const Room* room = map.find_room(l.room);
      if (!room) fail(fmt::format("light \"{}\" is in `{}`, which is no TinoRoom of this map", l.name, l.room), line);
      if (!room->contains(l.where))
        fail(fmt::format("light \"{}\" at ({}, {}) stands outside its room `{}`", l.name, l.where.x, l.where.y, l.room), line);
      const auto [it, fresh] = lit.emplace(l.room, l.name);
      if (!fresh) fail(fmt::format("`{}` has two lights, \"{}\" and \"{}\"", l.room, it->second, l.name), line);
    }
    for (const auto& p : map.packages)
      if (map.place_at(p.where).empty())
        fail(fmt::format("package \"{}\" at ({}, {}) lies in no room or corridor", p.name, p.where.x, p.where.y),
             map.find_cairn(p.name)->line);
  }

  std::string_view text_, file_;
  int line_ = 0;
};

}  // namespace

std::optional<Pose> Map::robot_home() const {
  for (const auto& c : cairns)
    if (c.type == "RobotHome") return c.pose;
  return std::nullopt;
}

const Corridor* Map::find_corridor(std::string_view name) const {
  const auto it = std::find_if(corridors.begin(), corridors.end(), [&](const auto& c) { return c.name == name; });
  return it == corridors.end() ? nullptr : &*it;
}
const Room* Map::find_room(std::string_view name) const {
  const auto it = std::find_if(rooms.begin(), rooms.end(), [&](const auto& r) { return r.name == name; });
  return it == rooms.end() ? nullptr : &*it;
}
const Door* Map::find_door(std::string_view name) const {
  const auto it = std::find_if(doors.begin(), doors.end(), [&](const auto& d) { return d.name == name; });
  return it == doors.end() ? nullptr : &*it;
}
const Light* Map::light_of(std::string_view room) const {
  const auto it = std::find_if(lights.begin(), lights.end(), [&](const auto& l) { return l.room == room; });
  return it == lights.end() ? nullptr : &*it;
}
const Package* Map::find_package(std::string_view name) const {
  const auto it = std::find_if(packages.begin(), packages.end(), [&](const auto& p) { return p.name == name; });
  return it == packages.end() ? nullptr : &*it;
}
const Cairn* Map::find_cairn(std::string_view label) const {
  const auto it = std::find_if(cairns.begin(), cairns.end(), [&](const auto& c) { return c.label == label; });
  return it == cairns.end() ? nullptr : &*it;
}

std::pair<Point, Point> Map::bounds() const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Point lo{inf, inf}, hi{-inf, -inf};
  const auto add = [&](Point p) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  };
  for (const auto& s : lines) { add(s.a); add(s.b); }
  for (const auto& p : points) add(p);
  for (const auto& r : rooms) { add(r.min); add(r.max); }
  for (const auto& c : cairns) add({c.pose.x_mm, c.pose.y_mm});
  if (lo.x > hi.x) return {{0, 0}, {0, 0}};
  return {lo, hi};
}

std::string Map::place_at(Point p) const {
  for (const auto& r : rooms)
    if (r.contains(p)) return r.name;
  for (const auto& c : corridors) {
    // Within half the width of the centre line segment.
    const double dx = c.centre_line.b.x - c.centre_line.a.x, dy = c.centre_line.b.y - c.centre_line.a.y;
    const double len2 = dx * dx + dy * dy;
    double t = len2 > 0 ? ((p.x - c.centre_line.a.x) * dx + (p.y - c.centre_line.a.y) * dy) / len2 : 0;
    t = std::clamp(t, 0.0, 1.0);
    const double d = std::hypot(p.x - (c.centre_line.a.x + t * dx), p.y - (c.centre_line.a.y + t * dy));
    if (d <= c.width_mm / 2) return c.name;
  }
  return "";
}

Map parse_map(std::string_view text, std::string_view file_name) { return Parser(text, file_name).run(); }

Map load_map(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MapError(path.string(), 0, "cannot open the map file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parse_map(buffer.str(), path.string());
}

}  // namespace tino::map
