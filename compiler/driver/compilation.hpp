#pragma once
// One run of tinoc's pipeline, stage by stage: parse -> elaborate -> reason ->
// FOE (-> plan, in the planner's stages). Each stage reports into one
// DiagnosticEngine and says whether the next may run; the driver (tinoc.cpp)
// strings them together, and tests call them one by one.

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "foe/foe.hpp"
#include "frontend/ast.hpp"
#include "frontend/diagnostics.hpp"
#include "kb/model.hpp"
#include "reasoner/reasoner.hpp"

namespace tino::driver {

struct PhaseTime {
  std::string phase;
  double seconds = 0;
};

class Compilation {
 public:
  Compilation();

  // Parses the KB files (or "-" for standard input) as one KB, in order.
  bool parse(const std::vector<std::string>& paths);
  // For tests: one KB given as text.
  bool parse_text(std::string display_path, std::string text);
  bool elaborate();
  // Builds the reasoner; reports concepts that are incoherent by themselves.
  bool reason();
  // A concept expression from the command line, resolved against the KB.
  std::optional<kb::Expr> resolve_expression(const std::string& origin, const std::string& text);
  // A goal: concept expressions joined by `⊔` (`or`, `|`), with parentheses,
  // reached when one alternative of its disjunctive normal form is known
  // (`OpenDoor4 ⊔ ClosedDoor4`: know whether Door4 is open, semantics.md
  // section 4).
  std::optional<std::vector<kb::Expr>> resolve_goal(const std::string& origin, const std::string& text);
  // Reports an initial state that is inconsistent by itself (it knows two
  // disjoint concepts once closed), at its location.
  bool check_initial_state(const kb::Expr& init);
  // The FOE rooted at `init`, made on first use and then shared by every
  // stage of the run: the planner builds the part it needs, --dot/--json the
  // rest, and every output numbers the states the same way.
  foe::Foe& foe_from(const kb::Expr& init, std::size_t max_states);
  // Makes foe_from(init) the current FOE (the KB's init unless overridden);
  // `build_whole` expands all of it. Reports a clash or the state limit.
  bool make_foe(const std::optional<kb::Expr>& init_override, bool build_whole, std::size_t max_states);
  // Reads a saved FOE (the JSON of `tinoc --json`, foe/foe_reader.hpp) and
  // makes it the FOE from `init`, in place of building one: planning from
  // `init` then runs on the saved states. The file must start from `init`.
  bool load_foe(const std::string& path, const kb::Expr& init);
  // Warnings that need the whole FOE: actions it never uses.
  void warn_unused_actions();

  SourceManager& sources() { return *sources_; }
  DiagnosticEngine& diagnostics() { return *diagnostics_; }
  const ast::KnowledgeBase& ast() const { return ast_; }
  const kb::Model& model() const { return *model_; }
  reasoner::Reasoner& reasoner() { return *reasoner_; }
  // The current FOE (make_foe).
  foe::Foe& foe() { return *foe_; }
  bool has_foe() const { return foe_ != nullptr; }
  // Every FOE of the run, in the order they were made.
  std::vector<const foe::Foe*> foes() const;
  const std::vector<PhaseTime>& times() const { return times_; }
  // The files named on the command line (not the ones they include).
  bool is_main_file(FileId file) const;
  // Time spent in a phase, accumulated.
  void record_time(const std::string& phase, std::chrono::steady_clock::duration elapsed);

 private:
  std::unique_ptr<SourceManager> sources_;  // stable address for the engine
  std::unique_ptr<DiagnosticEngine> diagnostics_;
  ast::KnowledgeBase ast_;
  std::optional<kb::Model> model_;
  std::unique_ptr<reasoner::Reasoner> reasoner_;  // refers to *model_
  // By the normal form of their initial state; each refers to *reasoner_.
  std::vector<std::pair<reasoner::NfId, std::unique_ptr<foe::Foe>>> foes_;
  foe::Foe* foe_ = nullptr;
  std::vector<PhaseTime> times_;
  std::vector<FileId> main_files_;
};

// Reports why an FOE stopped: the state limit, or a clash with a shortest
// path from init to a state that has it.
// Why each of the two disjoint concepts is known there comes from replaying
// that path from `init` with provenance (explain/).
void report_foe_problem(foe::Foe& foe, const kb::Expr& init, const SourceManager& sources, DiagnosticEngine& diagnostics);

// Scope timer that adds to a Compilation's phase times.
class PhaseTimer {
 public:
  PhaseTimer(Compilation& compilation, std::string phase)
      : compilation_(compilation), phase_(std::move(phase)), start_(std::chrono::steady_clock::now()) {}
  ~PhaseTimer() { compilation_.record_time(phase_, std::chrono::steady_clock::now() - start_); }
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;

 private:
  Compilation& compilation_;
  std::string phase_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace tino::driver
