#include "driver/compilation.hpp"

#include <fmt/format.h>

#include <algorithm>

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
  // Split at top-level disjunction symbols; the parts are ordinary expressions.
  std::vector<std::string> parts(1);
  int depth = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    depth += c == '(' ? 1 : c == ')' ? -1 : 0;
    auto at = [&](std::string_view word) { return text.compare(i, word.size(), word) == 0; };
    std::size_t skip = 0;
    if (depth == 0) {
      if (at("⊔")) skip = std::string_view("⊔").size();
      else if (c == '|') skip = 1;
      else if (at(" or ")) skip = 4;
    }
    if (skip > 0) {
      parts.emplace_back();
      i += skip - 1;
    } else {
      parts.back() += c;
    }
  }
  std::vector<kb::Expr> alternatives;
  for (const std::string& part : parts) {
    auto expr = resolve_expression(origin, part);
    if (!expr) return std::nullopt;
    alternatives.push_back(std::move(*expr));
  }
  return alternatives;
}

bool Compilation::make_foe(const std::optional<kb::Expr>& init_override, bool build_whole, std::size_t max_states) {
  const std::optional<kb::Expr>& init = init_override ? init_override : model_->init;
  if (!init) {
    diagnostics_->error("the KB has no initial state: write `init C;` or pass --init");
    return false;
  }
  PhaseTimer timer(*this, "foe");
  reasoner::NormalForm seed = reasoner_->store().get(reasoner_->normalize(*init));
  foe_ = std::make_unique<foe::Foe>(*reasoner_, std::move(seed), max_states);
  if (build_whole) foe_->build_all();
  if (foe_->problem()) {
    report_foe_problem(*foe_->problem(), *model_, *diagnostics_);
    return false;
  }
  return true;
}

void report_foe_problem(const foe::Problem& problem, const kb::Model& model, DiagnosticEngine& diagnostics) {
  if (problem.kind == foe::Problem::Kind::state_limit) {
    diagnostics.error(fmt::format("the FOE grew past {} states; stopped", problem.limit))
        .help("raise --max-states, or let sensed knowledge be forgotten by moving actions "
                          "(fewer `persist` declarations) so the FOE stays small");
    return;
  }
  std::vector<std::string> path;
  for (kb::RoleId role : problem.path) path.push_back(model.role_name(role));
  Diagnostic& d = diagnostics.error(fmt::format("the KB is inconsistent: a reachable state knows both `{}` and `{}`, which are disjoint",
                                                model.concept_name(problem.clash.first),
                                                model.concept_name(problem.clash.second)));
  d.note(path.empty() ? std::string("in the initial state")
                                  : fmt::format("path from init: {}", fmt::join(path, ", ")));
  d.note(fmt::format("`{}` is declared here", model.concept_name(problem.clash.first)),
                     model.concepts[problem.clash.first].loc});
  d.note(fmt::format("`{}` is declared here", model.concept_name(problem.clash.second)),
                     model.concepts[problem.clash.second].loc});
}

void Compilation::warn_unused_actions() {
  // Actions that no rule enables were reported by elaboration already.
  std::vector<bool> enabled(model_->roles.size(), false);
  for (const kb::Rule& rule : model_->rules) {
    for (kb::RoleId role : rule.rhs.kappas) enabled[role] = true;
  }
  std::vector<bool> used(model_->roles.size(), false);
  for (foe::StateId id = 0; id < foe_->size(); ++id) {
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
