#pragma once
// What the link's thread publishes to the program's threads: the status and
// its reason, the robot's identity and unit table, the decoded state, the
// counters, and the callbacks. One mutex guards it all; readers get copies,
// and waiters (connect_and_wait, wait_for_sip) are woken by every change.
// Private to the link's units (link.cpp, session.cpp).

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

#include "pioneer/link.hpp"

namespace tino::pioneer {

class PublishedState {
 public:
  void set_status(LinkStatus status, std::string why = {});
  LinkStatus status() const;
  std::string error() const;

  // A new connection forgets the robot; the sync names it.
  void forget_robot();
  void set_robot(const RobotIdentity& identity, const RobotParams& params);
  std::optional<RobotIdentity> identity() const;
  std::optional<RobotParams> params() const;

  // An accepted SIP's state (and the status it brings, for the first one):
  // stored, its waiters woken, the SIP callback called (on the calling
  // thread, outside the lock).
  void publish_sip(const RobotState& state, std::optional<LinkStatus> status = {});
  RobotState state() const;

  // Runs f(LinkCounters&) under the lock.
  template <class F>
  void count(F f) {
    std::lock_guard lock(mutex_);
    f(counters_);
  }
  LinkCounters counters() const;

  void on_lost(std::function<void(std::string_view)> callback);
  void on_sip(std::function<void(const RobotState&)> callback);
  void report_lost(std::string_view why);  // the lost callback, outside the lock

  // Until the status is one `done` accepts, or the timeout; the status.
  LinkStatus wait_for_status(const std::function<bool(LinkStatus)>& done, std::chrono::milliseconds timeout) const;
  // Until a SIP newer than `after` arrived (true), the link left `connected`
  // or the timeout passed (false).
  bool wait_for_sip(std::uint64_t after, std::chrono::milliseconds timeout) const;

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  LinkStatus status_ = LinkStatus::idle;
  std::string error_;
  std::optional<RobotIdentity> identity_;
  std::optional<RobotParams> params_;
  RobotState state_;
  LinkCounters counters_;
  std::function<void(std::string_view)> lost_callback_;
  std::function<void(const RobotState&)> sip_callback_;
};

}  // namespace tino::pioneer
