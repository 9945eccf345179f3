#include "executor/robot_executor.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "geometry/geometry.hpp"

namespace tino::executor {

using activity::Outcome;

namespace {

// A limit is read once per cycle: even one shorter than a cycle lasts one.
std::uint64_t cycles_for(std::chrono::milliseconds limit) {
  return std::max<std::uint64_t>(geometry::duration_to_cycles(limit), 1);
}

}  // namespace

RobotExecutor::RobotExecutor(BehaviorCatalogue& catalogue, ExecutorHooks hooks)
    : catalogue_(catalogue), hooks_(std::move(hooks)) {}

RobotExecutor::~RobotExecutor() { stop_all(); }

void RobotExecutor::start(activity::Activity activity) {
  if (main_) throw std::logic_error("RobotExecutor::start: an activity is already running");
  cycle_ = 0;
  trace_.clear();
  error_ = nullptr;
  outcome_ = Outcome::stopped;
  main_.emplace(std::move(activity));
  main_->begin(*this);
  adopted_.begin_pending(*this);
  if (main_->finished()) finish_main();
}

bool RobotExecutor::running() const { return main_.has_value(); }

bool RobotExecutor::step() {
  if (!main_) return false;
  if (stepping_) throw std::logic_error("RobotExecutor::step is not reentrant");
  stepping_ = true;
  ++cycle_;
  step_behaviors();
  complete_ended();
  adopted_.begin_pending(*this);
  adopted_.reap(error_);
  stepping_ = false;
  if (main_ && !main_->finished() && active_.empty()) {
    // Nothing can ever resume it: only start, sense and fail may be awaited in an activity.
    if (!error_)
      error_ = std::make_exception_ptr(std::logic_error(
          "the activity waits for something the executor does not know (only start, sense and fail "
          "may be awaited in an activity)"));
    stop_all();
    return false;
  }
  if (main_ && main_->finished()) finish_main();
  return main_.has_value();
}

activity::Standing RobotExecutor::standing(const Active& active) const noexcept {
  return active.completion ? active.completion->standing() : activity::Standing::active;
}

// True while the request is held: its behavior stopped, its deadline moving on.
bool RobotExecutor::hold(Active& active) {
  if (standing(active) != activity::Standing::held) {
    if (active.held && !active.ended) {
      active.held = false;
      try {
        active.behavior = catalogue_.make(active.request);
      } catch (...) {
        active.ended = true;
        active.result.outcome = Outcome::failed;
        active.result.error = std::current_exception();
      }
    }
    return false;
  }
  if (active.behavior && !active.ended) {
    active.behavior->stop();
    active.behavior.reset();
    active.held = true;
  }
  if (active.deadline) ++*active.deadline;
  return true;
}

void RobotExecutor::step_behaviors() {
  // Behaviors never call back into the executor: the vector is stable here.
  for (auto& active : active_) {
    if (active.ended || hold(active) || active.watch) continue;
    try {
      Tick tick = active.behavior->step();
      if (tick.progress != Progress::running) {
        active.ended = true;
        active.result.outcome = tick.progress == Progress::succeeded ? Outcome::succeeded : Outcome::failed;
        active.result.sensed = tick.sensed;
        active.why = std::move(tick.why);
        continue;
      }
    } catch (...) {
      active.ended = true;
      active.result.outcome = Outcome::failed;
      active.result.error = std::current_exception();
      active.behavior->stop();
      continue;
    }
    if (active.deadline && cycle_ >= *active.deadline) {
      active.ended = true;
      active.result.outcome = Outcome::timed_out;
      active.why = "timeout";
      active.behavior->stop();
    }
  }
}

// Whether the completion pass finishes `active` now.
bool RobotExecutor::ready(Active& active) {
  switch (standing(active)) {
    case activity::Standing::held: return false;
    case activity::Standing::dropped:
      if (active.behavior && !active.ended) active.behavior->stop();
      active.behavior.reset();
      active.result = {};
      active.result.outcome = Outcome::interrupted;
      active.why = "interrupted";
      return true;
    case activity::Standing::active: break;
  }
  if (!active.watch || active.ended) return active.ended;
  if (active.since >= cycle_) return false;  // tested from the cycle after it was submitted
  if (active.watch->condition()) {
    active.result.outcome = Outcome::succeeded;
    return true;
  }
  if (active.deadline && cycle_ >= *active.deadline) {
    active.result.outcome = Outcome::timed_out;
    return true;
  }
  return false;
}

void RobotExecutor::close_entry(Active& active, Outcome outcome) {
  if (active.trace_index == no_trace) return;
  auto& entry = trace_[active.trace_index];
  entry.outcome = outcome;
  entry.sensed = active.result.sensed;
  entry.ended = cycle_;
  if (hooks_.ended) hooks_.ended(entry, active.why);
}

void RobotExecutor::complete_ended() {
  // Finishing one request resumes its activity, which may submit or cancel
  // others (or be destroyed with its children): look again each time.
  for (;;) {
    auto found = std::find_if(active_.begin(), active_.end(), [this](Active& a) { return ready(a); });
    if (found == active_.end()) return;
    Active done = std::move(*found);
    active_.erase(found);
    close_entry(done, done.result.outcome);
    if (done.completion) {
      done.completion->finish(std::move(done.result));
    } else if (done.result.error && !error_) {
      error_ = done.result.error;  // a noblock behavior nobody waits for could not run
    }
  }
}

void RobotExecutor::finish_main() {
  outcome_ = main_->outcome();
  if (auto error = main_->error()) error_ = error;
  const auto outcome = outcome_;
  const auto error = error_;
  stop_all();
  outcome_ = outcome;
  error_ = error;
}

void RobotExecutor::stop_all() noexcept {
  // Destroying the frames cancels what they wait for (cancel() below).
  main_.reset();
  adopted_.clear();
  for (auto& left : active_) {  // noblock behaviors nobody waits for
    if (left.behavior) left.behavior->stop();
    try {
      close_entry(left, Outcome::stopped);
    } catch (...) {
    }
  }
  active_.clear();
  outcome_ = Outcome::stopped;
}

activity::RequestId RobotExecutor::submit(activity::BehaviorRequest request, activity::Completion* completion) {
  Active active;
  active.id = next_id_++;
  active.completion = completion;
  active.since = cycle_;
  active.request = request;
  try {
    active.behavior = catalogue_.make(request);
    if (!active.behavior) throw std::logic_error("the behavior catalogue made nothing for " + describe(request.behavior));
  } catch (...) {
    // Completed from the next cycle, never from inside submit().
    active.ended = true;
    active.result.outcome = Outcome::failed;
    active.result.error = std::current_exception();
  }
  if (request.timeout) active.deadline = cycle_ + cycles_for(*request.timeout);

  active.trace_index = trace_.size();
  trace_.push_back(activity::TraceEntry::started_at(std::move(request), cycle_));
  if (hooks_.started) hooks_.started(trace_.back());
  active_.push_back(std::move(active));
  return active_.back().id;
}

void RobotExecutor::cancel(activity::RequestId id) noexcept {
  auto found = std::find_if(active_.begin(), active_.end(), [id](const Active& a) { return a.id == id; });
  if (found == active_.end()) return;
  if (found->behavior) found->behavior->stop();
  try {
    close_entry(*found, Outcome::stopped);
  } catch (...) {
  }
  active_.erase(found);
}

void RobotExecutor::adopt(activity::Activity activity) { adopted_.adopt(std::move(activity)); }

activity::RequestId RobotExecutor::watch(activity::Watch watch, activity::Completion* completion) {
  if (!completion || !watch.condition) throw std::logic_error("a watch needs a condition and a completion");
  Active active;
  active.id = next_id_++;
  active.completion = completion;
  active.since = cycle_;
  if (watch.timeout) active.deadline = cycle_ + cycles_for(*watch.timeout);
  active.watch = std::move(watch);
  active_.push_back(std::move(active));
  return active_.back().id;
}

activity::RunResult RobotExecutor::run(activity::Activity activity, std::uint64_t max_cycles) {
  start(std::move(activity));
  while (running() && cycle_ < max_cycles) step();
  if (running()) stop_all();
  activity::RunResult result;
  result.outcome = outcome_;
  result.trace = trace_;
  result.cycles = cycle_;
  for (const auto& entry : result.trace) result.cost += entry.cost;
  if (error_) std::rethrow_exception(error_);
  return result;
}

}  // namespace tino::executor
