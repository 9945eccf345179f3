#pragma once
// Resolution of concept expressions against a KB model: names to ids, and
// the checks of where each construct may appear (hooks, ALL over actions,
// FILLS over static roles, a sensing action's outcomes). Used by elaboration
// for the KB's own statements and by tinoc for --goal and --init.

#include <optional>
#include <string_view>
#include <vector>

#include "frontend/ast.hpp"
#include "frontend/diagnostics.hpp"
#include "kb/model.hpp"

namespace tino::kb {

class ExpressionResolver {
 public:
  // Where an expression appears decides which constructs it may use.
  enum class Side {
    rule_lhs,  // notₖ allowed; ∀ only over static roles
    rule_rhs,  // ∃ₖ allowed
    plain,     // TBox, init, goals, individuals: no hooks
  };

  // Reads `model`'s names, which must all be declared already.
  ExpressionResolver(const Model& model, DiagnosticEngine& diagnostics) : model_(model), diagnostics_(diagnostics) {}

  // The expression with its names resolved; errors are reported and their
  // terms left out.
  Expr resolve(const ast::Conjunction& conjunction, Side side);
  // A static role, a moving action, or a sensing action's outcome `R+`/`R-`;
  // with allow_both_outcomes a bare sensing action stands for both.
  std::optional<std::vector<RoleId>> resolve_role(const ast::RoleRef& ref, bool allow_both_outcomes);
  std::optional<ConceptId> lookup_concept(const ast::Identifier& name);
  std::optional<ActionId> lookup_action(const ast::Identifier& name);
  std::optional<IndividualId> lookup_individual(const ast::Identifier& name);

  // Sorts and deduplicates an expression's sets of ids.
  static void normalize_order(Expr& expr);
  // Conjoins `from` into `into` (∀R.C ⊓ ∀R.D is ∀R.(C ⊓ D)).
  static void merge(Expr& into, const Expr& from);

 private:
  void add_terms(Expr& expr, const ast::Conjunction& conjunction, Side side);
  void add_term(Expr& expr, const ast::Top& term, Side side);
  void add_term(Expr& expr, const ast::ConceptName& term, Side side);
  void add_term(Expr& expr, const ast::x3::forward_ast<ast::Conjunction>& term, Side side);
  void add_term(Expr& expr, const ast::x3::forward_ast<ast::All>& term, Side side);
  void add_term(Expr& expr, const ast::Fills& term, Side side);
  void add_term(Expr& expr, const ast::NotKnown& term, Side side);
  void add_term(Expr& expr, const ast::Kappa& term, Side side);
  void unknown(std::string_view what, const ast::Identifier& name, const std::vector<std::string>& candidates);

  const Model& model_;
  DiagnosticEngine& diagnostics_;
};

}  // namespace tino::kb
