#pragma once
// Elaboration: from the parsed statements (families and includes already
// expanded) to the KB model. Resolves every name, reports unknown names (with
// a "did you mean"), duplicate definitions, hooks where they are not allowed,
// cycles in the TBox, and expands the short forms (sense, disjunction) into
// the rules of the thesis's section 6.4.1.

#include <optional>

#include "frontend/ast.hpp"
#include "frontend/diagnostics.hpp"
#include "kb/model.hpp"

namespace tino::kb {

// Returns the model, or nothing when an error was reported. Warnings (actions
// that are never executable, concepts that can never be known) are reported
// but do not stop elaboration.
std::optional<Model> elaborate(const ast::KnowledgeBase& kb, DiagnosticEngine& diagnostics);

// Resolves a concept expression given outside the KB (tinoc --goal, --init)
// against an elaborated model. `rule_side` is false: hooks are not allowed.
std::optional<Expr> resolve_expression(const Model& model, const ast::Conjunction& expr, DiagnosticEngine& diagnostics);

}  // namespace tino::kb
