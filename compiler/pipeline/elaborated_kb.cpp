#include "pipeline/elaborated_kb.hpp"

#include "frontend/parse.hpp"
#include "kb/elaborate.hpp"

namespace tino::pipeline {

std::optional<ElaboratedKb> elaborate(Session& session, const ParsedKb& parsed) {
  PhaseTimer timer(session, "elaborate");
  std::optional<kb::Model> model = kb::elaborate(parsed.ast, session.diagnostics());
  if (!model) return std::nullopt;
  return ElaboratedKb(parsed, std::move(*model));
}

std::optional<kb::Expr> ElaboratedKb::resolve_expression(Session& session, const std::string& origin,
                                                         const std::string& text) const {
  auto parsed = parse_concept_text(origin, text, session.sources(), session.diagnostics());
  if (!parsed) return std::nullopt;
  return kb::resolve_expression(*model_, *parsed, session.diagnostics());
}

std::optional<std::vector<kb::Expr>> ElaboratedKb::resolve_goal(Session& session, const std::string& origin,
                                                                const std::string& text) const {
  auto parsed = parse_goal_text(origin, text, session.sources(), session.diagnostics());
  if (!parsed) return std::nullopt;
  std::vector<kb::Expr> alternatives;
  bool resolved = true;
  for (const ast::Conjunction& alternative : *parsed) {
    auto expr = kb::resolve_expression(*model_, alternative, session.diagnostics());
    resolved = resolved && expr.has_value();
    if (expr) alternatives.push_back(std::move(*expr));
  }
  if (!resolved) return std::nullopt;
  return alternatives;
}

}  // namespace tino::pipeline
