#pragma once
// The contract between activities and whatever runs them. An activity never
// runs a behavior itself: it hands the executor a request and suspends; the
// executor, from its own cycle (100 ms on the robot, an instant in the
// scripted world), reports how the behavior ended, which resumes the activity.
// Because activities are only ever resumed from the executor's loop, a future
// round-robin executor can interleave many of them, honour timeouts and stop
// behaviors without any change to activity code.

#include <cstdint>
#include <exception>
#include <optional>
#include <string>

#include "activity/behavior.hpp"

namespace tino::activity {

class Activity;

using RequestId = std::uint64_t;

struct BehaviorRequest {
  std::string action;                      // KB action name; empty for a plain behavior
  Behavior behavior;
  double cost = 0;                         // the planner's cost; 0 for a plain behavior
  std::optional<std::string> proposition;  // set for a sensing behavior: what it senses
  std::optional<std::chrono::milliseconds> timeout;
  bool noblock = false;                    // nobody waits for it
};

struct BehaviorResult {
  Outcome outcome = Outcome::failed;
  bool sensed = false;      // the sensed truth value, when a sensing behavior succeeded
  std::exception_ptr error; // the executor could not run it: rethrown in the activity
};

// Implemented by the awaiter of a waiting activity. The executor calls
// finish() exactly once, from its cycle, and must not touch the completion
// afterwards (finishing may destroy it together with the activity's frame).
class Completion {
 public:
  virtual void finish(BehaviorResult result) = 0;

 protected:
  ~Completion() = default;
};

class Executor {
 public:
  virtual ~Executor() = default;

  // `completion` is null for a noblock request. The executor must not resume
  // anything from inside submit(): it completes requests from its cycle.
  virtual RequestId submit(BehaviorRequest request, Completion* completion) = 0;

  // The activity waiting for `id` is being destroyed (or gave up on a noblock
  // behavior): stop the behavior, never call its completion. Unknown or
  // finished ids are ignored.
  virtual void cancel(RequestId id) noexcept = 0;

  // An activity started with noblock: the executor owns it from now on and
  // starts it from its cycle.
  virtual void adopt(Activity activity) = 0;
};

}  // namespace tino::activity
