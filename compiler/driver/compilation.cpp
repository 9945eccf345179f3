#include "driver/compilation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "foe/foe_reader.hpp"
#include "explain/replay.hpp"
#include "explain/report.hpp"
#include "frontend/parse.hpp"
#include "kb/elaborate.hpp"

namespace tino::driver {

Compilation::Compilation()
    : sources_(std::make_unique<SourceManager>()), diagnostics_(std::make_unique<DiagnosticEngine>(*sources_)) {}

void Compilation::record_time(const std::string& phase, std::chrono::steady_clock::duration elapsed) {
  double seconds = std::chrono::duration<double>(elapsed).count();
  for (PhaseTime& t : times_) {
    if (t.phase == phase) {
      t.seconds += seconds;
      return;
    }
  }
  times_.push_back({phase, seconds});
}

bool Compilation::parse(const std::vector<std::string>& paths) {
  PhaseTimer timer(*this, "parse");
  for (const std::string& path : paths) {
    main_files_.push_back(static_cast<FileId>(sources_->size()));
    ast::KnowledgeBase part = parse_kb_file(path, *sources_, *diagnostics_);
    ast_.statements.insert(ast_.statements.end(), std::make_move_iterator(part.statements.begin()),
                           std::make_move_iterator(part.statements.end()));
  }
  return !diagnostics_->has_errors();
}

bool Compilation::parse_text(std::string display_path, std::string text) {
  PhaseTimer timer(*this, "parse");
  main_files_.push_back(static_cast<FileId>(sources_->size()));
  ast_ = parse_kb_text(std::move(display_path), std::move(text), *sources_, *diagnostics_);
  return !diagnostics_->has_errors();
}

bool Compilation::is_main_file(FileId file) const {
  return std::find(main_files_.begin(), main_files_.end(), file) != main_files_.end();
}

bool Compilation::elaborate() {
  PhaseTimer timer(*this, "elaborate");
  model_ = kb::elaborate(ast_, *diagnostics_);
  return model_.has_value();
}

bool Compilation::reason() {
  PhaseTimer timer(*this, "reason");
  reasoner_ = std::make_unique<reasoner::Reasoner>(*model_);
  for (kb::ConceptId c = 0; c < model_->concepts.size(); ++c) {
    if (auto clash = reasoner_->incoherent(c)) {
      diagnostics_->error(fmt::format("concept `{}` can have no instance: it is both `{}` and `{}`, which are disjoint",
                                      model_->concept_name(c), model_->concept_name(clash->first),
                                      model_->concept_name(clash->second)),
                          model_->concepts[c].loc);
    }
  }
  return !diagnostics_->has_errors();
}

std::optional<kb::Expr> Compilation::resolve_expression(const std::string& origin, const std::string& text) {
  auto parsed = parse_concept_text(origin, text, *sources_, *diagnostics_);
  if (!parsed) return std::nullopt;
  return kb::resolve_expression(*model_, *parsed, *diagnostics_);
}

std::optional<std::vector<kb::Expr>> Compilation::resolve_goal(const std::string& origin, const std::string& text) {
  auto parsed = parse_goal_text(origin, text, *sources_, *diagnostics_);
  if (!parsed) return std::nullopt;
  std::vector<kb::Expr> alternatives;
  bool resolved = true;  // every alternative is resolved, so that each unknown name is reported
  for (const ast::Conjunction& alternative : *parsed) {
    auto expr = kb::resolve_expression(*model_, alternative, *diagnostics_);
    resolved = resolved && expr.has_value();
    if (expr) alternatives.push_back(std::move(*expr));
  }
  if (!resolved) return std::nullopt;
  return alternatives;
}

bool Compilation::check_initial_state(const kb::Expr& init) {
  reasoner::Knowledge closed = reasoner_->close_state(reasoner_->store().get(reasoner_->normalize(init)));
  if (!closed.clash) return true;
  const auto [first, second] = *closed.clash;
  Diagnostic& d = diagnostics_->error(fmt::format("the initial state is inconsistent: it knows both `{}` and `{}`, which are disjoint",
                                                  model_->concept_name(first), model_->concept_name(second)),
                                      init.loc);
  const explain::Replay replay(*reasoner_, init);
  const explain::Renderer renderer(*model_, *sources_, explain::path_state_names(*model_, replay, "init"), init.loc);
  explain::explain_clash(d, replay, renderer, *closed.clash);
  d.note(fmt::format("`{}` is declared here", model_->concept_name(first)), model_->concepts[first].loc)
      .note(fmt::format("`{}` is declared here", model_->concept_name(second)), model_->concepts[second].loc);
  return false;
}

foe::Foe& Compilation::foe_from(const kb::Expr& init, std::size_t max_states) {
  reasoner::NfId root = reasoner_->normalize(init);
  for (auto& [id, foe] : foes_) {
    if (id == root) return *foe;
  }
  PhaseTimer timer(*this, "foe");
  foes_.emplace_back(root, std::make_unique<foe::Foe>(*reasoner_, reasoner_->store().get(root), max_states));
  return *foes_.back().second;
}

bool Compilation::load_foe(const std::string& path, const kb::Expr& init) {
  PhaseTimer timer(*this, "foe");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in || in.bad()) {
    diagnostics_->error(fmt::format("cannot open the FOE file `{}`: {}", path, std::strerror(errno)));
    return false;
  }
  FileId file = sources_->add(path, std::move(text).str());
  std::unique_ptr<foe::Foe> saved = foe::read_foe_json(file, *sources_, *diagnostics_, *reasoner_);
  if (!saved) return false;
  reasoner::NfId root = reasoner_->normalize(init);
  if (saved->state(0).knowledge.description != reasoner_->close_state(reasoner_->store().get(root)).description) {
    diagnostics_->error(fmt::format("the FOE in `{}` starts from another initial state than `{}`", path,
                                    kb::to_string(*model_, init)),
                        init.loc)
        .help("plan with the initial state the FOE was written for (--init), or write the FOE again with --json");
    return false;
  }
  foes_.emplace_back(root, std::move(saved));
  return true;
}

std::vector<const foe::Foe*> Compilation::foes() const {
  std::vector<const foe::Foe*> out;
  for (const auto& entry : foes_) out.push_back(entry.second.get());
  return out;
}

bool Compilation::make_foe(const std::optional<kb::Expr>& init_override, bool build_whole, std::size_t max_states) {
  const std::optional<kb::Expr>& init = init_override ? init_override : model_->init;
  if (!init) {
    diagnostics_->error("the KB has no initial state: write `init C;` or pass --init");
    return false;
  }
  foe_ = &foe_from(*init, max_states);
  PhaseTimer timer(*this, "foe");
  if (build_whole) foe_->build_all();
  if (foe_->problem()) {
    report_foe_problem(*foe_, *init, *sources_, *diagnostics_);
    return false;
  }
  return true;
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
  // Why the state at the end of that path knows each of the two.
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

void Compilation::warn_unused_actions() {
  // Actions that no rule enables were reported by elaboration already.
  std::vector<bool> enabled(model_->roles.size(), false);
  for (const kb::Rule& rule : model_->rules) {
    for (kb::RoleId role : rule.rhs.kappas) enabled[role] = true;
  }
  std::vector<bool> used(model_->roles.size(), false);
  for (foe::StateId id = 0; id < foe_->size(); ++id) {  // the current FOE, built whole
    for (const foe::Edge& edge : foe_->state(id).edges) used[edge.role] = true;
  }
  for (const kb::Action& action : model_->actions) {
    bool sensing = action.kind == kb::ActionKind::sensing;
    if (!enabled[action.role] && !(sensing && enabled[action.negative_role])) continue;
    if (!used[action.role] && !(sensing && used[action.negative_role])) {
      diagnostics_->warning(fmt::format("action `{}` is never executable from the initial state", action.name), action.loc);
    }
  }
}

}  // namespace tino::driver
