#pragma once
// What activities know of each other (thesis, section 3.2.4: "an activity can
// send and receive signals and ask for the internal state of another one").
// An activity is on its executor's board when it was given a name
// (`PATROL(3).named("patrol")`): others ask its state, send it signals,
// suspend, resume or interrupt it by that name. The board outlives every
// activity on it and remembers how each one ended, so a state is never a
// dangling question: a finished activity keeps its final state until an
// activity of the same name is started again.

#include <map>
#include <string>
#include <string_view>

#include "activity/activity.hpp"

namespace tino::activity {

enum class ActivityState {
  unknown,      // no activity of that name has been started on this executor
  running,
  suspended,    // suspend(name), until resume(name)
  succeeded,
  failed,       // failed, or ended by an exception
  interrupted,  // interrupt(name), or inside an activity that was interrupted
  stopped,      // destroyed before it ended (the executor stopped, its parent was destroyed)
};

std::string_view to_string(ActivityState state);

class Board {
 public:
  Board() = default;
  Board(const Board&) = delete;
  Board& operator=(const Board&) = delete;

  ActivityState state(std::string_view name) const;

  // Queues `signal` for the running activity `to` (wait_signal takes it).
  // False when no activity of that name is running or suspended.
  bool send(std::string_view to, std::string_view signal);

  // Whether `signal` was sent to the running activity `name` and not taken yet:
  // for a waitfor over several signals and other activities' states.
  bool has_signal(std::string_view name, std::string_view signal) const;

  // The running or suspended activity of that name, or null.
  Activity::promise_type* find(std::string_view name) const;

  // For the activity library. enter() throws std::logic_error when an
  // activity of the same name is still running; leave() records the final
  // state of a frame being destroyed.
  void enter(Activity::promise_type& activity);
  void leave(const Activity::promise_type& activity) noexcept;

 private:
  struct Entry {
    Activity::promise_type* live = nullptr;
    ActivityState last = ActivityState::unknown;
  };
  std::map<std::string, Entry, std::less<>> entries_;
};

}  // namespace tino::activity
