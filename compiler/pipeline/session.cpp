#include "pipeline/session.hpp"

#include <algorithm>

namespace tino::pipeline {

void Session::record_time(std::string_view phase, std::chrono::steady_clock::duration elapsed) {
  const double seconds = std::chrono::duration<double>(elapsed).count();
  auto it = std::find_if(times_.begin(), times_.end(), [&](const PhaseTime& t) { return t.phase == phase; });
  if (it != times_.end()) {
    it->seconds += seconds;
  } else {
    times_.push_back({std::string(phase), seconds});
  }
}

}  // namespace tino::pipeline
