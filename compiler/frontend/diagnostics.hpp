#pragma once
// One diagnostic type for every stage of tinoc (parser, elaboration, reasoner,
// FOE, planner): severity, message, primary location, and notes and help of
// their own kind. Rendered like rustc:
//
//   error: unknown concept `Coridor1`
//     --> kb/office.kb:12:7
//      |
//   12 | Coridor1 ↦ ∃ₖ FollowC1ToC5;
//      | ^^^^^^^^
//      = help: did you mean `Corridor1`?
//   note: `Corridor5` is declared here
//     --> kb/office.kb:3:20
//   ...
//
// A note or help without a location is a `= note:` line of its diagnostic;
// one with a location gets its own header and snippet.

#include <optional>
#include <string>
#include <vector>

#include "frontend/source.hpp"

namespace tino {

enum class Severity { note, help, warning, error };

// Why a compilation failed, for the exit code the driver returns
// (driver/exit_codes.hpp maps each to its code).
enum class ErrorCategory {
  input,     // the KB, a goal or an initial state is wrong, or cannot be read
  no_plan,   // no plan reaches a goal (or no strong one, under --strong)
  resource,  // a limit such as --max-states was reached
  output,    // an output file could not be written
  internal,  // tinoc contradicted itself: a bug
};

struct DiagnosticNote {
  Severity kind = Severity::note;  // note or help
  std::string message;
  std::optional<SourceLoc> loc;    // drawn as its own snippet
  std::string label;               // beside the caret of that snippet
};

struct Diagnostic {
  Severity severity = Severity::error;
  std::string message;            // lowercase, no final period
  std::optional<SourceLoc> loc;   // none for whole-compilation messages
  std::vector<DiagnosticNote> notes;
  ErrorCategory category = ErrorCategory::input;
  std::string label;              // beside the caret of the primary snippet

  Diagnostic& note(std::string text, std::optional<SourceLoc> at = {}, std::string at_label = {}) {
    notes.push_back({Severity::note, std::move(text), at, std::move(at_label)});
    return *this;
  }
  Diagnostic& help(std::string text, std::optional<SourceLoc> at = {}, std::string at_label = {}) {
    notes.push_back({Severity::help, std::move(text), at, std::move(at_label)});
    return *this;
  }
  Diagnostic& with_category(ErrorCategory c) {
    category = c;
    return *this;
  }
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
  // The categories of the errors reported so far.
  bool has_error_of(ErrorCategory category) const;

  // Renders all diagnostics, sorted by file and position (stable for equal
  // positions), the way the header comment shows.
  std::string render() const;
  std::string render(const Diagnostic& diagnostic) const;
  // "file:line:column" of a location.
  std::string position(const SourceLoc& loc) const;

 private:
  std::string render_located(std::string_view header, const SourceLoc& loc, std::string_view label) const;

  const SourceManager* sources_;
  std::vector<Diagnostic> diagnostics_;
  std::size_t error_count_ = 0;
};

// The closest of `candidates` to `name` by edit distance, if close enough to
// be a plausible typo (a third of the name's length, at least 1, at most 3).
std::optional<std::string> closest_name(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace tino
