#pragma once
// Writes the KB of a building in the style of kb/office.kb: the concepts,
// then the moves between corridors, to doors and through doors, their
// sensing and persistence, with `for` families wherever a family has two
// rows or more. Actions are declared one per line, as their costs differ
// (a family cannot vary a cost).

#include <string>
#include <vector>

#include "frommap/building.hpp"
#include "frommap/names.hpp"

namespace tino::frommap {

struct KbText {
  std::string map_path;            // as the user gave it, for the header comment
  std::vector<std::string> init;   // `init` statements' concepts (at most one)
  std::vector<std::string> goals;  // `goal` statements' concepts
};

std::string write_kb(const Building& building, const Names& names, const KbText& text);

}  // namespace tino::frommap
