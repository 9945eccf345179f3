// tino_ring_map ROOMS [-o FILE]: writes a generated ring building's map
// (ring_building.hpp), for `tinoc --from-map` and tino-sim.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>

#include "generator/ring_building.hpp"

int main(int argc, char** argv) {
  CLI::App app{"tino_ring_map: writes the map of a generated ring building (three rooms per column)"};
  int rooms = 100;
  std::string output;
  app.add_option("rooms", rooms, "number of rooms")->required()->check(CLI::Range(1, 100000));
  app.add_option("-o,--output", output, "the map file (default: standard output)");
  CLI11_PARSE(app, argc, argv);
  const tino::bench::RingBuilding building = tino::bench::ring_building_map(rooms);
  if (output.empty()) {
    std::cout << building.map_text;
  } else {
    std::ofstream out(output, std::ios::binary);
    out << building.map_text;
    if (!out) {
      std::cerr << fmt::format("tino_ring_map: cannot write `{}`\n", output);
      return 1;
    }
  }
  std::cerr << fmt::format("{} rooms, {} doors, {} corridors; start {}, far room {}\n", rooms, building.doors,
                           building.corridors, building.start_corridor, building.far_room);
  return 0;
}
