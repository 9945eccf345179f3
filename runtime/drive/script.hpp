#pragma once
// tino-drive's motion scripts: `vel 200; wait 2; rvel 30; wait 3; stop`.
// Waits count SIP cycles (100 ms of robot time each), so a script runs the
// same on a robot and on a simulator sped up with --speed.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tino::drive {

struct Step {
  enum class Kind { vel, rvel, head, vel2, stop, wait, sonar, seto } kind;
  double a = 0, b = 0;  // mm/s, deg/s, deg, seconds; vel2: left, right; sonar: 0/1
};

struct ScriptError {
  std::size_t statement = 0;  // 1-based
  std::string message;
};

// Statements are separated by `;` or newlines; `#` starts a comment.
std::optional<std::vector<Step>> parse_script(std::string_view text, ScriptError& error);

}  // namespace tino::drive
