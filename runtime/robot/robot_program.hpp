#pragma once
// An on-robot program (tino-robot, or one a user builds with tino_add_robot):
// runs one of its KBs' activities on a Pioneer or tino-sim with the standard
// behaviors plus those its libraries register. The command line, the output
// and the exit codes (program/exit_code.hpp, docs/runtime.md) are the same for
// every such program. It owns SIGINT and SIGTERM while it runs: the robot is
// stopped, its motors disabled and the link closed, then it exits 130.

#include <string>
#include <vector>

#include "activity/registry.hpp"
#include "behaviors/register_behaviors.hpp"

namespace tino::robot {

// One KB's generated activities: `kb` as in `kb:NAME`, and the generated
// registry function (`tino::generated::office::activities`), and the KB
// with its tasks for replanning on board (`tinoc --emit knowledge`,
// docs/replanning.md); without it the activities run as generated.
struct KbActivities {
  std::string kb;
  const activity::Registry& (*registry)();
  const char* (*knowledge)() = nullptr;
};

// A user library's behaviors: its vocabulary name and its registration.
struct BehaviorLibrary {
  std::string name;
  behaviors::VocabularyRegistration registration;
};

struct RobotProgram {
  std::string name;          // for messages: "tino-robot"
  std::string default_map;   // --map's default; empty: --map is required
  std::vector<KbActivities> kbs;
  std::vector<BehaviorLibrary> libraries;
};

int run_robot_program(int argc, char** argv, const RobotProgram& program);

}  // namespace tino::robot
