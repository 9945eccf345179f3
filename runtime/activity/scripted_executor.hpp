#pragma once
// An executor over a scripted world, for tests, validation and dry runs: every
// sensing behavior reports the world's value of its proposition, every other
// behavior succeeds (unless the script says otherwise) after a number of
// 100 ms cycles (1 unless the script says otherwise). It records what was
// started, in order, with how it ended and what it cost. Watches (waitfor,
// wait_signal), suspension and interruption follow the robot executor's
// rules cycle for cycle: a behavior held by a suspension runs its whole
// duration again once resumed (the robot makes it afresh), its timeout
// counting only the cycles it ran; a dropped request ends in the completion
// pass it is found in.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "activity/activity.hpp"
#include "activity/adopted_activities.hpp"
#include "activity/board.hpp"
#include "activity/executor.hpp"

namespace tino::activity {

struct Script {
  // Sensed proposition -> truth value (the shape of a plan::World). Sensing a
  // proposition the world does not mention is an error in the activity.
  std::map<std::string, bool> world{};
  // Behaviors that do not succeed, by KB action name or else by behavior name.
  std::map<std::string, Outcome, std::less<>> outcomes{};
  // Cycles a behavior takes, by KB action name or else by behavior name.
  std::map<std::string, std::uint32_t, std::less<>> durations{};
  std::uint32_t default_duration = 1;
  // The run stops (Outcome::stopped) after this many cycles: bounds loops
  // such as PATROL's `while (1)`.
  std::uint64_t max_cycles = 100000;
};

struct TraceEntry {
  std::string action;  // KB action name; empty for a plain behavior
  Behavior behavior;
  std::optional<std::string> proposition;  // for a sensing behavior
  bool sensed = false;                     // its value, when it succeeded
  Outcome outcome = Outcome::stopped;      // stopped: still running when cancelled or at the end
  bool noblock = false;
  std::uint64_t started = 0;  // cycle
  std::uint64_t ended = 0;
  double cost = 0;

  // The entry of a behavior requested at `cycle`, still running.
  static TraceEntry started_at(BehaviorRequest request, std::uint64_t cycle);
};

// "SenseOpenDoor4 [SenseDoor(Door4)] OpenDoor4=false" and the like.
std::string describe(const TraceEntry& entry);

struct RunResult {
  Outcome outcome = Outcome::stopped;
  std::vector<TraceEntry> trace;  // in the order the behaviors were started
  double cost = 0;                // summed over every behavior started
  std::uint64_t cycles = 0;

  // The KB action names (or behavior descriptions) started, in order.
  std::vector<std::string> started() const;
};

class ScriptedExecutor final : public Executor {
 public:
  explicit ScriptedExecutor(Script script);
  ~ScriptedExecutor() override;
  ScriptedExecutor(const ScriptedExecutor&) = delete;
  ScriptedExecutor& operator=(const ScriptedExecutor&) = delete;

  // Runs the activity (and any it starts with noblock) until it ends or the
  // cycle budget is spent. An exception that ended it is rethrown here, after
  // everything has been cleaned up.
  RunResult run(Activity activity);

  RequestId submit(BehaviorRequest request, Completion* completion) override;
  void cancel(RequestId id) noexcept override;
  void adopt(Activity activity) override;
  RequestId watch(Watch watch, Completion* completion) override;
  Board& board() noexcept override { return board_; }

 private:
  static constexpr std::size_t no_trace = static_cast<std::size_t>(-1);

  struct Pending {
    RequestId id = 0;
    Completion* completion = nullptr;  // not owned; null for noblock
    std::uint64_t duration = 0;        // cycles one run of the behavior takes
    std::uint64_t run = 0;             // cycles it has run since it was (re)started
    std::uint64_t ran = 0;             // cycles it has run in all, against `limit`
    std::optional<std::uint64_t> limit;  // its timeout in cycles
    std::uint64_t since = 0;           // the cycle it was submitted in
    BehaviorResult result;
    std::optional<Watch> watch;        // set for waitfor and wait_signal
    std::size_t trace_index = no_trace;
  };

  Standing standing(const Pending& pending) const noexcept;
  void advance();
  bool ready(Pending& pending);
  void complete_due();

  Board board_;  // first: the activities' frames leave it when they are destroyed
  Script script_;
  std::uint64_t cycle_ = 0;
  RequestId next_id_ = 1;
  bool running_ = false;
  std::vector<TraceEntry> trace_;
  std::vector<Pending> pending_;
  AdoptedActivities adopted_;
  std::exception_ptr background_error_;
};

}  // namespace tino::activity
