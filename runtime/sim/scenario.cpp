#include "sim/scenario.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "map/tokens.hpp"

namespace tino::sim {

std::optional<DoorSetting> parse_door_setting(std::string_view text, std::string& error) {
  const auto eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    error = fmt::format("`{}`: expected <door>=open or <door>=closed", text);
    return std::nullopt;
  }
  const auto state = text.substr(eq + 1);
  if (state != "open" && state != "closed") {
    error = fmt::format("`{}`: a door is `open` or `closed`, not `{}`", text, state);
    return std::nullopt;
  }
  return DoorSetting{std::string(text.substr(0, eq)), state == "open"};
}

std::optional<DoorChange> parse_door_change(std::string_view text, std::string& error) {
  const auto colon = text.find(':');
  const auto time = colon == std::string_view::npos ? std::nullopt : map::parse_number(text.substr(0, colon));
  if (!time || *time < 0) {
    error = fmt::format("`{}`: expected <seconds>:<door>=open|closed", text);
    return std::nullopt;
  }
  auto setting = parse_door_setting(text.substr(colon + 1), error);
  if (!setting) return std::nullopt;
  return DoorChange{*time, *setting};
}

std::optional<LightSetting> parse_light_setting(std::string_view text, std::string& error) {
  const auto eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    error = fmt::format("`{}`: expected <room>=on or <room>=off", text);
    return std::nullopt;
  }
  const auto state = text.substr(eq + 1);
  if (state != "on" && state != "off") {
    error = fmt::format("`{}`: a light is `on` or `off`, not `{}`", text, state);
    return std::nullopt;
  }
  return LightSetting{std::string(text.substr(0, eq)), state == "on"};
}

std::optional<LightChange> parse_light_change(std::string_view text, std::string& error) {
  const auto colon = text.find(':');
  const auto time = colon == std::string_view::npos ? std::nullopt : map::parse_number(text.substr(0, colon));
  if (!time || *time < 0) {
    error = fmt::format("`{}`: expected <seconds>:<room>=on|off", text);
    return std::nullopt;
  }
  auto setting = parse_light_setting(text.substr(colon + 1), error);
  if (!setting) return std::nullopt;
  return LightChange{*time, *setting};
}

std::optional<PackagePlacement> parse_package_placement(std::string_view text, std::string& error) {
  const auto eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0 || eq + 1 == text.size()) {
    error = fmt::format("`{}`: expected <package>=<room>", text);
    return std::nullopt;
  }
  return PackagePlacement{std::string(text.substr(0, eq)), std::string(text.substr(eq + 1))};
}

std::optional<Obstacle> parse_obstacle(std::string_view text, std::string& error) {
  const auto words = map::split_words(text, ",");
  std::vector<double> v;
  for (const auto& w : words)
    if (auto n = map::parse_number(w)) v.push_back(*n);
  if (words.size() != 4 || v.size() != 4) {
    error = fmt::format("`{}`: an obstacle is a box x1,y1,x2,y2 in mm", text);
    return std::nullopt;
  }
  Obstacle o{{std::min(v[0], v[2]), std::min(v[1], v[3])}, {std::max(v[0], v[2]), std::max(v[1], v[3])}};
  if (o.max.x - o.min.x <= 0 || o.max.y - o.min.y <= 0) {
    error = fmt::format("`{}`: the box has no area", text);
    return std::nullopt;
  }
  return o;
}

std::optional<Panel> parse_panel(std::string_view text, std::string& error) {
  const auto words = map::split_words(text, ",");
  std::vector<double> v;
  for (const auto& w : words)
    if (auto n = map::parse_number(w)) v.push_back(*n);
  if (words.size() != 4 || v.size() != 4) {
    error = fmt::format("`{}`: a panel is a segment x1,y1,x2,y2 in mm", text);
    return std::nullopt;
  }
  const Panel panel{{{v[0], v[1]}, {v[2], v[3]}}};
  if (std::hypot(v[2] - v[0], v[3] - v[1]) < 1) {
    error = fmt::format("`{}`: the panel has no length", text);
    return std::nullopt;
  }
  return panel;
}

void apply_initial(const Scenario& scenario, World& world) {
  for (const auto& d : scenario.doors) world.set_door_open(d.door, d.open);
  for (const auto& c : scenario.door_changes)
    if (!world.map().find_door(c.setting.door))
      throw std::invalid_argument(fmt::format("the map has no door `{}`", c.setting.door));
  for (const auto& o : scenario.obstacles) world.add_obstacle(o);
  for (const auto& p : scenario.panels) world.add_panel(p);
  for (const auto& l : scenario.lights) world.set_light_on(l.room, l.on);
  for (const auto& c : scenario.light_changes)
    if (!world.map().find_room(c.setting.room))
      throw std::invalid_argument(fmt::format("the map has no room `{}` to light", c.setting.room));
  for (const auto& p : scenario.packages) world.put_package_in_room(p.package, p.room);
}

}  // namespace tino::sim
