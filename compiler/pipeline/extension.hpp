#pragma once
// Stage 4 of the pipeline, reasoner -> FOE: the first-order extension of the
// KB from each initial state the run plans from (foe/foe.hpp), or the one a
// previous run saved (`--from-foe`, foe/foe_reader.hpp).
//
// One FOE per initial state per run: made on first use and shared by every
// later stage. The planner builds the part its search reaches, --dot/--json
// complete the same FOE (Foe::build_all only appends states), `--explain`
// reads it, so a state number means one state in every output of the run.

#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "foe/foe.hpp"
#include "pipeline/reasoned_kb.hpp"

namespace tino::pipeline {

class Extension {
 public:
  Extension(const ReasonedKb& reasoned, std::size_t max_states) : reasoned_(&reasoned), max_states_(max_states) {}

  const ReasonedKb& reasoned() const { return *reasoned_; }
  const kb::Model& model() const { return reasoned_->model(); }
  reasoner::Reasoner& reasoner() const { return reasoned_->reasoner(); }
  std::size_t max_states() const { return max_states_; }

  // The FOE rooted at `init`, made (empty, expanded on demand) on first use.
  foe::Foe& from(Session& session, const kb::Expr& init);
  // Reads a saved FOE (the JSON of `tinoc --json`) in place of building the
  // one from `init`: planning from `init` then runs on the saved states. The
  // file must be of this KB and start from `init`.
  bool load(Session& session, const std::string& path, const kb::Expr& init);
  // Builds all of the FOE from `init`; reports a clash or the state limit.
  bool complete(Session& session, const kb::Expr& init);
  // Warnings that need the whole FOE from `init` (complete() first): actions
  // it never uses.
  void warn_unused_actions(Session& session, const kb::Expr& init);

  // Every FOE of the run, in the order they were made.
  std::vector<const foe::Foe*> all() const;

 private:
  const ReasonedKb* reasoned_;
  std::size_t max_states_;
  // By the normal form of their initial state; each refers to the reasoner.
  std::vector<std::pair<reasoner::NfId, std::unique_ptr<foe::Foe>>> foes_;
};

// Reports why an FOE stopped: the state limit, or a clash with a shortest
// path from init to a state that has it and why each of the two disjoint
// concepts is known there (replayed from `init` with provenance, explain/).
void report_foe_problem(foe::Foe& foe, const kb::Expr& init, const SourceManager& sources, DiagnosticEngine& diagnostics);

}  // namespace tino::pipeline
