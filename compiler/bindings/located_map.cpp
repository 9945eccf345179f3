#include "bindings/located_map.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace tino::bindings {

SourceLoc LocatedMap::line_loc(const SourceManager& sources, int line) const {
  const SourceFile& source = sources.file(file);
  const std::string_view text = source.line_text(static_cast<std::uint32_t>(std::max(line, 1)));
  if (text.data() == nullptr) return {file, 0, 0, 0};  // past the end of the file
  const auto begin = static_cast<std::uint32_t>(text.data() - source.text().data());
  return {file, begin, begin + static_cast<std::uint32_t>(text.size()), 0};
}

SourceLoc LocatedMap::object_loc(const SourceManager& sources, std::string_view label) const {
  const map::Cairn* cairn = map.find_cairn(label);
  if (!cairn) return {file, 0, 0, 0};
  SourceLoc loc = line_loc(sources, cairn->line);
  const std::string_view line = sources.file(file).text().substr(loc.begin, loc.end - loc.begin);
  // The label is the quoted string after ICON: the last quoted `"label"` on the line.
  const std::string quoted = fmt::format("\"{}\"", label);
  if (const auto at = line.rfind(quoted); at != std::string_view::npos) {
    loc.begin += static_cast<std::uint32_t>(at);
    loc.end = loc.begin + static_cast<std::uint32_t>(quoted.size());
  }
  return loc;
}

std::optional<LocatedMap> load_located_map(const std::string& path, SourceManager& sources,
                                           DiagnosticEngine& diagnostics) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diagnostics.error(fmt::format("cannot open the map file `{}`: {}", path, std::strerror(errno)));
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return read_located_map(path, text.str(), sources, diagnostics);
}

std::optional<LocatedMap> read_located_map(const std::string& path, std::string text, SourceManager& sources,
                                           DiagnosticEngine& diagnostics) {
  LocatedMap located;
  located.path = path;
  located.file = sources.add(path, std::move(text));
  try {
    located.map = map::parse_map(sources.file(located.file).text(), path);
  } catch (const map::MapError& error) {
    diagnostics.error(error.message(), located.line_loc(sources, error.line()));
    return std::nullopt;
  }
  return located;
}

}  // namespace tino::bindings
