#pragma once
// Whole-KB checks run at the end of elaboration.

#include "frontend/diagnostics.hpp"
#include "kb/model.hpp"

namespace tino::kb {

// Reports every cycle among `≤`/`≐` statements, naming each concept on it.
// Returns false when there is one.
bool check_tbox_acyclic(const Model& model, DiagnosticEngine& diagnostics);

// Warnings, not errors: actions that no rule makes executable, and concepts
// that no assertion, rule or effect can make known.
void warn_about_unusable_parts(const Model& model, DiagnosticEngine& diagnostics);

}  // namespace tino::kb
