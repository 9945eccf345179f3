#pragma once
// The planning stage of tinoc: for each requested goal (with its initial
// state), the best conditional plan, validated in every consistent world.

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/extension.hpp"
#include "pipeline/session.hpp"
#include "plan/plan.hpp"
#include "planner/world_model.hpp"

namespace tino::driver {

// What the user asked to plan for: a goal and, optionally, its own initial
// state (`--task Room10:Room11`, `goal Room11 from Room10;`).
struct GoalRequest {
  std::string name;                 // activity suffix; derived when empty
  std::vector<kb::Expr> goal;       // alternatives: reached when one of them is known
  std::optional<kb::Expr> from;     // the KB's (or --init's) initial state when empty
  std::string goal_text, from_text;
};

enum class PlanPolicy {
  best,    // emit the best plan, warn when it is weak
  strong,  // no strong plan is an error listing the worlds where the best one fails
  weak,    // accept the best weak plan silently
};

struct PlannedGoal {
  plan::ConditionalPlan plan;
  // What was planned for, for outputs that describe the problem rather than
  // the plan (--emit fond-pddl).
  std::vector<reasoner::NfId> goals;
  reasoner::NormalForm init;
  double seconds = 0;
  std::size_t beliefs = 0;
  std::size_t foe_states = 0;
  std::size_t sensed_propositions = 0;
  std::size_t irrelevant_propositions = 0;  // never sensed: the goal cannot depend on them
};

class PlanningStage {
 public:
  // Plans on the run's FOEs (one per initial state, shared with the later
  // stages), reporting into `session`.
  PlanningStage(pipeline::Session& session, pipeline::Extension& extension, std::string kb_name, std::string kb_path);

  // Plans every request; reports errors (no plan, not strong under --strong,
  // a plan that fails validation) into the session's diagnostics.
  std::vector<PlannedGoal> run(std::vector<GoalRequest> requests, const std::optional<kb::Expr>& default_init,
                               PlanPolicy policy);

 private:
  std::optional<PlannedGoal> plan_one(const GoalRequest& request, const kb::Expr& init, PlanPolicy policy);
  std::string derive_name(const GoalRequest& request, const kb::Expr& init);
  void explain_no_plan(const GoalRequest& request, const kb::Expr& init, foe::Foe& foe,
                       const std::vector<reasoner::NfId>& goals);
  void explain_closest_state(Diagnostic& d, const GoalRequest& request, const kb::Expr& init, foe::Foe& foe);

  pipeline::Session& session_;
  pipeline::Extension& extension_;
  std::string kb_name_, kb_path_;
  std::unique_ptr<planner::WorldModel> worlds_;
};

// The listing tinoc prints for a plan's numbers: kind, probability, the
// worlds it fails in, costs.
std::string plan_summary(const PlannedGoal& planned);

// A one-line outline of a plan tree: `A; S? (B; SUCCESS) : (FAIL)`.
std::string plan_outline(const plan::Step& step);

}  // namespace tino::driver
