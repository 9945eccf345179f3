#pragma once
// The thesis's published plans (sections 8.1.4, 8.2, 8.3) built by hand as
// plan::ConditionalPlan values, for the emitter tests, the generated-code
// checks and the examples' fixtures. Not the planner's output: the planner's
// golden tests compare its plans with the same listings.

#include <string>
#include <vector>

#include "plan/plan.hpp"

namespace tino::testing {

// Step builders. Bindings follow the office KB: FollowCxToY ->
// FollowCorridor(CorridorX, DoorY | CorridorY), EnterDn / ExitDn ->
// EnterDoor / ExitDoor(Doorn), SenseOpenDoorn -> SenseOpenDoor(Doorn).
plan::Step follow(int from_corridor, char to_kind, int to, plan::Step next);
plan::Step enter(int door, plan::Step next);
plan::Step exit_door(int door, plan::Step next);
plan::Step sense_door(int door, plan::Step if_open, plan::Step if_closed);
plan::Step unbound(std::string action, plan::Step next);
plan::Step success();
plan::Step failure();

// Numbers the steps' states in preorder, fills the world table (every
// assignment of the sensed propositions, each with prior 1/2, none excluded)
// and the summary numbers from it.
plan::ConditionalPlan finish_plan(std::string kb, std::string goal, std::string init, plan::Step root);

plan::ConditionalPlan room12_from_corridor1();   // 8.1.4
plan::ConditionalPlan room13_from_room12();      // 8.2
plan::ConditionalPlan light_room10_off();        // 8.2
plan::ConditionalPlan pkg_room12();              // 8.3

// The listings as printed in the seed (the PDF's text), verbatim.
extern const char* const seed_room12_listing;
extern const char* const seed_room13_listing;
extern const char* const seed_light_room10_off_listing;
extern const char* const seed_pkg_room12_listing;

// Plausible plans for the other rooms of the surveillance task of 8.2 (the
// thesis prints only Room13's): Room10 -> Room11 -> Room12 -> Room13 -> Room10,
// and the four light checks; enough for the PATROL examples to run.
std::vector<plan::ConditionalPlan> surveillance_plans();

}  // namespace tino::testing
