#include "pipeline/extension.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "explain/replay.hpp"
#include "explain/report.hpp"
#include "foe/foe_reader.hpp"

namespace tino::pipeline {

foe::Foe& Extension::from(Session& session, const kb::Expr& init) {
  reasoner::Reasoner& reasoner = reasoned_->reasoner();
  const reasoner::NfId root = reasoner.normalize(init);
  for (auto& [id, foe] : foes_) {
    if (id == root) return *foe;
  }
  PhaseTimer timer(session, "foe");
  foes_.emplace_back(root, std::make_unique<foe::Foe>(reasoner, reasoner.store().get(root), max_states_));
  return *foes_.back().second;
}

bool Extension::load(Session& session, const std::string& path, const kb::Expr& init) {
  PhaseTimer timer(session, "foe");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in || in.bad()) {
    session.diagnostics().error(fmt::format("cannot open the FOE file `{}`: {}", path, std::strerror(errno)));
    return false;
  }
  reasoner::Reasoner& reasoner = reasoned_->reasoner();
  const FileId file = session.sources().add(path, std::move(text).str());
  std::unique_ptr<foe::Foe> saved = foe::read_foe_json(file, session.sources(), session.diagnostics(), reasoner);
  if (!saved) return false;
  const reasoner::NfId root = reasoner.normalize(init);
  if (saved->state(0).knowledge.description != reasoner.close_state(reasoner.store().get(root)).description) {
    session.diagnostics()
        .error(fmt::format("the FOE in `{}` starts from another initial state than `{}`", path, kb::to_string(model(), init)),
               init.loc)
        .help("plan with the initial state the FOE was written for (--init), or write the FOE again with --json");
    return false;
  }
  foes_.emplace_back(root, std::move(saved));
  return true;
}

bool Extension::complete(Session& session, const kb::Expr& init) {
  foe::Foe& foe = from(session, init);
  PhaseTimer timer(session, "foe");
  foe.build_all();
  if (foe.problem()) {
    report_foe_problem(foe, init, session.sources(), session.diagnostics());
    return false;
  }
  return true;
}

std::vector<const foe::Foe*> Extension::all() const {
  std::vector<const foe::Foe*> out;
  for (const auto& entry : foes_) out.push_back(entry.second.get());
  return out;
}

void Extension::warn_unused_actions(Session& session, const kb::Expr& init) {
  const kb::Model& model = this->model();
  const foe::Foe& foe = from(session, init);
  // Actions that no rule enables were reported by elaboration already.
  std::vector<bool> enabled(model.roles.size(), false);
  for (const kb::Rule& rule : model.rules) {
    for (kb::RoleId role : rule.rhs.kappas) enabled[role] = true;
  }
  std::vector<bool> used(model.roles.size(), false);
  for (foe::StateId id = 0; id < foe.size(); ++id) {
    for (const foe::Edge& edge : foe.state(id).edges) used[edge.role] = true;
  }
  for (const kb::Action& action : model.actions) {
    const bool sensing = action.kind == kb::ActionKind::sensing;
    if (!enabled[action.role] && !(sensing && enabled[action.negative_role])) continue;
    if (!used[action.role] && !(sensing && used[action.negative_role])) {
      session.diagnostics().warning(fmt::format("action `{}` is never executable from the initial state", action.name),
                                    action.loc);
    }
  }
}

void report_foe_problem(foe::Foe& foe, const kb::Expr& init, const SourceManager& sources, DiagnosticEngine& diagnostics) {
  const foe::Problem& problem = *foe.problem();
  const kb::Model& model = foe.reasoner().model();
  if (problem.kind == foe::Problem::Kind::state_limit) {
    diagnostics.error(fmt::format("the FOE grew past {} states; stopped", problem.limit))
        .with_category(ErrorCategory::resource)
        .help("raise --max-states, or let sensed knowledge be forgotten by moving actions "
              "(fewer `persist` declarations) so the FOE stays small");
    return;
  }
  // The FOE that found the clash may have been built depth first (by the
  // planner): a breadth-first FOE from the same initial state meets a
  // clashing state first on a shortest path.
  std::vector<kb::RoleId> shortest = problem.path;
  if (!shortest.empty()) {
    foe::Foe breadth_first(foe.reasoner(), foe.reasoner().store().get(foe.state(0).knowledge.description),
                           foe::Foe::default_max_states);
    breadth_first.build_all(foe::ExpansionOrder::breadth_first);
    if (breadth_first.problem() && breadth_first.problem()->kind == foe::Problem::Kind::clash &&
        breadth_first.problem()->path.size() < shortest.size()) {
      shortest = breadth_first.problem()->path;
    }
  }
  std::vector<std::string> path;
  for (kb::RoleId role : shortest) path.push_back(model.role_name(role));
  // Located at the action whose effect makes the clashing state.
  std::optional<SourceLoc> last_action;
  if (!shortest.empty()) {
    const kb::Role& role = model.roles[shortest.back()];
    if (role.action) last_action = model.actions[*role.action].loc;
  }
  Diagnostic& d = diagnostics.error(fmt::format("the KB is inconsistent: a reachable state knows both `{}` and `{}`, which are disjoint",
                                                model.concept_name(problem.clash.first),
                                                model.concept_name(problem.clash.second)),
                                    last_action);
  if (last_action) d.label = "this action's effects lead to the inconsistent state";
  d.note(path.empty() ? std::string("in the initial state")
                      : fmt::format("a shortest path from init ({} actions): {}", path.size(), fmt::join(path, ", ")));
  explain::Replay replay(foe.reasoner(), init);
  if (replay.follow(shortest) == shortest.size() && replay.last().knowledge.clash) {
    const explain::Renderer renderer(model, sources, explain::path_state_names(model, replay, "the inconsistent state"), init.loc);
    explain::explain_clash(d, replay, renderer, *replay.last().knowledge.clash);
    d.help(fmt::format("`--check --explain '{}:{}'` shows the whole derivation", fmt::join(path, ","),
                       model.concept_name(problem.clash.second)));
  }
  d.note(fmt::format("`{}` is declared here", model.concept_name(problem.clash.first)),
         model.concepts[problem.clash.first].loc);
  d.note(fmt::format("`{}` is declared here", model.concept_name(problem.clash.second)),
         model.concepts[problem.clash.second].loc);
}

}  // namespace tino::pipeline
