#include "generator/office_building.hpp"

#include <fmt/format.h>

namespace tino::bench {
namespace {

// One door: its corridor side, its room, and the four axioms of a door.
void write_door(std::string& kb, const std::string& door, const std::string& corridor, const std::string& room,
                KnowledgeMode mode) {
  kb += fmt::format("CloseTo{0} <= {1};\n", door, corridor);
  kb += fmt::format("moving FollowTo{0} = FollowCorridor({1}, {0});\n", door, corridor);
  kb += fmt::format("{1} -> exists_K FollowTo{0} and all FollowTo{0}.CloseTo{0};\n", door, corridor);
  kb += fmt::format("moving Enter{0} = EnterDoor({0});\nmoving Exit{0} = ExitDoor({0});\n", door);
  kb += fmt::format("sensing SenseOpen{0} senses Open{0} / Closed{0} = SenseDoor({0});\n", door);
  kb += fmt::format("CloseTo{0} and Open{0} -> exists_K Enter{0} and all Enter{0}.{1};\n", door, room);
  kb += fmt::format("{1} and Open{0} -> exists_K Exit{0} and all Exit{0}.CloseTo{0};\n", door, room);
  kb += fmt::format("sense SenseOpen{0} when CloseTo{0};\nsense SenseOpen{0} when {1};\n", door, room);
  if (mode == KnowledgeMode::persistent) kb += fmt::format("persist Open{0}, Closed{0} through moving;\n", door);
}

}  // namespace

std::string office_building_kb(const BuildingSpec& spec) {
  const int n = spec.corridors;
  std::string kb = fmt::format("// Generated office building: {} corridors, {} rooms, mode {}{}\n", n, 3 * n + 1,
                               spec.mode == KnowledgeMode::forgotten ? "(a) forgotten" : "(b) persistent",
                               spec.one_goal_door_open ? ", at least one goal door open" : "");
  kb += "concept Corridor, Room;\ndisjoint Corridor, Room;\n";
  for (int c = 1; c <= n; ++c) kb += fmt::format("Corridor{} <= Corridor;\n", c);
  for (int c = 1; c < n; ++c) {
    for (auto [from, to] : {std::pair{c, c + 1}, std::pair{c + 1, c}}) {
      kb += fmt::format("moving FollowC{0}ToC{1} = FollowCorridor(Corridor{0}, Corridor{1});\n", from, to);
      kb += fmt::format("Corridor{0} -> exists_K FollowC{0}ToC{1} and all FollowC{0}ToC{1}.Corridor{1};\n", from, to);
    }
  }
  for (int c = 1; c <= n; ++c) {
    for (int r = 1; r <= 3; ++r) {
      std::string room = fmt::format("Room{}_{}", c, r);
      kb += fmt::format("{} <= Room;\n", room);
      write_door(kb, fmt::format("Door{}_{}", c, r), fmt::format("Corridor{}", c), room, spec.mode);
    }
  }
  kb += "GoalRoom <= Room;\n";
  write_door(kb, "GoalDoorA", fmt::format("Corridor{}", (n + 1) / 2), "GoalRoom", spec.mode);
  write_door(kb, "GoalDoorB", fmt::format("Corridor{}", n), "GoalRoom", spec.mode);
  if (spec.one_goal_door_open) kb += "top <= OpenGoalDoorA or OpenGoalDoorB;\n";
  kb += "init Corridor1;\ngoal GoalRoom;\n";
  return kb;
}

}  // namespace tino::bench
