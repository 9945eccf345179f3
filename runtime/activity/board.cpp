#include "activity/board.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace tino::activity {

namespace {

ActivityState state_of(const Activity::promise_type& activity) {
  switch (activity.state) {
    case Activity::State::running: return activity.suspended ? ActivityState::suspended : ActivityState::running;
    case Activity::State::succeeded: return ActivityState::succeeded;
    case Activity::State::failed:
    case Activity::State::error: return ActivityState::failed;
    case Activity::State::interrupted: return ActivityState::interrupted;
  }
  return ActivityState::failed;
}

}  // namespace

std::string_view to_string(ActivityState state) {
  switch (state) {
    case ActivityState::unknown: return "unknown";
    case ActivityState::running: return "running";
    case ActivityState::suspended: return "suspended";
    case ActivityState::succeeded: return "succeeded";
    case ActivityState::failed: return "failed";
    case ActivityState::interrupted: return "interrupted";
    case ActivityState::stopped: return "stopped";
  }
  return "unknown";
}

ActivityState Board::state(std::string_view name) const {
  auto found = entries_.find(name);
  if (found == entries_.end()) return ActivityState::unknown;
  return found->second.live ? state_of(*found->second.live) : found->second.last;
}

Activity::promise_type* Board::find(std::string_view name) const {
  auto found = entries_.find(name);
  if (found == entries_.end() || !found->second.live) return nullptr;
  return found->second.live->state == Activity::State::running ? found->second.live : nullptr;
}

bool Board::send(std::string_view to, std::string_view signal) {
  auto* target = find(to);
  if (!target) return false;
  target->signals.emplace_back(signal);
  return true;
}

bool Board::has_signal(std::string_view name, std::string_view signal) const {
  const auto* target = find(name);
  return target && std::find(target->signals.begin(), target->signals.end(), signal) != target->signals.end();
}

void Board::enter(Activity::promise_type& activity) {
  auto& entry = entries_[activity.name];
  if (entry.live)
    throw std::logic_error(fmt::format("an activity named `{}` is already running on this executor", activity.name));
  entry.live = &activity;
  entry.last = ActivityState::running;
  activity.board = this;
}

void Board::leave(const Activity::promise_type& activity) noexcept {
  auto found = entries_.find(activity.name);
  if (found == entries_.end() || found->second.live != &activity) return;
  const auto final_state = state_of(activity);
  found->second.last = activity.state == Activity::State::running ? ActivityState::stopped : final_state;
  found->second.live = nullptr;
}

}  // namespace tino::activity
