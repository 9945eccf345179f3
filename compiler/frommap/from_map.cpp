#include "frommap/from_map.hpp"

#include <fmt/format.h>

#include <map>
#include <stdexcept>

#include "bindings/binding_check.hpp"
#include "bindings/vocabulary_loader.hpp"
#include "frommap/building.hpp"
#include "frommap/kb_writer.hpp"
#include "frommap/names.hpp"

namespace tino::frommap {

namespace {

// Two objects whose labels make the same KB name (`Corridor1` and a door
// `Corridor1`, or corridors `C1` and `Corridor1` both giving `FollowC1ToC5`).
bool names_unique(const Building& building, const Names& names, const bindings::LocatedMap& located,
                  const SourceManager& sources, DiagnosticEngine& diagnostics) {
  std::map<std::string, std::string> owner;
  bool ok = true;
  for (const auto& [name, object] : declared_names(building, names)) {
    const auto [it, fresh] = owner.emplace(name, object);
    if (fresh) continue;
    ok = false;
    const std::string first = it->second.empty() ? "the KB's own concept" : fmt::format("`{}`", it->second);
    Diagnostic& d = diagnostics.error(
        fmt::format("`{}` would name two things in the KB: it comes from `{}` and from {}", name, object, first),
        located.object_loc(sources, object));
    if (!it->second.empty())
      d.note(fmt::format("`{}` is defined here", it->second), located.object_loc(sources, it->second));
    d.help("rename one of them in the map");
  }
  return ok;
}

// The generated KB compiles and its bindings fit the standard vocabulary
// and the map, or --from-map has a bug.
void verify(const std::string& kb, const std::string& display_path, const bindings::LocatedMap& located,
            driver::Compilation& compilation) {
  const bool compiled = compilation.parse_text(display_path, kb) && compilation.elaborate();
  if (compiled) {
    const auto vocabulary = bindings::load_vocabulary({}, compilation.sources(), compilation.diagnostics());
    if (vocabulary && bindings::check_bindings(compilation.ast(), *vocabulary, &located, compilation.sources(),
                                               compilation.diagnostics()))
      return;
  }
  throw std::logic_error(fmt::format("the KB --from-map wrote for {} does not compile:\n{}", located.path,
                                     compilation.diagnostics().render()));
}

// The KB of a map that has been read.
std::optional<std::string> kb_of(const Request& request, const std::optional<bindings::LocatedMap>& located,
                                 driver::Compilation& compilation) {
  if (!located) return std::nullopt;
  SourceManager& sources = compilation.sources();
  DiagnosticEngine& diagnostics = compilation.diagnostics();
  const auto building = read_building(*located, sources, diagnostics);
  if (!building) return std::nullopt;
  const Names names(*building);
  if (!names_unique(*building, names, *located, sources, diagnostics)) return std::nullopt;

  std::string kb = write_kb(*building, names, {request.map_path, {}, {}});
  verify(kb, fmt::format("<KB from {}>", request.map_path), *located, compilation);
  // --init and --goal are checked against the KB, located on the command line.
  const std::string origin = "<command line>";
  bool ok = request.init.empty() || compilation.resolve_expression(origin, request.init).has_value();
  for (const std::string& goal : request.goals) ok = compilation.resolve_expression(origin, goal).has_value() && ok;
  if (!ok) return std::nullopt;
  if (request.init.empty() && request.goals.empty()) return kb;
  return write_kb(
      *building, names,
      {request.map_path, request.init.empty() ? std::vector<std::string>{} : std::vector{request.init}, request.goals});
}

}  // namespace

std::optional<std::string> kb_from_map(const Request& request, driver::Compilation& compilation) {
  return kb_of(request, bindings::load_located_map(request.map_path, compilation.sources(), compilation.diagnostics()),
               compilation);
}

std::optional<std::string> kb_from_map_text(const Request& request, std::string map_text,
                                            driver::Compilation& compilation) {
  return kb_of(request,
               bindings::read_located_map(request.map_path, std::move(map_text), compilation.sources(),
                                          compilation.diagnostics()),
               compilation);
}

}  // namespace tino::frommap
