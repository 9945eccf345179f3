#pragma once
// tinoc's check of a KB's bindings (`moving X = Behavior(Artifact, ...)`,
// `sensing S senses P / NotP = Behavior(...)`) against the behavior
// vocabulary, and, given a map, of every artifact they name. Every mismatch
// is a located diagnostic with a did-you-mean where one is close:
//
// - an unknown behavior;
// - a moving action bound to a behavior that senses, or a sensing action
//   bound to one that does not;
// - the wrong number of arguments;
// - with a map: an argument the map does not have, or whose kind
//   (corridor, door, room) the parameter does not accept. Parameters that
//   take plain words (`none`) are not looked up.
//
// An action without a binding asks the runtime for the behavior named
// after the action, with no artifacts: it is checked as `Name()` when the
// vocabulary has that name, and is a warning otherwise.
//
// The check reads the AST (after families are expanded), not the model, so
// that a caret can stand under the very argument that is wrong.

#include <optional>
#include <string>
#include <vector>

#include "bindings/located_map.hpp"
#include "bindings/vocabulary.hpp"
#include "frontend/ast.hpp"
#include "frontend/diagnostics.hpp"

namespace tino::bindings {

// Reports into `diagnostics`; true when it found no error.
bool check_bindings(const ast::KnowledgeBase& kb, const Vocabulary& vocabulary, const LocatedMap* map,
                    const SourceManager& sources, DiagnosticEngine& diagnostics);

// What tinoc's command line gives the check: `--vocabulary FILE`... and `--map FILE`.
struct BindingInputs {
  std::vector<std::string> vocabulary_paths;
  std::string map_path;  // empty: no map
};

// Loads the vocabulary (the standard one and the files) and the map, then
// checks: the one call the driver makes.
bool check_kb_bindings(const ast::KnowledgeBase& kb, const BindingInputs& inputs, SourceManager& sources,
                       DiagnosticEngine& diagnostics);

}  // namespace tino::bindings
