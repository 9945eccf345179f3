#include "pipeline/reasoned_kb.hpp"

#include <fmt/format.h>

#include "explain/replay.hpp"
#include "explain/report.hpp"

namespace tino::pipeline {

std::optional<ReasonedKb> reason(Session& session, const ElaboratedKb& elaborated) {
  PhaseTimer timer(session, "reason");
  const kb::Model& model = elaborated.model();
  auto reasoner = std::make_unique<reasoner::Reasoner>(model);
  for (kb::ConceptId c = 0; c < model.concepts.size(); ++c) {
    if (auto clash = reasoner->incoherent(c)) {
      session.diagnostics().error(fmt::format("concept `{}` can have no instance: it is both `{}` and `{}`, which are disjoint",
                                              model.concept_name(c), model.concept_name(clash->first),
                                              model.concept_name(clash->second)),
                                  model.concepts[c].loc);
    }
  }
  if (session.diagnostics().has_errors()) return std::nullopt;
  return ReasonedKb(elaborated, std::move(reasoner));
}

bool ReasonedKb::check_initial_state(Session& session, const kb::Expr& init) const {
  const kb::Model& model = this->model();
  reasoner::Knowledge closed = reasoner_->close_state(reasoner_->store().get(reasoner_->normalize(init)));
  if (!closed.clash) return true;
  const auto [first, second] = *closed.clash;
  Diagnostic& d = session.diagnostics().error(
      fmt::format("the initial state is inconsistent: it knows both `{}` and `{}`, which are disjoint",
                  model.concept_name(first), model.concept_name(second)),
      init.loc);
  const explain::Replay replay(*reasoner_, init);
  const explain::Renderer renderer(model, session.sources(), explain::path_state_names(model, replay, "init"), init.loc);
  explain::explain_clash(d, replay, renderer, *closed.clash);
  d.note(fmt::format("`{}` is declared here", model.concept_name(first)), model.concepts[first].loc)
      .note(fmt::format("`{}` is declared here", model.concept_name(second)), model.concepts[second].loc);
  return false;
}

}  // namespace tino::pipeline
