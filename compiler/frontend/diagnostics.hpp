#pragma once
// One diagnostic type for every stage of tinoc (parser, elaboration, reasoner,
// FOE, planner): severity, message, primary location and notes. Rendered like
// rustc/Clang:
//
//   error: unknown concept `Coridor1`
//     --> kb/office.kb:12:7
//      |
//   12 | Coridor1 ↦ ∃ₖ FollowC1ToC5;
//      | ^^^^^^^^
//      = help: did you mean `Corridor1`?

#include <optional>
#include <string>
#include <vector>

#include "frontend/source.hpp"

namespace tino {

enum class Severity { note, warning, error };

struct DiagnosticNote {
  std::string message;            // "help: did you mean `Corridor1`?"
  std::optional<SourceLoc> loc;   // a note may point elsewhere
};

struct Diagnostic {
  Severity severity = Severity::error;
  std::string message;            // lowercase, no final period
  std::optional<SourceLoc> loc;   // none for whole-compilation messages
  std::vector<DiagnosticNote> notes;
};

class DiagnosticEngine {
 public:
  explicit DiagnosticEngine(const SourceManager& sources) : sources_(&sources) {}

  Diagnostic& report(Severity severity, std::string message, std::optional<SourceLoc> loc = {});
  Diagnostic& error(std::string message, std::optional<SourceLoc> loc = {}) {
    return report(Severity::error, std::move(message), loc);
  }
  Diagnostic& warning(std::string message, std::optional<SourceLoc> loc = {}) {
    return report(Severity::warning, std::move(message), loc);
  }

  bool has_errors() const { return error_count_ > 0; }
  std::size_t error_count() const { return error_count_; }
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

  // Renders all diagnostics, sorted by file and position (stable for equal
  // positions), the way the header comment shows.
  std::string render() const;
  std::string render(const Diagnostic& diagnostic) const;
  // "file:line:column" of a location.
  std::string position(const SourceLoc& loc) const;

 private:
  const SourceManager* sources_;
  std::vector<Diagnostic> diagnostics_;
  std::size_t error_count_ = 0;
};

// The closest of `candidates` to `name` by edit distance, if close enough to
// be a plausible typo (a third of the name's length, at least 1, at most 3).
std::optional<std::string> closest_name(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace tino
