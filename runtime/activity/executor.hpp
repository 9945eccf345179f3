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
#include <functional>
#include <optional>
#include <string>

#include "activity/behavior.hpp"

namespace tino::activity {

class Activity;
class Board;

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

// Colbert's `waitfor`: a condition the executor tests once per cycle, from
// the cycle after it was submitted. It completes succeeded in the first cycle
// the condition holds, timed_out when `timeout` (rounded up to whole cycles)
// has passed first. The condition must not resume or start anything.
struct Watch {
  std::function<bool()> condition;
  std::optional<std::chrono::milliseconds> timeout{};
};

// Where the activity waiting for a request stands, asked by the executor
// every cycle: `held` while that activity (or one it runs inside) is
// suspended: the behavior must not run and its timeout does not count;
// `dropped` once one of them has been interrupted: the executor stops the
// behavior and finishes the request with Outcome::interrupted.
enum class Standing { active, held, dropped };

// Implemented by the awaiter of a waiting activity. The executor calls
// finish() exactly once, from its cycle, and must not touch the completion
// afterwards (finishing may destroy it together with the activity's frame).
class Completion {
 public:
  virtual void finish(BehaviorResult result) = 0;
  virtual Standing standing() const noexcept { return Standing::active; }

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

  // Colbert's `waitfor`: completes `completion` (never null) as Watch says.
  // cancel() takes its id like a behavior's.
  virtual RequestId watch(Watch watch, Completion* completion) = 0;

  // The named activities this executor runs: their states and signals.
  virtual Board& board() noexcept = 0;
};

}  // namespace tino::activity
