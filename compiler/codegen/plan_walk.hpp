#pragma once
// Checks shared by the emitters: a plan tree is well formed (an action step
// has one successor, a sense step two and a proposition, a leaf none) and the
// plans of one call belong to one KB with distinct activity names.

#include <string>
#include <vector>

#include "plan/plan.hpp"

namespace tino::codegen {

// Throws std::invalid_argument naming the goal and the offending step.
void check_plan(const plan::ConditionalPlan& plan);
// check_plan for each, plus one KB and distinct activity names; returns the KB name.
std::string check_plans(const std::vector<plan::ConditionalPlan>& plans);

// The steps of one branch up to and including the sense step or leaf that ends
// it (action steps form chains; walking them iteratively keeps recursion depth
// to the number of nested sensing actions, not the plan's length).
std::vector<const plan::Step*> branch_steps(const plan::Step& first);

// A comment-safe rendering of user text: line breaks become spaces.
std::string one_line(const std::string& text);

// "OpenDoor4 = false, OpenDoor8 = false"
std::string describe_world(const plan::World& world);

}  // namespace tino::codegen
