#include "activity/activity.hpp"

#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "activity/board.hpp"

namespace tino::activity {

std::string_view to_string(Outcome outcome) {
  switch (outcome) {
    case Outcome::succeeded: return "succeeded";
    case Outcome::failed: return "failed";
    case Outcome::timed_out: return "timed out";
    case Outcome::stopped: return "stopped";
    case Outcome::interrupted: return "interrupted";
  }
  return "unknown";
}

std::string describe(const Behavior& behavior) {
  return fmt::format("{}({})", behavior.name, fmt::join(behavior.artifacts, ", "));
}

// --- Activity ---------------------------------------------------------------

Activity::Activity(Activity&& other) noexcept : handle_(std::exchange(other.handle_, {})) {}

Activity& Activity::operator=(Activity&& other) noexcept {
  if (this != &other) {
    if (handle_) handle_.destroy();
    handle_ = std::exchange(other.handle_, {});
  }
  return *this;
}

Activity::~Activity() {
  if (handle_) handle_.destroy();
}

Activity&& Activity::named(std::string_view name) && {
  if (!handle_) throw std::logic_error("named() on an empty (moved-from) activity");
  if (handle_.promise().executor) throw std::logic_error("an activity is named before it starts");
  handle_.promise().name = std::string{name};
  return std::move(*this);
}

void Activity::begin(Executor& executor) {
  if (!handle_) throw std::logic_error("begin() on an empty (moved-from) activity");
  if (handle_.promise().executor) throw std::logic_error("an activity can be begun only once");
  detail::attach(handle_.promise(), executor);
  if (handle_.promise().state != State::running) return;  // interrupted before it could begin
  handle_.resume();
}

Activity::promise_type::~promise_type() {
  if (board) board->leave(*this);
}

Activity::State Activity::state() const {
  return handle_ ? handle_.promise().state : State::failed;
}

Outcome Activity::outcome() const {
  switch (state()) {
    case State::running: return Outcome::stopped;
    case State::succeeded: return Outcome::succeeded;
    case State::failed:
    case State::error: return Outcome::failed;
    case State::interrupted: return Outcome::interrupted;
  }
  return Outcome::failed;
}

std::exception_ptr Activity::error() const { return handle_ ? handle_.promise().error : nullptr; }

std::coroutine_handle<> Activity::promise_type::FinalAwaiter::await_suspend(Handle self) noexcept {
  return detail::after_end(self.promise());
}

namespace detail {

std::coroutine_handle<> after_end(Activity::promise_type& ended) noexcept {
  Activity::promise_type* activity = &ended;
  auto fails_with = [](const Activity::promise_type& a) {
    return a.state == Activity::State::failed || a.state == Activity::State::interrupted;
  };
  while (fails_with(*activity) && activity->fails_parent && activity->parent) {
    activity->parent->state = Activity::State::failed;
    activity = activity->parent;
  }
  if (activity->continuation) return activity->continuation;
  return std::noop_coroutine();
}

Executor& executor_of(Activity::Handle activity) {
  if (!activity.promise().executor)
    throw std::logic_error("an activity started a behavior without an executor: run it with one");
  return *activity.promise().executor;
}

void attach(Activity::promise_type& activity, Executor& executor) {
  if (!activity.name.empty()) executor.board().enter(activity);  // throws before anything is set
  activity.executor = &executor;
}

Activity::promise_type* interrupted_around(Activity::promise_type& activity) noexcept {
  Activity::promise_type* outermost = nullptr;
  for (auto* a = &activity; a; a = a->parent)
    if (a->state == Activity::State::interrupted) outermost = a;
  return outermost;
}

Standing standing_of(const Activity::promise_type& activity) noexcept {
  bool held = false;
  for (auto* a = &activity; a; a = a->parent) {
    if (a->state == Activity::State::interrupted) return Standing::dropped;
    held = held || a->suspended;
  }
  return held ? Standing::held : Standing::active;
}

bool runs_inside(const Activity::promise_type& inner, const Activity::promise_type& outer) noexcept {
  for (auto* a = &inner; a; a = a->parent)
    if (a == &outer) return true;
  return false;
}

}  // namespace detail

std::coroutine_handle<> FailAwaiter::await_suspend(Activity::Handle self) noexcept {
  self.promise().state = Activity::State::failed;
  return detail::after_end(self.promise());
}

// --- behaviors --------------------------------------------------------------

PendingCall::~PendingCall() {
  if (pending_) executor_->cancel(id_);
}

void PendingCall::submitted(Activity::Handle waiter, Executor& executor, RequestId id) {
  waiter_ = waiter;
  executor_ = &executor;
  id_ = id;
  pending_ = true;
}

Standing PendingCall::standing() const noexcept { return detail::standing_of(waiter_.promise()); }

void PendingCall::finish(BehaviorResult result) {
  pending_ = false;
  result_ = std::move(result);
  // This awaiter may be destroyed (with the frame) during resume(): touch nothing after it.
  if (auto* interrupted = detail::interrupted_around(waiter_.promise())) {
    detail::after_end(*interrupted).resume();
    return;
  }
  if (!result_.error && fails_activity_ && !succeeded(result_.outcome)) {
    auto& activity = waiter_.promise();
    activity.state = Activity::State::failed;
    detail::after_end(activity).resume();
    return;
  }
  waiter_.resume();
}

const BehaviorResult& PendingCall::result() const {
  if (result_.error) std::rethrow_exception(result_.error);
  return result_;
}

void BehaviorCall::await_suspend(Activity::Handle waiter) {
  auto& executor = detail::executor_of(waiter);
  submitted(waiter, executor, executor.submit(request_, this));
}

bool NoblockBehavior::await_suspend(Activity::Handle starter) {
  request_.noblock = true;
  id_ = detail::executor_of(starter).submit(std::move(request_), nullptr);
  return false;
}

namespace {
BehaviorRequest request_for(const Behavior& behavior) {
  BehaviorRequest request;
  request.behavior = behavior;
  return request;
}
BehaviorRequest request_for(const Action& action) {
  BehaviorRequest request;
  request.action = action.name;
  request.behavior = action.behavior;
  request.cost = action.cost;
  request.timeout = action.timeout;
  return request;
}
template <class What>
BehaviorRequest with_timeout(const What& what, Timeout limit) {
  auto request = request_for(what);
  request.timeout = limit.limit;
  return request;
}
template <class What>
BehaviorRequest sensing(const What& what, std::string_view proposition) {
  auto request = request_for(what);
  request.proposition = std::string{proposition};
  return request;
}
}  // namespace

StartBehavior start(const Behavior& behavior) { return StartBehavior{request_for(behavior)}; }
StartBehavior start(const Behavior& behavior, Timeout limit) { return StartBehavior{with_timeout(behavior, limit)}; }
StartBehavior start(const Action& action) { return StartBehavior{request_for(action)}; }
StartBehavior start(const Action& action, Timeout limit) { return StartBehavior{with_timeout(action, limit)}; }
NoblockBehavior start(const Behavior& behavior, Noblock) { return NoblockBehavior{request_for(behavior)}; }
NoblockBehavior start(const Action& action, Noblock) { return NoblockBehavior{request_for(action)}; }
SenseBehavior sense(const Behavior& behavior, std::string_view proposition) {
  return SenseBehavior{sensing(behavior, proposition)};
}
SenseBehavior sense(const Action& action, std::string_view proposition) {
  return SenseBehavior{sensing(action, proposition)};
}
SenseBehavior sense(const Action& action, std::string_view proposition, Timeout limit) {
  auto request = sensing(action, proposition);
  request.timeout = limit.limit;
  return SenseBehavior{std::move(request)};
}

// --- activities -------------------------------------------------------------

std::coroutine_handle<> StartActivity::await_suspend(Activity::Handle parent) {
  auto child = child_.handle_;
  if (!child) throw std::logic_error("start() of an empty (moved-from) activity");
  if (child.promise().executor) throw std::logic_error("an activity can be started only once");
  auto& promise = child.promise();
  detail::attach(promise, detail::executor_of(parent));
  promise.continuation = parent;
  promise.parent = &parent.promise();
  promise.fails_parent = fails_parent_;
  return child;
}

Outcome StartActivity::await_resume() const {
  if (auto error = child_.error()) std::rethrow_exception(error);
  return child_.outcome();
}

StartActivity start(Activity&& activity) { return StartActivity{std::move(activity)}; }
NoblockActivity start(Activity&& activity, Noblock) { return NoblockActivity{std::move(activity)}; }

bool NoblockActivity::await_suspend(Activity::Handle starter) {
  detail::executor_of(starter).adopt(std::move(child_));
  return false;
}

}  // namespace tino::activity
