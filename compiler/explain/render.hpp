#pragma once
// Explanations as text: derivation trees drawn with box-drawing branches,
// each step with its source location and the line it points at, the way
// `cargo tree` draws dependencies and rustc quotes source.
//
//   `Room12` in s7: effect of `EnterD4` taken in s3, by the rule at input.kb:23:1
//   │   23 | CloseToDoor4 ⊓ OpenDoor4 ↦ ∃ₖ EnterD4 ⊓ ∀EnterD4.Room12;
//   ├── `CloseToDoor4` in s3: ...

#include <optional>
#include <string>
#include <vector>

#include "explain/derivation.hpp"
#include "frontend/source.hpp"

namespace tino::explain {

class Renderer {
 public:
  // `state_names[i]` names state i of the replay (`s14`, `init`); `init_loc`
  // is where the initial state is written.
  Renderer(const kb::Model& model, const SourceManager& sources, std::vector<std::string> state_names,
           std::optional<SourceLoc> init_loc);

  std::string tree(const Derivation& derivation) const;
  std::string executability(const Executability& executability, std::size_t state) const;
  std::string absence(const std::vector<Blocked>& candidates, std::size_t state, ConceptId c) const;

  // One derivation step as a sentence, and where it points (for notes of
  // diagnostics, which draw their own snippets).
  std::string sentence(const Derivation& derivation) const;
  std::optional<SourceLoc> location(const Derivation& derivation) const;
  std::string sentence(const Blocked& blocked, std::size_t state) const;
  std::optional<SourceLoc> location(const Blocked& blocked) const;

  const std::string& state_name(std::size_t state) const { return state_names_.at(state); }

 private:
  void draw(const Derivation& d, const std::string& prefix, bool root, bool last, std::string& out) const;
  // "file:line:col", with the family member's bindings when it is one.
  std::string position(const SourceLoc& loc) const;
  // The quoted source line under a step, prefixed by the tree's continuation.
  std::string quote(const SourceLoc& loc, const std::string& prefix) const;
  std::string names(const std::vector<ConceptId>& concepts) const;

  const kb::Model& model_;
  const SourceManager& sources_;
  std::vector<std::string> state_names_;
  std::optional<SourceLoc> init_loc_;
};

}  // namespace tino::explain
