#pragma once
// The connection's state machine (docs/pioneer-protocol.md): SYNC0-2 with
// retries, the identity, HOSTBAUD, OPEN and the set-up commands, running on
// SIPs, loss, and the goodbye. It drives the transport, keeps the motion
// intent alive, interprets SIPs into the robot state and publishes what the
// program may read. Runs on the link's thread only (link.cpp owns it).

#include <chrono>
#include <optional>
#include <string>

#include "pioneer/endpoint.hpp"
#include "pioneer/keepalive.hpp"
#include "pioneer/link.hpp"
#include "pioneer/published_state.hpp"
#include "pioneer/transport.hpp"

namespace tino::pioneer {

class Session {
 public:
  using Clock = std::chrono::steady_clock;

  Session(boost::asio::io_context& io, const LinkOptions& options, RateLimitedLog& log, PublishedState& published);
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  void connect();                    // from the transport up, forgetting any earlier robot
  void tick(Clock::time_point now);  // timeouts, loss and the keepalive; every few ms

  // The program's commands: sent at once while running, kept in the intent.
  void set_velocity(double mm_s);
  void set_rot_velocity(double rad_s);
  void set_heading(double rad);
  void set_wheel_velocities(double left_mm_s, double right_mm_s);
  void stop();
  void set_sonar(bool on);
  void reset_odometry();
  void send(const Packet& packet);

  // STOP, ENABLE 0 and CLOSE if the robot is open; no more commands after it.
  void say_goodbye();
  bool goodbye_sent() const { return transport_.idle(); }
  void finish();  // lets go of the transport

 private:
  enum class Phase { idle, opening, sync0, sync1, sync2, sync_wait, baud_wait, opened, running, lost, closing, closed, failed };

  void write(const Packet& packet);
  void send_sync0();
  void restart_sync(std::chrono::milliseconds after, std::string_view why);
  void handle(const Packet& packet);
  void handle_sync(const Packet& packet);
  void open_robot();
  void handle_sip(const Packet& packet);
  void transport_failed(std::string why);
  void fail(std::string why);
  void declare_lost(std::string why);
  void send_intent(Clock::time_point now);
  bool running() const { return phase_ == Phase::running; }

  LinkOptions options_;
  RateLimitedLog& log_;
  PublishedState& published_;
  Transport transport_;
  Keepalive keepalive_;
  Phase phase_ = Phase::idle;
  std::optional<Endpoint> endpoint_;
  std::optional<SipInterpreter> interpreter_;
  RobotState state_;
  int sync_attempt_ = 0;
  Clock::time_point deadline_{}, last_sip_{}, opened_at_{};
  bool lost_reported_ = false, config_noted_ = false;
};

}  // namespace tino::pioneer
