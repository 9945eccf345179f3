#pragma once
// Family expansion: `for X in 10, 11 { Room$X ≤ Room; }` becomes one copy of
// the body per row with `$X` / `${X}` replaced in every name. Copies keep
// the template's locations, tagged with the expansion (SourceLoc::expansion)
// so that diagnostics say which member of the family they are about.

#include <vector>

#include "frontend/ast.hpp"
#include "frontend/diagnostics.hpp"
#include "frontend/source.hpp"

namespace tino {

// Returns `statements` with every Family replaced by its expansion, in
// order. Reports: a row with the wrong number of values, an unknown `$Y`, a
// `$X` outside any family, a name that does not expand to a valid name, an
// include inside a family, and two expansions of one family declaring the
// same name. Statements with such errors are dropped. Include statements
// outside families are kept for the caller.
std::vector<ast::Statement> expand_families(std::vector<ast::Statement> statements, SourceManager& sources,
                                            DiagnosticEngine& diagnostics);

}  // namespace tino
