#pragma once
// Colbert's coordination between activities (thesis, section 3.2.4:
// "coordination among activities is achieved by a signaling mechanism ... an
// activity can send and receive signals and ask for the internal state of
// another one"). Activities are addressed by the name they were started with
// (`PATROL(3).named("patrol")`, activity/board.hpp).
//
//   co_await waitfor(cond)                 until cond() holds (tested once per cycle)
//   co_await waitfor(cond, timeout(5s))    Outcome: succeeded, or timed_out
//   co_await wait_signal("go")             until a "go" is sent to this activity (takes it)
//   co_await wait_signal("go", timeout(5s))    Outcome: succeeded, or timed_out
//   co_await send("patrol", "go")          bool: false when no "patrol" is running
//   co_await suspend("patrol")             bool: its behaviors stop, its time stands still
//   co_await resume("patrol")              bool: it goes on where it was
//   co_await interrupt("patrol")           bool: it ends, Outcome::interrupted
//   co_await state_of("patrol")            ActivityState
//   co_await board()                       Board&, for conditions over other activities
//   co_await own_name()                    std::string: the name it was started with, or ""
//
// Effects come from the executor's cycle: a suspended activity's behavior is
// stopped at the next completion pass and its request held (on the robot it
// is made afresh when resumed); an interrupted activity's request is dropped
// in the same pass, which ends it (and everything it runs) as interrupted. An
// activity that suspends or interrupts itself (or one it runs inside) does so
// at once. Like every co_await in an activity: bind the value in an
// init-statement, never inside an if or while condition (g++ 12).

#include <functional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "activity/activity.hpp"
#include "activity/board.hpp"

namespace tino::activity {

class WaitFor : public PendingCall {
 public:
  explicit WaitFor(Watch watch) : PendingCall(false), watch_(std::move(watch)) {}
  bool await_ready();  // true when the condition holds already: no cycle passes
  void await_suspend(Activity::Handle waiter);
  Outcome await_resume() const { return ready_ ? Outcome::succeeded : result().outcome; }

 private:
  Watch watch_;
  bool ready_ = false;
};

class WaitSignal : public PendingCall {
 public:
  WaitSignal(std::string_view signal, std::optional<std::chrono::milliseconds> limit)
      : PendingCall(false), signal_(signal), limit_(limit) {}
  bool await_ready() const noexcept { return false; }
  bool await_suspend(Activity::Handle waiter);  // does not suspend when the signal is there
  Outcome await_resume();

 private:
  std::string signal_;
  std::optional<std::chrono::milliseconds> limit_;
  Activity::promise_type* receiver_ = nullptr;
  bool ready_ = false;
};

// What send, resume, state_of and board share: done at once, never suspends.
class BoardCall {
 public:
  bool await_ready() const noexcept { return false; }

 protected:
  explicit BoardCall(std::string_view target) : target_(target) {}
  static Board& board_of(Activity::Handle caller) { return detail::executor_of(caller).board(); }
  std::string target_;
};

class SendSignal : public BoardCall {
 public:
  SendSignal(std::string_view to, std::string_view signal) : BoardCall(to), signal_(signal) {}
  bool await_suspend(Activity::Handle caller);
  bool await_resume() const noexcept { return delivered_; }

 private:
  std::string signal_;
  bool delivered_ = false;
};

class ResumeActivity : public BoardCall {
 public:
  explicit ResumeActivity(std::string_view name) : BoardCall(name) {}
  bool await_suspend(Activity::Handle caller);
  bool await_resume() const noexcept { return found_; }

 private:
  bool found_ = false;
};

class StateOf : public BoardCall {
 public:
  explicit StateOf(std::string_view name) : BoardCall(name) {}
  bool await_suspend(Activity::Handle caller);
  ActivityState await_resume() const noexcept { return state_; }

 private:
  ActivityState state_ = ActivityState::unknown;
};

class BoardOf : public BoardCall {
 public:
  BoardOf() : BoardCall({}) {}
  bool await_suspend(Activity::Handle caller);
  Board& await_resume() const noexcept { return *board_; }

 private:
  Board* board_ = nullptr;
};

class OwnName {
 public:
  bool await_ready() const noexcept { return false; }
  bool await_suspend(Activity::Handle caller) {
    name_ = caller.promise().name;
    return false;
  }
  std::string await_resume() { return std::move(name_); }

 private:
  std::string name_;
};

class SuspendActivity : public PendingCall {
 public:
  explicit SuspendActivity(std::string_view name) : PendingCall(false), target_(name) {}
  bool await_ready() const noexcept { return false; }
  // Suspends the caller only when it suspended itself (or one it runs inside).
  bool await_suspend(Activity::Handle caller);
  bool await_resume() const noexcept { return found_; }

 private:
  std::string target_;
  bool found_ = false;
};

class InterruptActivity {
 public:
  explicit InterruptActivity(std::string_view name) : target_(name) {}
  bool await_ready() const noexcept { return false; }
  // Goes on in the caller, or, when it interrupted itself (or one it runs
  // inside), to whoever waits for the interrupted activity.
  std::coroutine_handle<> await_suspend(Activity::Handle caller);
  bool await_resume() const noexcept { return found_; }

 private:
  std::string target_;
  bool found_ = false;
};

template <class Condition>
  requires std::is_invocable_r_v<bool, Condition&>
WaitFor waitfor(Condition&& condition) {
  return WaitFor{Watch{std::function<bool()>(std::forward<Condition>(condition)), std::nullopt}};
}
template <class Condition>
  requires std::is_invocable_r_v<bool, Condition&>
WaitFor waitfor(Condition&& condition, Timeout limit) {
  return WaitFor{Watch{std::function<bool()>(std::forward<Condition>(condition)), limit.limit}};
}
inline WaitSignal wait_signal(std::string_view signal) { return WaitSignal{signal, std::nullopt}; }
inline WaitSignal wait_signal(std::string_view signal, Timeout limit) { return WaitSignal{signal, limit.limit}; }
inline SendSignal send(std::string_view to, std::string_view signal) { return SendSignal{to, signal}; }
inline SuspendActivity suspend(std::string_view name) { return SuspendActivity{name}; }
inline ResumeActivity resume(std::string_view name) { return ResumeActivity{name}; }
inline InterruptActivity interrupt(std::string_view name) { return InterruptActivity{name}; }
inline StateOf state_of(std::string_view name) { return StateOf{name}; }
inline BoardOf board() { return BoardOf{}; }
inline OwnName own_name() { return OwnName{}; }

}  // namespace tino::activity
