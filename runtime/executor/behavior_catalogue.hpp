#pragma once
// What the robot executor runs: behaviors made by a catalogue from the name
// and artifacts an activity asks for. The executor knows nothing of motion:
// a running behavior steps once per cycle and says whether it is still at
// work, reached its goal or gave up; how it moves the robot (fuzzy rules
// blended into one velocity command, see runtime/behaviors) is the
// catalogue's business: on the robot, behaviors::VocabularyCatalogue, the
// behavior vocabulary bound to one robot's LPS and blender.

#include <memory>
#include <string>

#include "activity/executor.hpp"

namespace tino::executor {

enum class Progress { running, succeeded, failed };

struct Tick {
  Progress progress = Progress::running;
  bool sensed = false;  // for a sensing behavior that succeeded: the truth value it found
  std::string why;      // when it failed: a reason for people
};

class RunningBehavior {
 public:
  virtual ~RunningBehavior() = default;
  // Called once per cycle while the behavior is active, never after it ended.
  virtual Tick step() = 0;
  // Cancelled or timed out before it ended: let go of the robot.
  virtual void stop() noexcept {}
};

class BehaviorCatalogue {
 public:
  virtual ~BehaviorCatalogue() = default;
  // Throws (std::invalid_argument with a message) for an unknown behavior or
  // artifacts it cannot resolve; the executor fails the request with that error.
  virtual std::unique_ptr<RunningBehavior> make(const activity::BehaviorRequest& request) = 0;
};

}  // namespace tino::executor
