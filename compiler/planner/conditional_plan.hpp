#pragma once
// From the planner's tree to the plan the code generators take
// (plan/plan.hpp), and its validation: the plan executed in every consistent
// world by replaying its actions through the reasoner, independently of the
// planner's search.

#include <optional>
#include <string>

#include "foe/foe.hpp"
#include "plan/plan.hpp"
#include "planner/planner.hpp"
#include "planner/world_model.hpp"

namespace tino::planner {

struct PlanRequest {
  std::string kb_name, kb_path;
  std::string goal_name, goal_text, init_text;
  std::vector<reasoner::NfId> goals;  // reached when one of them is known
  reasoner::NormalForm init;  // seed of the initial state
};

// Builds the plan::ConditionalPlan of a tree; the summary numbers and the
// world table come from validate(), not from the search.
plan::ConditionalPlan to_conditional_plan(const PlanTree& tree, const PlanRequest& request, foe::Foe& foe);

// Replays `plan` in every consistent world of the propositions it senses and
// fills plan.worlds, strong, success_probability, expected_cost and
// worst_case_cost. Returns a description of the first disagreement with the
// KB (an action that is not executable where the plan runs it, a SUCCESS
// leaf where the goal is not known), or nothing when the plan is sound.
std::optional<std::string> validate(plan::ConditionalPlan& plan, const PlanRequest& request,
                                    reasoner::Reasoner& reasoner, const WorldModel& worlds);

// "OpenDoor4 = false, OpenDoor8 = false"
std::string describe_world(const plan::World& world);

// The minimal conditions under which a validated plan fails: for each FAIL
// leaf that some failing world reaches, the outcomes the plan sensed on the
// way there, and nothing about propositions it never looked at (the worlds of
// plan.worlds that differ only in those are one condition).
std::vector<plan::World> failure_conditions(const plan::ConditionalPlan& plan);

}  // namespace tino::planner
