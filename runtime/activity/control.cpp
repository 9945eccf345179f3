#include "activity/control.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace tino::activity {

bool WaitFor::await_ready() {
  ready_ = watch_.condition();
  return ready_;
}

void WaitFor::await_suspend(Activity::Handle waiter) {
  auto& executor = detail::executor_of(waiter);
  submitted(waiter, executor, executor.watch(std::move(watch_), this));
}

namespace {
bool has_signal(const Activity::promise_type& receiver, const std::string& signal) {
  return std::find(receiver.signals.begin(), receiver.signals.end(), signal) != receiver.signals.end();
}
}  // namespace

bool WaitSignal::await_suspend(Activity::Handle waiter) {
  receiver_ = &waiter.promise();
  if (receiver_->name.empty())
    throw std::logic_error(fmt::format(
        "wait_signal(\"{}\") in an activity without a name: only a named activity can receive signals", signal_));
  if (has_signal(*receiver_, signal_)) {
    ready_ = true;
    return false;
  }
  auto& executor = detail::executor_of(waiter);
  Watch watch{[receiver = receiver_, signal = signal_] { return has_signal(*receiver, signal); }, limit_};
  submitted(waiter, executor, executor.watch(std::move(watch), this));
  return true;
}

Outcome WaitSignal::await_resume() {
  const Outcome outcome = ready_ ? Outcome::succeeded : result().outcome;
  if (succeeded(outcome)) {
    auto& signals = receiver_->signals;
    signals.erase(std::find(signals.begin(), signals.end(), signal_));  // the first one sent
  }
  return outcome;
}

bool SendSignal::await_suspend(Activity::Handle caller) {
  delivered_ = board_of(caller).send(target_, signal_);
  return false;
}

bool ResumeActivity::await_suspend(Activity::Handle caller) {
  auto* target = board_of(caller).find(target_);
  found_ = target != nullptr;
  if (target) target->suspended = false;
  return false;
}

bool StateOf::await_suspend(Activity::Handle caller) {
  state_ = board_of(caller).state(target_);
  return false;
}

bool BoardOf::await_suspend(Activity::Handle caller) {
  board_ = &board_of(caller);
  return false;
}

bool SuspendActivity::await_suspend(Activity::Handle caller) {
  auto& executor = detail::executor_of(caller);
  auto* target = executor.board().find(target_);
  found_ = target != nullptr;
  if (!target) return false;
  target->suspended = true;
  if (!detail::runs_inside(caller.promise(), *target)) return false;
  // It suspended itself: wait on a condition that holds at once but is held
  // (like every request of a suspended activity) until someone resumes it.
  submitted(caller, executor, executor.watch(Watch{[] { return true; }, std::nullopt}, this));
  return true;
}

std::coroutine_handle<> InterruptActivity::await_suspend(Activity::Handle caller) {
  auto* target = detail::executor_of(caller).board().find(target_);
  found_ = target != nullptr;
  if (!target) return caller;
  target->state = Activity::State::interrupted;
  target->suspended = false;
  // The caller's frame stays suspended here until its owner destroys it with the target's.
  if (detail::runs_inside(caller.promise(), *target)) return detail::after_end(*target);
  return caller;
}

}  // namespace tino::activity
