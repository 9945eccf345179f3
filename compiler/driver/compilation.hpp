#pragma once
// The pipeline's stages held together in one object, for callers that run
// them step by step and then use them all: the compiler's tests, the
// benchmarks, `--from-map`, the fuzzers and the planner a robot carries on
// board. Each step builds the next typed stage (pipeline/) from the one
// before and reports into the one Session; a step that fails leaves the
// later stages unbuilt, and their accessors must not be called. tinoc's own
// driver (tinoc.cpp) holds the stages itself.

#include <optional>
#include <string>
#include <vector>

#include "foe/foe.hpp"
#include "frontend/ast.hpp"
#include "frontend/diagnostics.hpp"
#include "kb/model.hpp"
#include "pipeline/elaborated_kb.hpp"
#include "pipeline/extension.hpp"
#include "pipeline/parsed_kb.hpp"
#include "pipeline/reasoned_kb.hpp"
#include "pipeline/session.hpp"
#include "reasoner/reasoner.hpp"

namespace tino::driver {

using pipeline::PhaseTime;
using pipeline::PhaseTimer;
using pipeline::report_foe_problem;

class Compilation {
 public:
  Compilation() = default;
  Compilation(const Compilation&) = delete;
  Compilation& operator=(const Compilation&) = delete;

  // Parses the KB files (or "-" for standard input) as one KB, in order.
  bool parse(const std::vector<std::string>& paths);
  // One KB given as text.
  bool parse_text(std::string display_path, std::string text);
  bool elaborate();
  // Builds the reasoner; reports concepts that are incoherent by themselves.
  bool reason();

  // See pipeline::ElaboratedKb and pipeline::ReasonedKb.
  std::optional<kb::Expr> resolve_expression(const std::string& origin, const std::string& text);
  std::optional<std::vector<kb::Expr>> resolve_goal(const std::string& origin, const std::string& text);
  bool check_initial_state(const kb::Expr& init);

  // The FOE rooted at `init`, shared by every later use (pipeline::Extension;
  // the first call fixes the state limit of the run's FOEs).
  foe::Foe& foe_from(const kb::Expr& init, std::size_t max_states);
  // Makes foe_from(init) the current FOE (the KB's init unless overridden);
  // `build_whole` expands all of it. Reports a clash or the state limit.
  bool make_foe(const std::optional<kb::Expr>& init_override, bool build_whole, std::size_t max_states);
  // The current FOE (make_foe).
  foe::Foe& foe() { return *foe_; }
  bool has_foe() const { return foe_ != nullptr; }

  pipeline::Session& session() { return session_; }
  SourceManager& sources() { return session_.sources(); }
  DiagnosticEngine& diagnostics() { return session_.diagnostics(); }
  const std::vector<PhaseTime>& times() const { return session_.times(); }
  // An empty KB before parse() succeeded.
  const ast::KnowledgeBase& ast() const { return parsed_ ? parsed_->ast : empty_ast_; }
  const kb::Model& model() const { return elaborated_->model(); }
  reasoner::Reasoner& reasoner() { return reasoned_->reasoner(); }
  pipeline::Extension& extension(std::size_t max_states);

 private:
  pipeline::Session session_;
  // Each built from the one before it, which it refers to: declared in
  // pipeline order so that they are destroyed in reverse.
  std::optional<pipeline::ParsedKb> parsed_;
  std::optional<pipeline::ElaboratedKb> elaborated_;
  std::optional<pipeline::ReasonedKb> reasoned_;
  std::optional<pipeline::Extension> extension_;
  foe::Foe* foe_ = nullptr;
  ast::KnowledgeBase empty_ast_;
};

}  // namespace tino::driver
