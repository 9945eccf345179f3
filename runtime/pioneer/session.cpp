#include "pioneer/session.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "pioneer/command.hpp"

namespace tino::pioneer {

Session::Session(boost::asio::io_context& io, const LinkOptions& options, RateLimitedLog& log, PublishedState& published)
    : options_(options),
      log_(log),
      published_(published),
      transport_(io, log,
                 {.opened =
                      [this] {
                        sync_attempt_ = 1;
                        send_sync0();
                      },
                  .packet = [this](const Packet& p) { handle(p); },
                  .framing =
                      [this](const FaultCounters& framing) {
                        // The session counts unknown ids and malformed SIPs itself.
                        published_.count([&](LinkCounters& c) {
                          const auto unknown = c.framing.unknown_id, malformed = c.framing.malformed;
                          c.framing = framing;
                          c.framing.unknown_id = unknown;
                          c.framing.malformed = malformed;
                        });
                      },
                  .failed = [this](std::string why) { transport_failed(std::move(why)); }}),
      keepalive_(options.keepalive) {}

void Session::write(const Packet& packet) {
  if (!transport_.is_open()) return;
  transport_.write(packet);
  published_.count([](LinkCounters& c) { ++c.packets_sent; });
}

// --- connecting ---------------------------------------------------------------

void Session::connect() {
  transport_.close();
  std::string why;
  endpoint_ = parse_endpoint(options_.uri, why);
  if (!endpoint_) return fail(why);
  phase_ = Phase::opening;
  published_.set_status(LinkStatus::connecting);
  interpreter_.reset();
  state_ = {};
  lost_reported_ = false;
  keepalive_.forget();
  published_.forget_robot();
  transport_.open(*endpoint_, options_.connect_timeout);
}

void Session::send_sync0() {
  phase_ = Phase::sync0;
  deadline_ = Clock::now() + options_.sync_timeout;
  write(make_sync(0));
}

void Session::restart_sync(std::chrono::milliseconds after, std::string_view why) {
  if (++sync_attempt_ > options_.sync_attempts)
    return fail(fmt::format("no sync with the robot after {} attempts ({})", options_.sync_attempts, why));
  published_.count([](LinkCounters& c) { ++c.sync_retries; });
  log_.log("sync", fmt::format("sync restarted: {}", why));
  // On a noisy line the robot may have finished the sync (its SYNC2 answer
  // was what got lost) and wait for OPEN, where SYNC0 is only a PULSE: a
  // CLOSE sends it back to the start from there, and is ignored while it
  // syncs (at SYNC2 it counts as SYNC2, and the next round's CLOSE undoes
  // that).
  write(make_command(Command::close));
  phase_ = Phase::sync_wait;
  deadline_ = Clock::now() + std::max(after, std::chrono::milliseconds(100));
}

void Session::handle_sync(const Packet& p) {
  if (is_standard_sip(p.id)) {
    // The robot is still open from an earlier client: close it and start over.
    if (phase_ != Phase::sync_wait) restart_sync(std::chrono::milliseconds(300), "the robot was still connected");
    return;
  }
  if (phase_ == Phase::sync_wait) return;
  const std::uint8_t expected = phase_ == Phase::sync0 ? 0 : phase_ == Phase::sync1 ? 1 : 2;
  if (p.id != expected)
    return restart_sync(std::chrono::milliseconds(0), fmt::format("answer {} to SYNC{}", p.id, expected));
  if (p.id == 0) {
    phase_ = Phase::sync1;
    deadline_ = Clock::now() + options_.sync_timeout;
    return write(make_sync(1));
  }
  if (p.id == 1) {
    phase_ = Phase::sync2;
    deadline_ = Clock::now() + options_.sync_timeout;
    return write(make_sync(2));
  }
  const auto id = decode_identity(p);
  if (!id) return restart_sync(std::chrono::milliseconds(0), "an unreadable SYNC2 answer");
  auto found = find_robot_params(id->subclass);
  if (!found)
    return fail(fmt::format("the robot announces subclass `{}`, which this link has no unit table for", id->subclass));
  interpreter_.emplace(*found, options_.max_jump_mm);
  published_.set_robot(*id, *found);
  log_.always(fmt::format("synced with {} ({} {})", id->name, id->robot_class, id->subclass));
  const auto* serial = std::get_if<SerialEndpoint>(&*endpoint_);
  if (serial && serial->baud != 9600) {
    write(make_command(Command::hostbaud, hostbaud_code(serial->baud)));
    phase_ = Phase::baud_wait;
    deadline_ = Clock::now() + std::chrono::milliseconds(100);  // HOSTBAUD's 9 bytes take 10 ms at 9600
    return;
  }
  open_robot();
}

void Session::open_robot() {
  write(make_command(Command::open));
  // ARIA's order; CONFIG and BATTERYINFO answers are welcome but not needed.
  write(make_command(Command::config));
  write(make_command(Command::batteryinfo));
  write(make_command(Command::setv, static_cast<int>(interpreter_->params().max_vel_mm_s)));
  write(make_command(Command::setrv, static_cast<int>(interpreter_->params().max_rot_vel_deg_s)));
  write(make_command(Command::enable, 1));
  write(make_command(Command::sonar, options_.sonar ? 1 : 0));
  phase_ = Phase::opened;
  opened_at_ = last_sip_ = Clock::now();
  keepalive_.sent(opened_at_);
}

// --- running --------------------------------------------------------------------

void Session::handle(const Packet& p) {
  switch (phase_) {
    case Phase::sync0:
    case Phase::sync1:
    case Phase::sync2:
    case Phase::sync_wait: return handle_sync(p);
    case Phase::opened:
    case Phase::running:
    case Phase::lost: break;
    default: return;
  }
  if (is_standard_sip(p.id)) return handle_sip(p);
  if (p.id == kConfigReply) return published_.count([](LinkCounters& c) { c.config_received = true; });
  if (p.id == kControllerReset) return declare_lost("the robot's controller was reset (packet 0xFF)");
  published_.count([](LinkCounters& c) { ++c.framing.unknown_id; });
  log_.log("unknown id", fmt::format("ignoring packet id 0x{:02X} ({} bytes)", p.id, p.payload.size()));
}

void Session::handle_sip(const Packet& p) {
  auto decoded = decode_sip(p);
  std::string why = decoded.sip ? std::string() : decoded.error;
  if (decoded.sip && interpreter_->apply(*decoded.sip, state_, why)) {
    last_sip_ = Clock::now();
    if (phase_ != Phase::opened) return published_.publish_sip(state_);
    phase_ = Phase::running;
    log_.always("connected: receiving SIPs");
    published_.publish_sip(state_, LinkStatus::connected);
    send_intent(last_sip_);
    return;
  }
  published_.count([](LinkCounters& c) {
    ++c.refused_sips;
    ++c.framing.malformed;
  });
  log_.log("sip", fmt::format("SIP refused: {}", why));
}

void Session::transport_failed(std::string why) {
  if (phase_ == Phase::running || phase_ == Phase::lost) return declare_lost(std::move(why));
  if (phase_ == Phase::closing || phase_ == Phase::closed) return;
  fail(std::move(why));
}

void Session::fail(std::string why) {
  transport_.close();
  phase_ = Phase::failed;
  log_.always(fmt::format("connection failed: {}", why));
  published_.set_status(LinkStatus::failed, std::move(why));
}

void Session::declare_lost(std::string why) {
  if (phase_ == Phase::lost && lost_reported_) return;
  phase_ = Phase::lost;
  lost_reported_ = true;
  // Whatever happens next, the last thing the robot heard from us is a stop.
  write(keepalive_.stop());
  log_.always(fmt::format("link lost: {}", why));
  published_.set_status(LinkStatus::lost, why);
  published_.report_lost(why);
}

void Session::send_intent(Clock::time_point now) {
  if (phase_ != Phase::running && phase_ != Phase::lost) return;
  keepalive_.sent(now);
  for (const Packet& p : keepalive_.intent(interpreter_->params().vel2_divisor)) write(p);
}

void Session::tick(Clock::time_point now) {
  switch (phase_) {
    case Phase::opening: return transport_.check_deadline(now);
    case Phase::sync0:
    case Phase::sync1:
    case Phase::sync2:
      if (now > deadline_) restart_sync(std::chrono::milliseconds(0), "no answer");
      return;
    case Phase::sync_wait:
      if (now >= deadline_) send_sync0();
      return;
    case Phase::baud_wait:
      if (now >= deadline_) {
        transport_.set_baud_rate(std::get<SerialEndpoint>(*endpoint_).baud);
        open_robot();
      }
      return;
    case Phase::opened:
      if (now - opened_at_ > options_.connect_timeout) fail("the robot sent no SIP after OPEN");
      return;
    case Phase::running:
      if (now - last_sip_ > options_.lost_timeout)
        return declare_lost(fmt::format("no SIP for {} ms", options_.lost_timeout.count()));
      if (now - opened_at_ > options_.config_timeout && !config_noted_) {
        config_noted_ = true;
        if (!published_.counters().config_received) log_.log("config", "no CONFIG reply (tolerated)");
      }
      [[fallthrough]];
    case Phase::lost:
      if (transport_.is_open() && keepalive_.due(now)) send_intent(now);
      return;
    default: return;
  }
}

// --- the program's commands -------------------------------------------------------

void Session::set_velocity(double mm_s) {
  const Packet p = keepalive_.velocity(mm_s);
  if (running()) write(p);
}

void Session::set_rot_velocity(double rad_s) {
  const Packet p = keepalive_.rot_velocity(rad_s);
  if (running()) write(p);
}

void Session::set_heading(double rad) {
  const Packet p = keepalive_.heading(rad);
  if (running()) write(p);
}

void Session::set_wheel_velocities(double left_mm_s, double right_mm_s) {
  keepalive_.wheels(left_mm_s, right_mm_s);
  if (running()) send_intent(Clock::now());
}

void Session::stop() {
  const Packet p = keepalive_.stop();
  if (running() || phase_ == Phase::lost) write(p);
}

void Session::set_sonar(bool on) {
  options_.sonar = on;
  if (running()) write(make_command(Command::sonar, on ? 1 : 0));
}

void Session::reset_odometry() {
  if (!running()) return;
  write(make_command(Command::seto));
  interpreter_->expect_jump();
}

void Session::send(const Packet& packet) {
  if (running()) write(packet);
}

// --- the goodbye ---------------------------------------------------------------

void Session::say_goodbye() {
  if (transport_.is_open() && (phase_ == Phase::running || phase_ == Phase::lost || phase_ == Phase::opened)) {
    write(make_command(Command::stop));
    write(make_command(Command::enable, 0));
    write(make_command(Command::close));
  }
  phase_ = Phase::closing;
}

void Session::finish() {
  transport_.close();
  phase_ = Phase::closed;
}

}  // namespace tino::pioneer
