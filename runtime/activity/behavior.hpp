#pragma once
// What an activity asks the robot to do: a behavior named by the runtime's
// vocabulary with its artifacts as strings (resolved to real behaviors and LPS
// artifacts by the executor), optionally as the binding of a KB action with
// the planner's cost. Plain values: they are copied into requests and traces.

#include <chrono>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tino::activity {

// `Behavior{"FollowCorridor", {"Corridor1", "Door4"}}`
struct Behavior {
  std::string name;
  std::vector<std::string> artifacts{};

  friend bool operator==(const Behavior&, const Behavior&) = default;
};

// A KB action bound to the behavior that implements it (what generated code
// starts): the KB name keeps traces and diagnostics in the user's words, the
// cost lets an executor sum what a run cost in the planner's units.
struct Action {
  std::string name;  // "FollowC1ToD4"
  Behavior behavior{};
  double cost = 1;
  // The KB's `timeout` binding option (`= EnterDoor(Door4) timeout 30 s`):
  // every start of the action has this limit unless the start gives its own.
  std::optional<std::chrono::milliseconds> timeout{};

  friend bool operator==(const Action&, const Action&) = default;
};

// How a behavior or an activity ended. `stopped`: it never ended by itself
// (the executor ran out of its cycle budget or was shut down). `interrupted`:
// another activity (or itself) ended it with interrupt(name), or it was part
// of an activity that was interrupted.
enum class Outcome { succeeded, failed, timed_out, stopped, interrupted };

std::string_view to_string(Outcome outcome);

// Colbert's `succeeded(X)`.
inline bool succeeded(Outcome outcome) { return outcome == Outcome::succeeded; }

// Colbert's `timeout N`: the executor ends the behavior with Outcome::timed_out
// when it has not finished after `limit` (rounded up to whole cycles).
struct Timeout {
  std::chrono::milliseconds limit;
};
inline Timeout timeout(std::chrono::milliseconds limit) { return Timeout{limit}; }

// Colbert's `noblock`: start and go on at once, the started behavior or
// activity running alongside.
struct Noblock {};
inline constexpr Noblock noblock{};

// "FollowCorridor(Corridor1, Door4)", for traces and messages.
std::string describe(const Behavior& behavior);

}  // namespace tino::activity
