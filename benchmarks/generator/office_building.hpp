#pragma once
// Generated office buildings for the FOE and planner benchmarks (issue 2,
// section 7): N corridors in a chain, three rooms per corridor each behind its
// own door, and a goal room with two doors, one from corridor ⌈N/2⌉ and one
// from corridor N. Every door is unknown; the robot starts in corridor 1.

#include <string>

namespace tino::bench {

enum class KnowledgeMode {
  forgotten,   // (a) sensed door states are forgotten by moving actions (the thesis's "minimum")
  persistent,  // (b) door knowledge persists through every action (the "maximum")
};

struct BuildingSpec {
  int corridors = 10;
  KnowledgeMode mode = KnowledgeMode::forgotten;
  bool one_goal_door_open = false;  // adds "at least one of the goal room's doors is open"
};

// The KB text, in the project's KB language (ASCII spelling), with
// `init Corridor1;` and `goal GoalRoom;`.
std::string office_building_kb(const BuildingSpec& spec);

}  // namespace tino::bench
