#include "activity/scripted_executor.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "geometry/geometry.hpp"

namespace tino::activity {

namespace {

template <class Map>
const typename Map::mapped_type* lookup(const Map& map, const BehaviorRequest& request) {
  if (!request.action.empty())
    if (auto found = map.find(request.action); found != map.end()) return &found->second;
  if (auto found = map.find(request.behavior.name); found != map.end()) return &found->second;
  return nullptr;
}

// A limit is read once per cycle: even one shorter than a cycle lasts one.
std::uint64_t cycles_for(std::chrono::milliseconds limit) {
  return std::max<std::uint64_t>(geometry::duration_to_cycles(limit), 1);
}

}  // namespace

std::string describe(const TraceEntry& entry) {
  std::string text = entry.action.empty() ? describe(entry.behavior)
                                          : fmt::format("{} [{}]", entry.action, describe(entry.behavior));
  if (entry.proposition && entry.outcome == Outcome::succeeded)
    text += fmt::format(" {}={}", *entry.proposition, entry.sensed);
  if (entry.noblock) text += " noblock";
  if (entry.outcome != Outcome::succeeded) text += fmt::format(" ({})", to_string(entry.outcome));
  return text;
}

std::vector<std::string> RunResult::started() const {
  std::vector<std::string> names;
  names.reserve(trace.size());
  for (const auto& entry : trace) names.push_back(entry.action.empty() ? describe(entry.behavior) : entry.action);
  return names;
}

TraceEntry TraceEntry::started_at(BehaviorRequest request, std::uint64_t cycle) {
  TraceEntry entry;
  entry.action = std::move(request.action);
  entry.behavior = std::move(request.behavior);
  entry.proposition = std::move(request.proposition);
  entry.noblock = request.noblock;
  entry.started = cycle;
  entry.cost = request.cost;
  return entry;
}

ScriptedExecutor::ScriptedExecutor(Script script) : script_(std::move(script)) {}

ScriptedExecutor::~ScriptedExecutor() {
  // Their frames cancel their requests with this executor: destroy them while it is whole.
  adopted_.clear();
}

RunResult ScriptedExecutor::run(Activity activity) {
  if (running_) throw std::logic_error("ScriptedExecutor::run is not reentrant");
  running_ = true;
  cycle_ = 0;
  trace_.clear();
  background_error_ = nullptr;

  RunResult result;
  std::exception_ptr error;
  {
    Activity root = std::move(activity);
    root.begin(*this);
    adopted_.begin_pending(*this);
    while (!root.finished() && cycle_ < script_.max_cycles) {
      if (pending_.empty()) {
        adopted_.clear();
        running_ = false;
        throw std::logic_error(
            "the activity waits for something the executor does not know (only start, sense and fail "
            "may be awaited in an activity)");
      }
      ++cycle_;
      advance();
      complete_due();
      adopted_.begin_pending(*this);
      adopted_.reap(background_error_);
    }
    result.outcome = root.outcome();
    error = root.error();
    // Destroying the root and the background activities cancels what they still wait for.
  }
  adopted_.clear();
  for (const auto& left : pending_) {  // noblock behaviors nobody waits for
    if (left.trace_index == no_trace) continue;
    trace_[left.trace_index].outcome = Outcome::stopped;
    trace_[left.trace_index].ended = cycle_;
  }
  pending_.clear();

  result.trace = std::move(trace_);
  trace_.clear();
  result.cycles = cycle_;
  for (const auto& entry : result.trace) result.cost += entry.cost;
  running_ = false;
  if (error) std::rethrow_exception(error);
  if (background_error_) std::rethrow_exception(std::exchange(background_error_, nullptr));
  return result;
}

RequestId ScriptedExecutor::submit(BehaviorRequest request, Completion* completion) {
  Pending pending;
  pending.id = next_id_++;
  pending.completion = completion;

  std::uint64_t duration = script_.default_duration;
  if (auto scripted = lookup(script_.durations, request)) duration = *scripted;
  pending.result.outcome = Outcome::succeeded;
  if (auto scripted = lookup(script_.outcomes, request)) pending.result.outcome = *scripted;
  if (request.timeout) pending.limit = cycles_for(*request.timeout);
  if (request.proposition && pending.result.outcome == Outcome::succeeded) {
    auto value = script_.world.find(*request.proposition);
    if (value == script_.world.end()) {
      pending.result.outcome = Outcome::failed;
      pending.result.error = std::make_exception_ptr(std::out_of_range(fmt::format(
          "the scripted world does not say whether `{}` holds (sensed by {})", *request.proposition,
          request.action.empty() ? describe(request.behavior) : request.action)));
    } else {
      pending.result.sensed = value->second;
    }
  }
  pending.duration = duration;
  pending.since = cycle_;

  pending.trace_index = trace_.size();
  trace_.push_back(TraceEntry::started_at(std::move(request), cycle_));
  pending_.push_back(std::move(pending));
  return pending_.back().id;
}

void ScriptedExecutor::cancel(RequestId id) noexcept {
  auto found = std::find_if(pending_.begin(), pending_.end(), [id](const Pending& p) { return p.id == id; });
  if (found == pending_.end()) return;
  if (found->trace_index != no_trace) {
    trace_[found->trace_index].outcome = Outcome::stopped;
    trace_[found->trace_index].ended = cycle_;
  }
  pending_.erase(found);
}

void ScriptedExecutor::adopt(Activity activity) { adopted_.adopt(std::move(activity)); }

RequestId ScriptedExecutor::watch(Watch watch, Completion* completion) {
  if (!completion || !watch.condition) throw std::logic_error("a watch needs a condition and a completion");
  Pending pending;
  pending.id = next_id_++;
  pending.completion = completion;
  pending.since = cycle_;
  if (watch.timeout) pending.limit = cycles_for(*watch.timeout);
  pending.watch = std::move(watch);
  pending_.push_back(std::move(pending));
  return pending_.back().id;
}

Standing ScriptedExecutor::standing(const Pending& pending) const noexcept {
  return pending.completion ? pending.completion->standing() : Standing::active;
}

void ScriptedExecutor::advance() {
  for (auto& pending : pending_) {
    if (standing(pending) == Standing::held) {
      pending.run = 0;  // held: on the robot the behavior is stopped, and made afresh when resumed
      continue;
    }
    ++pending.run;
    ++pending.ran;
  }
}

bool ScriptedExecutor::ready(Pending& pending) {
  switch (standing(pending)) {
    case Standing::held: return false;
    case Standing::dropped:
      pending.result = {};
      pending.result.outcome = Outcome::interrupted;
      return true;
    case Standing::active: break;
  }
  const bool out_of_time = pending.limit && pending.ran >= *pending.limit;
  if (!pending.watch) {
    if (pending.run >= pending.duration) return true;  // as the script says
    if (!out_of_time) return false;
    pending.result = {};
    pending.result.outcome = Outcome::timed_out;
    return true;
  }
  if (pending.since >= cycle_) return false;  // tested from the cycle after it was submitted
  if (pending.watch->condition()) {
    pending.result.outcome = Outcome::succeeded;
    return true;
  }
  if (out_of_time) {
    pending.result.outcome = Outcome::timed_out;
    return true;
  }
  return false;
}

void ScriptedExecutor::complete_due() {
  // Finishing one request may submit, cancel, suspend or interrupt others: look again each time.
  for (;;) {
    auto due = std::find_if(pending_.begin(), pending_.end(), [this](Pending& p) { return ready(p); });
    if (due == pending_.end()) return;
    Pending done = std::move(*due);
    pending_.erase(due);
    if (done.trace_index != no_trace) {
      auto& entry = trace_[done.trace_index];
      entry.outcome = done.result.outcome;
      entry.sensed = done.result.sensed;
      entry.ended = cycle_;
    }
    if (done.completion) done.completion->finish(std::move(done.result));
  }
}

}  // namespace tino::activity
