#pragma once
// The exit codes every runtime program shares: tino-robot and every robot
// tino_add_robot makes, tino-drive and tino-sim (docs/runtime.md has the
// table; the tool and fault tests assert it). tinoc keeps its own
// (compiler/driver/exit_codes.hpp): a compiler's outcomes (no plan, a
// resource limit) are not a robot's (a lost link), and scripts that call both
// read each table on its own. A new meaning gets a new code; a code never
// changes.

#include <string_view>

namespace tino::program {

enum class ExitCode : int {
  success = 0,        // the activity succeeded, the script ran, the simulation ended as asked
  failed = 1,         // the activity failed, ran out of --max-time, or ended with an error
  usage = 2,          // bad input: the command line, a map, an activity's name, a script, a vocabulary
  link_lost = 3,      // the robot fell silent or closed the connection during the run
  no_connection = 4,  // no connection to the robot at start-up
  interrupted = 130,  // SIGINT or SIGTERM (128 + SIGINT, the shell's convention for Ctrl-C)
};

constexpr int code(ExitCode exit_code) { return static_cast<int>(exit_code); }

constexpr std::string_view describe(ExitCode exit_code) {
  switch (exit_code) {
    case ExitCode::success: return "success";
    case ExitCode::failed: return "the activity failed";
    case ExitCode::usage: return "bad input";
    case ExitCode::link_lost: return "link lost";
    case ExitCode::no_connection: return "no connection";
    case ExitCode::interrupted: return "interrupted";
  }
  return "?";
}

}  // namespace tino::program
