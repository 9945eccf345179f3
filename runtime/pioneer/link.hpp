#pragma once
// The client link to a Pioneer (or MobileSim, or tino-sim): the connection
// state machine of docs/pioneer-protocol.md, typed commands, and the latest
// decoded robot state. All I/O runs on the link's own thread; every public
// call returns at once (except connect_and_wait, wait_for_sip and close), so
// the runtime's 100 ms control cycle never blocks on it. Inside: transport.hpp
// (the bytes), session.hpp (the state machine), keepalive.hpp (the motion
// intent re-sent), published_state.hpp (what other threads read). The link
// installs no signal handler: Ctrl-C is the program's (program/interrupts.hpp),
// which then calls close().

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "pioneer/packet.hpp"
#include "pioneer/rate_limited_log.hpp"
#include "pioneer/robot_params.hpp"
#include "pioneer/robot_state.hpp"
#include "pioneer/sip.hpp"

namespace tino::pioneer {

enum class LinkStatus { idle, connecting, connected, lost, failed, closed };
std::string_view to_string(LinkStatus status);

struct LinkOptions {
  std::string uri = "tcp:127.0.0.1:8101";       // or serial:/dev/ttyS0[@baud]
  std::chrono::milliseconds sync_timeout{1000};  // retry SYNC0 after this
  int sync_attempts = 5;
  std::chrono::milliseconds lost_timeout{1000};  // no SIP for this long: lost
  std::chrono::milliseconds keepalive{250};      // the robot needs one every 500 ms
  std::chrono::milliseconds config_timeout{1000};
  std::chrono::milliseconds connect_timeout{5000};  // TCP connect, and OPEN to the first SIP
  bool sonar = true;
  double max_jump_mm = 600;                      // plausibility filter on the pose
  LogSink log;                                   // default: stderr
  std::chrono::milliseconds log_interval{1000};  // per kind of fault
};

struct LinkCounters {
  FaultCounters framing;            // checksum, truncation, garbage, unknown ids
  std::uint64_t sips = 0, refused_sips = 0;
  std::uint64_t sync_retries = 0, reconnects = 0, packets_sent = 0;
  bool config_received = false;
};

class Link {
 public:
  explicit Link(LinkOptions options);
  ~Link();  // close()
  Link(const Link&) = delete;
  Link& operator=(const Link&) = delete;

  void start();                     // begin connecting
  // start(), then wait until connected, failed or the timeout; the status.
  LinkStatus connect_and_wait(std::chrono::milliseconds timeout);
  void reconnect();                 // after a loss or failure
  void close();                     // ENABLE 0, CLOSE, then stop the thread

  LinkStatus status() const;
  bool lost() const { return status() == LinkStatus::lost; }
  std::string last_error() const;
  std::optional<RobotIdentity> identity() const;
  std::optional<RobotParams> params() const;
  RobotState state() const;         // a snapshot, safe from any thread
  LinkCounters counters() const;
  // Blocks until a SIP newer than the `after`-th arrived (true), the link is
  // no longer connected or the timeout passed (false): a control loop's
  // clock, which the robot sets (a SIP every 100 ms of robot time).
  bool wait_for_sip(std::uint64_t after, std::chrono::milliseconds timeout) const;

  // Called on the link's thread: keep them short.
  void on_lost(std::function<void(std::string_view reason)> callback);
  void on_sip(std::function<void(const RobotState&)> callback);

  // Motion. Velocities and headings are re-sent at every keepalive, so a
  // command lost on a noisy line is repeated (as ARIA does).
  void set_velocity(double mm_s);
  void set_rot_velocity(double rad_s);
  void set_heading(double rad);     // absolute, in the odometry frame
  void set_wheel_velocities(double left_mm_s, double right_mm_s);  // VEL2
  void stop();
  void set_sonar(bool on);
  void reset_odometry();            // SETO
  void send(Packet packet);         // any other command

 private:
  struct Impl;
  template <class F>
  void post(F f);  // run f(Impl&) on the link's thread
  std::unique_ptr<Impl> impl_;
};

}  // namespace tino::pioneer
