#pragma once
// How fast a mission test runs the simulator. Under the sanitizers (the
// Debug ASan+UBSan build CI runs) the robot's control cycle and the
// simulator's cost several times what they do in Release, and CI runs two
// tests at once on two cores: at 20x a cycle has 5 ms of wall time, which
// such a build does not always get, and a robot that misses its SIPs drives on
// stale readings. There the missions run at a speed it keeps up with, still
// faster than real time.
#include <algorithm>

namespace tino::test {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool sanitized_build = true;
#else
inline constexpr bool sanitized_build = false;
#endif

constexpr double mission_speed(double release_speed) {
  return sanitized_build ? std::min(release_speed, 8.0) : release_speed;
}

}  // namespace tino::test
