#pragma once
// Stage 2 of the pipeline, AST -> model: names resolved, short forms
// expanded into rules, everything checked that needs no reasoning
// (kb/elaborate.hpp). Expressions from the command line (`--goal`, `--init`,
// `--task`) are resolved here, against the model.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kb/model.hpp"
#include "pipeline/parsed_kb.hpp"

namespace tino::pipeline {

class ElaboratedKb {
 public:
  ElaboratedKb(const ParsedKb& parsed, kb::Model model)
      : parsed_(&parsed), model_(std::make_unique<const kb::Model>(std::move(model))) {}

  const ParsedKb& parsed() const { return *parsed_; }
  const kb::Model& model() const { return *model_; }

  // A concept expression from the command line.
  std::optional<kb::Expr> resolve_expression(Session& session, const std::string& origin, const std::string& text) const;
  // A goal: concept expressions joined by `⊔` (`or`, `|`), with parentheses,
  // reached when one alternative of its disjunctive normal form is known
  // (`OpenDoor4 ⊔ ClosedDoor4`: know whether Door4 is open, semantics.md
  // section 4). Every alternative is resolved, so that each unknown name is
  // reported.
  std::optional<std::vector<kb::Expr>> resolve_goal(Session& session, const std::string& origin,
                                                    const std::string& text) const;

 private:
  const ParsedKb* parsed_;
  // On the heap: the reasoner refers to the model, and the stage may move.
  std::unique_ptr<const kb::Model> model_;
};

std::optional<ElaboratedKb> elaborate(Session& session, const ParsedKb& parsed);

}  // namespace tino::pipeline
