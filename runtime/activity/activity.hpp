#pragma once
// Activities: C++20 coroutines that read like Colbert (thesis, section 3.2.4).
//
//   Activity goToRoom(Behavior follow, Behavior enter) {
//     if (succeeded(co_await start(follow, timeout(10s))))
//       co_await start(enter).or_fail();
//     else
//       co_await fail();
//   }
//
//   co_await start(b)            run behavior b to its end, yield its Outcome
//   co_await start(b).or_fail()  the same; if b does not succeed the activity fails
//   co_await sense(b, "S")       run the sensing behavior, yield the truth value of S
//                                (a sensing behavior that does not succeed fails the activity)
//   co_await start(b, noblock)   start b alongside and go on at once
//   co_await start(act())        run another activity to its end, yield its Outcome
//   co_await start(act)          the same, Colbert's `start act;`
//   co_await fail()              end this activity in failure
//   PATROL(3).named("patrol")    put it on the executor's board under that name, for
//                                waitfor, signals, suspend, resume, interrupt and its
//                                state (activity/control.hpp, activity/board.hpp)
//
// An Activity owns its coroutine frame (RAII); destroying an unfinished one
// destroys the activities it waits for and cancels their pending behaviors
// with the executor. An exception thrown in an activity ends it and is
// rethrown in the activity that started it (and by the executor at the top).

#include <coroutine>
#include <exception>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "activity/behavior.hpp"
#include "activity/executor.hpp"

namespace tino::activity {

class Activity {
 public:
  struct promise_type;
  using Handle = std::coroutine_handle<promise_type>;

  enum class State { running, succeeded, failed, error, interrupted };

  Activity(Activity&& other) noexcept;
  Activity& operator=(Activity&& other) noexcept;
  Activity(const Activity&) = delete;
  Activity& operator=(const Activity&) = delete;
  ~Activity();

  // Gives the activity a name on its executor's board (before it starts):
  // `co_await start(PATROL(3).named("patrol"), noblock);`
  Activity&& named(std::string_view name) &&;

  // For executors: run the activity up to its first suspension; from then on
  // it is resumed only by the completions of its requests.
  void begin(Executor& executor);

  State state() const;
  bool finished() const { return state() != State::running; }
  // succeeded, failed (also after an exception), interrupted, or stopped while running.
  Outcome outcome() const;
  // The exception that ended the activity, if any.
  std::exception_ptr error() const;

 private:
  friend struct promise_type;
  friend class StartActivity;
  friend class NoblockActivity;
  explicit Activity(Handle handle) noexcept : handle_(handle) {}

  Handle handle_;
};

struct Activity::promise_type {
  State state = State::running;
  std::exception_ptr error;
  Executor* executor = nullptr;           // not owned: set when the activity starts
  std::coroutine_handle<> continuation;   // the activity waiting for this one, if any
  promise_type* parent = nullptr;         // its promise
  bool fails_parent = false;              // started with .or_fail()
  std::string name;                       // on the executor's board when not empty
  Board* board = nullptr;                 // not owned: where it was entered, if named
  bool suspended = false;                 // by suspend(name): what it waits for is held
  std::vector<std::string> signals;       // sent to it, not yet taken by wait_signal

  promise_type() = default;
  promise_type(const promise_type&) = delete;
  promise_type& operator=(const promise_type&) = delete;
  ~promise_type();

  Activity get_return_object() noexcept { return Activity{Handle::from_promise(*this)}; }
  std::suspend_always initial_suspend() noexcept { return {}; }
  struct FinalAwaiter {
    bool await_ready() noexcept { return false; }
    std::coroutine_handle<> await_suspend(Handle self) noexcept;
    void await_resume() noexcept {}
  };
  FinalAwaiter final_suspend() noexcept { return {}; }
  void return_void() noexcept { state = State::succeeded; }
  void unhandled_exception() noexcept {
    state = State::error;
    error = std::current_exception();
  }
};

namespace detail {
// Where control goes once the activity of `ended` has ended: its waiting
// parent, or (when a failure or an interruption propagates through
// .or_fail()) the first ancestor's parent that does not fail with it;
// nowhere for a top activity.
std::coroutine_handle<> after_end(Activity::promise_type& ended) noexcept;
Executor& executor_of(Activity::Handle activity);
// Gives a starting activity its executor and enters it on the board if named.
void attach(Activity::promise_type& activity, Executor& executor);
// The outermost activity interrupted among `activity` and those it runs
// inside (its parents, up to a top or noblock activity), or null.
Activity::promise_type* interrupted_around(Activity::promise_type& activity) noexcept;
// Standing of a request `activity` waits for (executor.hpp).
Standing standing_of(const Activity::promise_type& activity) noexcept;
// True when `inner` is `outer` or runs inside it.
bool runs_inside(const Activity::promise_type& inner, const Activity::promise_type& outer) noexcept;
}  // namespace detail

// An activity suspended on one executor request (a behavior or a watch):
// cancels it if the activity is destroyed while waiting, reports the
// activity's standing, and resumes it (or ends it) when the request finishes.
class PendingCall : public Completion {
 public:
  PendingCall(const PendingCall&) = delete;
  PendingCall& operator=(const PendingCall&) = delete;
  PendingCall& operator=(PendingCall&&) = delete;
  ~PendingCall();

  void finish(BehaviorResult result) override;
  Standing standing() const noexcept override;

 protected:
  explicit PendingCall(bool fails_activity) : fails_activity_(fails_activity) {}
  // Awaiters are moved only before they are awaited (or_fail()), never while pending.
  PendingCall(PendingCall&& other) noexcept : fails_activity_(other.fails_activity_) {}

  void submitted(Activity::Handle waiter, Executor& executor, RequestId id);
  const BehaviorResult& result() const;  // rethrows the executor's error

  bool fails_activity_;

 private:
  Activity::Handle waiter_;
  Executor* executor_ = nullptr;
  RequestId id_ = 0;
  bool pending_ = false;
  BehaviorResult result_;
};

// Shared by the behavior awaiters: submits the request when the activity suspends.
class BehaviorCall : public PendingCall {
 public:
  BehaviorCall(BehaviorCall&& other) noexcept = default;

  bool await_ready() const noexcept { return false; }
  void await_suspend(Activity::Handle waiter);

 protected:
  BehaviorCall(BehaviorRequest request, bool fails_activity)
      : PendingCall(fails_activity), request_(std::move(request)) {}

  BehaviorRequest request_;
};

class RequiredBehavior : public BehaviorCall {
 public:
  void await_resume() const { (void)result(); }

 private:
  friend class StartBehavior;
  explicit RequiredBehavior(BehaviorRequest request) : BehaviorCall(std::move(request), true) {}
};

class StartBehavior : public BehaviorCall {
 public:
  explicit StartBehavior(BehaviorRequest request) : BehaviorCall(std::move(request), false) {}
  Outcome await_resume() const { return result().outcome; }
  // The activity fails when the behavior does not succeed.
  RequiredBehavior or_fail() && { return RequiredBehavior{std::move(request_)}; }
};

class SenseBehavior : public BehaviorCall {
 public:
  explicit SenseBehavior(BehaviorRequest request) : BehaviorCall(std::move(request), true) {}
  bool await_resume() const { return result().sensed; }
};

class NoblockBehavior {
 public:
  explicit NoblockBehavior(BehaviorRequest request) : request_(std::move(request)) {}
  bool await_ready() const noexcept { return false; }
  bool await_suspend(Activity::Handle starter);  // submits, never suspends
  RequestId await_resume() const noexcept { return id_; }

 private:
  BehaviorRequest request_;
  RequestId id_ = 0;
};

class RequiredActivity;

class StartActivity {
 public:
  explicit StartActivity(Activity child) : child_(std::move(child)) {}
  bool await_ready() const noexcept { return false; }
  std::coroutine_handle<> await_suspend(Activity::Handle parent);
  Outcome await_resume() const;
  // The starting activity fails when this one does not succeed.
  RequiredActivity or_fail() &&;

 protected:
  Activity child_;
  bool fails_parent_ = false;
};

class RequiredActivity : public StartActivity {
 public:
  void await_resume() const { (void)StartActivity::await_resume(); }

 private:
  friend class StartActivity;
  explicit RequiredActivity(Activity child) : StartActivity(std::move(child)) { fails_parent_ = true; }
};

inline RequiredActivity StartActivity::or_fail() && { return RequiredActivity{std::move(child_)}; }

class NoblockActivity {
 public:
  explicit NoblockActivity(Activity child) : child_(std::move(child)) {}
  bool await_ready() const noexcept { return false; }
  bool await_suspend(Activity::Handle starter);  // hands the child to the executor
  void await_resume() const noexcept {}

 private:
  Activity child_;
};

struct FailAwaiter {
  bool await_ready() const noexcept { return false; }
  std::coroutine_handle<> await_suspend(Activity::Handle self) noexcept;
  void await_resume() const noexcept {}  // never resumed: a failed activity has ended
};

// Parameters are references and string_views on purpose: g++ 12 corrupts a
// class-type argument passed *by value* to a function called inside a
// co_await expression (the bitwise-copied std::string frees a frame address).
StartBehavior start(const Behavior& behavior);
StartBehavior start(const Behavior& behavior, Timeout limit);
StartBehavior start(const Action& action);
StartBehavior start(const Action& action, Timeout limit);
NoblockBehavior start(const Behavior& behavior, Noblock);
NoblockBehavior start(const Action& action, Noblock);
SenseBehavior sense(const Behavior& behavior, std::string_view proposition);
SenseBehavior sense(const Action& action, std::string_view proposition);
SenseBehavior sense(const Action& action, std::string_view proposition, Timeout limit);
StartActivity start(Activity&& activity);
NoblockActivity start(Activity&& activity, Noblock);
inline FailAwaiter fail() { return {}; }

// Colbert's `start COND_PLAN_FOR_Room11;`: an activity named by its function
// (or any callable returning an Activity), made when started.
template <class Factory>
  requires std::is_invocable_r_v<Activity, Factory&>
StartActivity start(Factory&& factory) {
  return StartActivity{factory()};
}
template <class Factory>
  requires std::is_invocable_r_v<Activity, Factory&>
NoblockActivity start(Factory&& factory, Noblock) {
  return NoblockActivity{factory()};
}

}  // namespace tino::activity
