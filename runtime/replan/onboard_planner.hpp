#pragma once
// The KB a robot program carries (`tinoc --emit knowledge`) and the
// compiler's own planner over it: a plan from any knowledge state, with the
// same objective as tinoc (docs/replanning.md). Internal to tino_replan: it
// includes the compiler's headers, which are not installed.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "knowledge/knowledge_state.hpp"
#include "plan/plan.hpp"

namespace tino::replan {

struct Task {
  std::string activity, goal, init;
};

struct Replan {
  std::optional<plan::ConditionalPlan> plan;  // none: no plan reaches the goal
  double success = 0, expected_cost = 0;      // conditioned on what was observed
  std::string from;                           // the knowledge state planned from, in the KB's words
  double milliseconds = 0;
};

// An action that failed where the robot knew `place`: not tried again from there.
struct Exclusion {
  std::string place;
  std::string action;
};

class OnBoardPlanner {
 public:
  // Throws std::invalid_argument when the knowledge is not a KB this program can plan on.
  explicit OnBoardPlanner(const std::string& knowledge_json);
  ~OnBoardPlanner();
  OnBoardPlanner(const OnBoardPlanner&) = delete;
  OnBoardPlanner& operator=(const OnBoardPlanner&) = delete;

  const std::vector<Task>& tasks() const;
  const Task* task(const std::string& activity) const;
  // The KB's place concepts as regions of `map` (from the bindings).
  std::vector<knowledge::PlaceConcept> place_concepts(const map::Map& map) const;

  // The best plan for `goal` from the state that knows `places` and `observed`.
  Replan plan(const std::string& goal, const std::vector<std::string>& places,
              const std::vector<knowledge::Literal>& observed, const std::vector<Exclusion>& excluded);
  // The best plan for a task from its own initial state, as tinoc planned it.
  Replan plan_task(const Task& task);
  // The place concepts known in a state of the FOE the last plan was made on.
  std::vector<std::string> places_known(std::uint32_t state) const;
  // The sensed literals a moving action's precondition needs (EnterD4: OpenDoor4).
  std::vector<knowledge::Literal> precondition_literals(const std::string& action) const;
  // The literal a sensing action's outcome makes known.
  knowledge::Literal sensed_literal(const std::string& proposition, bool value) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tino::replan
