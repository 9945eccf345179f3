#pragma once
// A map read for tinoc: the map itself and its text in the compilation's
// SourceManager, so that diagnostics about the map's objects are located
// (`--> kb/office.map:17:45`, a caret under the object's label) the way KB
// diagnostics are. Shared by the binding check (--map) and --from-map.

#include <optional>
#include <string>
#include <string_view>

#include "frontend/diagnostics.hpp"
#include "frontend/source.hpp"
#include "map/map.hpp"

namespace tino::bindings {

struct LocatedMap {
  map::Map map;
  FileId file = 0;
  std::string path;

  // The 1-based line of the map file, as a span (for the map reader's errors).
  SourceLoc line_loc(const SourceManager& sources, int line) const;
  // The label of the object named `label` (its quoted name on its Cairn
  // line); the start of the file when the map has no such object.
  SourceLoc object_loc(const SourceManager& sources, std::string_view label) const;
};

// Reads and parses the map; an unreadable file or the map reader's error
// (MapError: a door joining an unknown place, a malformed line, ...) is
// reported as a located error and gives nullopt.
std::optional<LocatedMap> load_located_map(const std::string& path, SourceManager& sources,
                                           DiagnosticEngine& diagnostics);
// The same from the map's text (tests, fuzzing); `path` is shown in messages.
std::optional<LocatedMap> read_located_map(const std::string& path, std::string text, SourceManager& sources,
                                           DiagnosticEngine& diagnostics);

}  // namespace tino::bindings
