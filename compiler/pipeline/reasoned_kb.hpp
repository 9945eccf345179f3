#pragma once
// Stage 3 of the pipeline, model -> reasoner: the classified TBox and the
// normal forms (reasoner/reasoner.hpp). Concepts that can have no instance
// are errors here, and so is an initial state that is inconsistent by itself.

#include <memory>
#include <optional>

#include "pipeline/elaborated_kb.hpp"
#include "reasoner/reasoner.hpp"

namespace tino::pipeline {

class ReasonedKb {
 public:
  ReasonedKb(const ElaboratedKb& elaborated, std::unique_ptr<reasoner::Reasoner> reasoner)
      : elaborated_(&elaborated), reasoner_(std::move(reasoner)) {}

  const ElaboratedKb& elaborated() const { return *elaborated_; }
  const kb::Model& model() const { return elaborated_->model(); }
  // Not const: the reasoner interns normal forms as later stages ask for them.
  reasoner::Reasoner& reasoner() const { return *reasoner_; }

  // Reports an initial state that knows two disjoint concepts once closed,
  // at its location, with why it knows each (explain/).
  bool check_initial_state(Session& session, const kb::Expr& init) const;

 private:
  const ElaboratedKb* elaborated_;
  std::unique_ptr<reasoner::Reasoner> reasoner_;  // refers to the model; on the heap so the stage may move
};

std::optional<ReasonedKb> reason(Session& session, const ElaboratedKb& elaborated);

}  // namespace tino::pipeline
