#pragma once
// What the robot should be doing, and the packets that say it. A command lost
// on a noisy line would be lost for good, and a Pioneer stops when it hears
// nothing for its watchdog's time: so the session sends each change at once
// and the whole intent again every period (VEL + RVEL or HEAD, or VEL2, or
// STOP; a PULSE when there is none), as ARIA does. Free of I/O.

#include <chrono>
#include <optional>
#include <vector>

#include "pioneer/packet.hpp"

namespace tino::pioneer {

class Keepalive {
 public:
  using Clock = std::chrono::steady_clock;

  explicit Keepalive(std::chrono::milliseconds period) : period_(period) {}

  // A change of intent; each returns the packet that says the change.
  Packet velocity(double mm_s);
  Packet rot_velocity(double rad_s);
  Packet heading(double rad);                   // absolute, in the odometry frame
  void wheels(double left_mm_s, double right_mm_s);  // VEL2: see intent()
  Packet stop();
  void forget() { motion_ = {}; }               // a new connection: no intent yet

  // The whole intent; `vel2_divisor` is the subclass's (VEL2's units).
  std::vector<Packet> intent(int vel2_divisor) const;
  bool due(Clock::time_point now) const { return now - last_sent_ >= period_; }
  void sent(Clock::time_point now) { last_sent_ = now; }

 private:
  struct Motion {
    enum class Mode { none, drive, wheels, stopped } mode = Mode::none;
    std::optional<double> vel, rot_vel, heading;
    double left = 0, right = 0;
  };
  void drive();  // switch to VEL/RVEL/HEAD, forgetting wheels or a stop
  std::chrono::milliseconds period_;
  Motion motion_;
  Clock::time_point last_sent_{};
};

}  // namespace tino::pioneer
