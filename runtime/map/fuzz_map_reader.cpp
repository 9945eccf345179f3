// libFuzzer: the 2D-Map reader on any bytes. A map is refused with a
// MapError or read into a model whose every query works; nothing else.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "map/map.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tino::map;
  Map map;
  try {
    map = parse_map(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.map");
  } catch (const MapError&) {
    return 0;  // a diagnosed refusal is the right answer for most inputs
  }
  // Every object the reader accepted can be looked up and placed.
  for (const auto& d : map.doors) {
    if (!map.find_door(d.name)) std::abort();
    for (const auto& place : d.joins)
      if (!map.find_room(place) && !map.find_corridor(place)) std::abort();
  }
  for (const auto& l : map.lights)
    if (!map.find_room(l.room) || map.light_of(l.room) == nullptr) std::abort();
  for (const auto& p : map.packages)
    if (!map.find_package(p.name)) std::abort();
  const auto [lo, hi] = map.bounds();
  (void)map.place_at({(lo.x + hi.x) / 2, (lo.y + hi.y) / 2});
  (void)map.robot_home();
  return 0;
}
