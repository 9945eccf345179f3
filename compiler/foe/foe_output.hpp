#pragma once
// Views of an FOE for people and tools: Graphviz DOT and JSON. Both describe
// the states built so far (the whole FOE after Foe::build_all()).

#include <optional>
#include <string>

#include "foe/foe.hpp"

namespace tino::foe {

struct OutputOptions {
  std::string kb_path;                        // named in the output
  std::optional<reasoner::NfId> goal;         // states that know it are highlighted / flagged
  std::string goal_text;
};

// One node per state labelled with the most specific concepts it knows, init
// drawn with a double border, goal states filled; edges labelled with the
// action (`SenseOpenDoor4+`).
std::string to_dot(Foe& foe, const OutputOptions& options);

// The schema is described in the README ("FOE JSON").
std::string to_json(Foe& foe, const OutputOptions& options);

// The most specific concepts a state knows, by name, in concept order.
std::vector<std::string> most_specific_names(Foe& foe, StateId id);

}  // namespace tino::foe
