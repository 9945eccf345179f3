#include "pioneer/published_state.hpp"

namespace tino::pioneer {

void PublishedState::set_status(LinkStatus status, std::string why) {
  {
    std::lock_guard lock(mutex_);
    status_ = status;
    if (!why.empty()) error_ = std::move(why);
  }
  changed_.notify_all();
}

LinkStatus PublishedState::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

std::string PublishedState::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

void PublishedState::forget_robot() {
  std::lock_guard lock(mutex_);
  state_ = {};
  identity_.reset();
  params_.reset();
}

void PublishedState::set_robot(const RobotIdentity& identity, const RobotParams& params) {
  std::lock_guard lock(mutex_);
  identity_ = identity;
  params_ = params;
}

std::optional<RobotIdentity> PublishedState::identity() const {
  std::lock_guard lock(mutex_);
  return identity_;
}

std::optional<RobotParams> PublishedState::params() const {
  std::lock_guard lock(mutex_);
  return params_;
}

void PublishedState::publish_sip(const RobotState& state, std::optional<LinkStatus> status) {
  std::function<void(const RobotState&)> callback;
  {
    std::lock_guard lock(mutex_);
    state_ = state;
    if (status) status_ = *status;
    ++counters_.sips;
    callback = sip_callback_;
  }
  changed_.notify_all();
  if (callback) callback(state);
}

RobotState PublishedState::state() const {
  std::lock_guard lock(mutex_);
  return state_;
}

LinkCounters PublishedState::counters() const {
  std::lock_guard lock(mutex_);
  return counters_;
}

void PublishedState::on_lost(std::function<void(std::string_view)> callback) {
  std::lock_guard lock(mutex_);
  lost_callback_ = std::move(callback);
}

void PublishedState::on_sip(std::function<void(const RobotState&)> callback) {
  std::lock_guard lock(mutex_);
  sip_callback_ = std::move(callback);
}

void PublishedState::report_lost(std::string_view why) {
  std::function<void(std::string_view)> callback;
  {
    std::lock_guard lock(mutex_);
    callback = lost_callback_;
  }
  if (callback) callback(why);
}

LinkStatus PublishedState::wait_for_status(const std::function<bool(LinkStatus)>& done,
                                           std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, timeout, [&] { return done(status_); });
  return status_;
}

bool PublishedState::wait_for_sip(std::uint64_t after, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, timeout, [&] { return state_.sip_count > after || status_ != LinkStatus::connected; });
  return state_.sip_count > after && status_ == LinkStatus::connected;
}

}  // namespace tino::pioneer
