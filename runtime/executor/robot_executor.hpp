#pragma once
// Colbert's executor (thesis, section 3.2.4) over real behaviors: a fixed
// cycle (100 ms of robot time, one SIP on a Pioneer) in which every active
// behavior steps once, requests whose behavior ended (or whose timeout ran
// out) are completed, and only then the activities waiting for them resume.
// Activities never run outside step(): the caller owns the clock (the robot's
// SIPs, or a test calling step() in a loop without sleeping).
//
// Watches (waitfor, wait_signal) are tested in the completion pass, after the
// behaviors stepped. A request whose activity is suspended is held: its
// behavior is stopped (stop(), then let go) and made afresh from the same
// request when the activity is resumed, and its timeout counts only the
// cycles it ran; a request whose activity was interrupted is dropped: the
// behavior is stopped and the request ends Outcome::interrupted.

#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "activity/activity.hpp"
#include "activity/adopted_activities.hpp"
#include "activity/executor.hpp"
#include "activity/scripted_executor.hpp"  // TraceEntry, RunResult
#include "executor/behavior_catalogue.hpp"

namespace tino::executor {

struct ExecutorHooks {
  // A behavior was started (entry.started is the cycle it was submitted in).
  std::function<void(const activity::TraceEntry& entry)> started;
  // It ended: outcome, sensed value, cycles; `why` is the behavior's reason when it failed.
  std::function<void(const activity::TraceEntry& entry, const std::string& why)> ended;
};

class RobotExecutor final : public activity::Executor {
 public:
  explicit RobotExecutor(BehaviorCatalogue& catalogue, ExecutorHooks hooks = {});
  ~RobotExecutor() override;
  RobotExecutor(const RobotExecutor&) = delete;
  RobotExecutor& operator=(const RobotExecutor&) = delete;

  // Begins the main activity (it runs up to its first start). Throws
  // std::logic_error when one is already running.
  void start(activity::Activity activity);
  // One cycle. False once the main activity has ended (or none was started).
  bool step();
  bool running() const;
  // Cancels every behavior and destroys every activity (the main one ends
  // `stopped`). Safe from the owner's thread only, at any time outside step().
  void stop_all() noexcept;

  // The main activity's outcome: stopped while it runs or after stop_all().
  activity::Outcome outcome() const { return outcome_; }
  // The exception that ended the main activity or a background one, if any.
  std::exception_ptr error() const { return error_; }
  std::uint64_t cycle() const { return cycle_; }
  const std::vector<activity::TraceEntry>& trace() const { return trace_; }
  std::size_t active_behaviors() const { return active_.size(); }

  // For tests and dry runs: start, then step until the activity ends or
  // `max_cycles` have passed; rethrows the activity's exception.
  activity::RunResult run(activity::Activity activity, std::uint64_t max_cycles);

  activity::RequestId submit(activity::BehaviorRequest request, activity::Completion* completion) override;
  void cancel(activity::RequestId id) noexcept override;
  void adopt(activity::Activity activity) override;
  activity::RequestId watch(activity::Watch watch, activity::Completion* completion) override;
  activity::Board& board() noexcept override { return board_; }
  const activity::Board& board() const noexcept { return board_; }

 private:
  static constexpr std::size_t no_trace = static_cast<std::size_t>(-1);

  struct Active {
    activity::RequestId id = 0;
    activity::Completion* completion = nullptr;  // not owned; null for noblock
    activity::BehaviorRequest request;           // kept to make the behavior afresh after a hold
    std::unique_ptr<RunningBehavior> behavior;   // null when refused, held, or a watch
    std::optional<activity::Watch> watch;        // set for waitfor and wait_signal
    std::optional<std::uint64_t> deadline;       // cycle at which it times out
    std::uint64_t since = 0;                     // cycle it was submitted in
    bool held = false;                           // its behavior was stopped for a suspension
    std::size_t trace_index = no_trace;
    bool ended = false;  // this cycle: result is final
    activity::BehaviorResult result;
    std::string why;
  };

  activity::Standing standing(const Active& active) const noexcept;
  bool hold(Active& active);
  bool ready(Active& active);
  void step_behaviors();
  void complete_ended();
  void finish_main();
  void close_entry(Active& active, activity::Outcome outcome);

  activity::Board board_;  // first: the activities' frames leave it when they are destroyed
  BehaviorCatalogue& catalogue_;
  ExecutorHooks hooks_;
  std::uint64_t cycle_ = 0;
  activity::RequestId next_id_ = 1;
  std::vector<activity::TraceEntry> trace_;
  std::vector<Active> active_;
  std::optional<activity::Activity> main_;
  activity::AdoptedActivities adopted_;
  activity::Outcome outcome_ = activity::Outcome::stopped;
  std::exception_ptr error_;
  bool stepping_ = false;
};

}  // namespace tino::executor
