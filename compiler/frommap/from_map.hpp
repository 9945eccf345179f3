#pragma once
// `tinoc --from-map FILE.map`: the thesis's "semi-automatic translation" of
// a map into the KB a designer would otherwise write by hand. The map's
// TinoCorridor/TinoRoom/TinoDoor objects become concepts, moves between
// corridors and to doors, moves through doors, door sensing and
// persistence, bound to the standard vocabulary, with costs in metres
// (path_costs.hpp). Bad maps get diagnostics located in the map file.
//
// The KB is compiled before it is handed out: it must parse, elaborate and
// pass the binding check against the same map; a failure there is a bug of
// --from-map (std::logic_error), not of the map.

#include <optional>
#include <string>
#include <vector>

#include "driver/compilation.hpp"

namespace tino::frommap {

struct Request {
  std::string map_path;
  std::string init;                // `--init C`; empty: left to the user
  std::vector<std::string> goals;  // `--goal C`...
};

// The KB text, or nullopt after reporting into compilation's diagnostics
// (the map's problems, or an --init/--goal that names no concept of the KB).
// `compilation` is the run's: it receives the map file and the generated KB.
std::optional<std::string> kb_from_map(const Request& request, driver::Compilation& compilation);
// The same from the map's text (tests, fuzzing); request.map_path names it.
std::optional<std::string> kb_from_map_text(const Request& request, std::string map_text,
                                            driver::Compilation& compilation);

}  // namespace tino::frommap
