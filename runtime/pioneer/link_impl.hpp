#pragma once
// The link's machinery: the connection state machine, the transport and the
// decoded state, all run on the link's own Asio thread. Private to link.cpp.

#include <termios.h>

#include <array>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <future>
#include <mutex>
#include <numbers>
#include <optional>
#include <thread>

#include <fmt/format.h>

#include "pioneer/byte_stream.hpp"
#include "pioneer/command.hpp"
#include "pioneer/endpoint.hpp"
#include "pioneer/link.hpp"

namespace tino::pioneer {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

// Radians to the whole degrees the wire carries.
inline int wire_degrees(double rad) { return static_cast<int>(std::lround(rad * 180 / std::numbers::pi)); }

struct Link::Impl {
  // What the robot should be doing, re-sent at every keepalive.
  struct Motion {
    enum class Mode { none, drive, wheels, stopped } mode = Mode::none;
    std::optional<double> vel, rot_vel, heading;
    double left = 0, right = 0;
  };
  enum class Phase { idle, opening, sync0, sync1, sync2, sync_wait, baud_wait, opened, running, lost, closing, closed, failed };

  explicit Impl(LinkOptions o)
      : options(std::move(o)),
        log(options.log ? options.log : stderr_log_sink("pioneer link"), options.log_interval),
        tick_timer(io),
        close_timer(io),
        signals(io) {}

  LinkOptions options;
  RateLimitedLog log;
  asio::io_context io;
  std::optional<asio::executor_work_guard<asio::io_context::executor_type>> work;
  std::thread thread;
  asio::steady_timer tick_timer, close_timer;
  asio::signal_set signals;

  // Link thread only.
  Phase phase = Phase::idle;
  std::optional<Endpoint> endpoint;
  std::shared_ptr<ByteStream> stream;
  std::shared_ptr<WriteQueue> writer;
  std::shared_ptr<tcp::socket> connecting_socket;
  unsigned generation = 0;  // callbacks of an older transport are ignored
  PacketDecoder decoder;
  std::optional<SipInterpreter> interpreter;
  std::array<std::uint8_t, 512> buffer{};
  int sync_attempt = 0;
  Clock::time_point deadline, last_sip, last_motion_sent, opened_at;
  Motion motion;
  bool lost_reported = false;

  // Shared with other threads.
  mutable std::mutex mutex;
  std::condition_variable changed;
  LinkStatus status = LinkStatus::idle;
  std::string error;
  std::optional<RobotIdentity> identity;
  std::optional<RobotParams> params;
  RobotState state;
  LinkCounters counters;
  bool terminate = false;
  std::function<void(std::string_view)> lost_callback;
  std::function<void(const RobotState&)> sip_callback;

  void set_status(LinkStatus s, std::string why = {}) {
    {
      std::lock_guard lock(mutex);
      status = s;
      if (!why.empty()) error = std::move(why);
    }
    changed.notify_all();
  }

  void start_thread() {
    if (thread.joinable()) return;
    io.restart();
    work.emplace(io.get_executor());
    decoder.set_fault_sink([this](FaultKind kind, std::string_view detail) {
      log.log(to_string(kind), fmt::format("{}: {}", to_string(kind), detail));
    });
    if (options.handle_signals) {
      signals.add(SIGINT);
      signals.add(SIGTERM);
      wait_signal();
    }
    tick();
    thread = std::thread([this] { io.run(); });
  }

  void wait_signal() {
    signals.async_wait([this](const boost::system::error_code& ec, int signal) {
      if (ec) return;
      log.always(fmt::format("signal {}: disabling the motors and closing the connection", signal));
      say_goodbye();
      std::lock_guard lock(mutex);
      terminate = true;
      changed.notify_all();
    });
  }

  void tick() {
    tick_timer.expires_after(std::chrono::milliseconds(10));
    tick_timer.async_wait([this](const boost::system::error_code& ec) {
      if (ec) return;
      on_tick();
      tick();
    });
  }

  // --- transport -------------------------------------------------------

  void write(const Packet& p) {
    if (!writer) return;
    writer->send(frame(p));
    std::lock_guard lock(mutex);
    ++counters.packets_sent;
  }

  void drop_transport() {
    ++generation;
    if (connecting_socket) {
      boost::system::error_code ignored;
      connecting_socket->close(ignored);
      connecting_socket.reset();
    }
    if (stream) stream->close();
    stream.reset();
    writer.reset();
    decoder.reset();
  }

  void begin_connect() {
    drop_transport();
    std::string why;
    endpoint = parse_endpoint(options.uri, why);
    if (!endpoint) return fail(why);
    phase = Phase::opening;
    set_status(LinkStatus::connecting);
    interpreter.reset();
    lost_reported = false;
    motion = {};
    {
      std::lock_guard lock(mutex);
      state = {};
      identity.reset();
      params.reset();
    }
    if (const auto* serial = std::get_if<SerialEndpoint>(&*endpoint)) {
      asio::serial_port port(io);
      boost::system::error_code ec;
      port.open(serial->device, ec);
      if (ec) return fail(fmt::format("cannot open {}: {}", serial->device, ec.message()));
      // A Pioneer always starts at 9600 8N1; HOSTBAUD switches up later.
      port.set_option(asio::serial_port_base::baud_rate(9600), ec);
      if (!ec) port.set_option(asio::serial_port_base::character_size(8), ec);
      if (!ec) port.set_option(asio::serial_port_base::parity(asio::serial_port_base::parity::none), ec);
      if (!ec) port.set_option(asio::serial_port_base::stop_bits(asio::serial_port_base::stop_bits::one), ec);
      if (!ec) port.set_option(asio::serial_port_base::flow_control(asio::serial_port_base::flow_control::none), ec);
      if (ec) return fail(fmt::format("cannot configure {}: {}", serial->device, ec.message()));
      // Whatever waits in the line's buffers belongs to an earlier client (a
      // sync answer it never read would pass for ours).
      ::tcflush(port.native_handle(), TCIOFLUSH);
      attach(std::make_shared<AsioByteStream<asio::serial_port>>(std::move(port)));
      return;
    }
    const auto& t = std::get<TcpEndpoint>(*endpoint);
    tcp::resolver resolver(io);
    boost::system::error_code ec;
    const auto results = resolver.resolve(t.host, std::to_string(t.port), ec);
    if (ec) return fail(fmt::format("cannot resolve {}: {}", t.host, ec.message()));
    connecting_socket = std::make_shared<tcp::socket>(io);
    deadline = Clock::now() + options.connect_timeout;
    const unsigned gen = generation;
    asio::async_connect(*connecting_socket, results,
                        [this, gen, socket = connecting_socket](const boost::system::error_code& ec, const tcp::endpoint&) {
                          if (gen != generation) return;
                          connecting_socket.reset();
                          if (ec) return fail(fmt::format("cannot connect to {}: {}", options.uri, ec.message()));
                          boost::system::error_code ignored;
                          socket->set_option(tcp::no_delay(true), ignored);
                          attach(std::make_shared<AsioByteStream<tcp::socket>>(std::move(*socket)));
                        });
  }

  void attach(std::shared_ptr<ByteStream> s) {
    stream = std::move(s);
    const unsigned gen = generation;
    writer = std::make_shared<WriteQueue>(stream, [this, gen](const boost::system::error_code& ec) {
      if (gen == generation) transport_failed(fmt::format("write failed: {}", ec.message()));
    });
    read(gen);
    sync_attempt = 1;
    send_sync0();
  }

  void read(unsigned gen) {
    stream->async_read_some(asio::buffer(buffer), [this, gen](const boost::system::error_code& ec, std::size_t n) {
      if (gen != generation) return;
      if (ec) return transport_failed(ec == asio::error::eof ? std::string("the robot closed the connection")
                                                             : fmt::format("read failed: {}", ec.message()));
      for (const auto& p : decoder.feed(std::span(buffer.data(), n))) {
        handle(p);
        if (gen != generation) return;  // the packet made us drop this transport
      }
      {
        std::lock_guard lock(mutex);
        const auto unknown = counters.framing.unknown_id, malformed = counters.framing.malformed;
        counters.framing = decoder.counters();
        counters.framing.unknown_id = unknown;
        counters.framing.malformed = malformed;
      }
      read(gen);
    });
  }

  void transport_failed(std::string why) {
    drop_transport();
    if (phase == Phase::running || phase == Phase::lost) return declare_lost(why);
    if (phase == Phase::closing || phase == Phase::closed) return;
    fail(why);
  }

  void fail(std::string why) {
    drop_transport();
    phase = Phase::failed;
    log.always(fmt::format("connection failed: {}", why));
    set_status(LinkStatus::failed, std::move(why));
  }

  // --- connecting -----------------------------------------------------------

  void send_sync0() {
    phase = Phase::sync0;
    deadline = Clock::now() + options.sync_timeout;
    write(make_sync(0));
  }

  void restart_sync(std::chrono::milliseconds after, std::string_view why) {
    if (++sync_attempt > options.sync_attempts)
      return fail(fmt::format("no sync with the robot after {} attempts ({})", options.sync_attempts, why));
    {
      std::lock_guard lock(mutex);
      ++counters.sync_retries;
    }
    log.log("sync", fmt::format("sync restarted: {}", why));
    phase = Phase::sync_wait;
    deadline = Clock::now() + after;
  }

  void handle_sync(const Packet& p) {
    if (is_standard_sip(p.id)) {
      // The robot is still open from an earlier client: close it and start over.
      if (phase != Phase::sync_wait) {
        write(make_command(Command::close));
        restart_sync(std::chrono::milliseconds(300), "the robot was still connected");
      }
      return;
    }
    if (phase == Phase::sync_wait) return;
    const std::uint8_t expected = phase == Phase::sync0 ? 0 : phase == Phase::sync1 ? 1 : 2;
    if (p.id != expected) return restart_sync(std::chrono::milliseconds(0), fmt::format("answer {} to SYNC{}", p.id, expected));
    if (p.id == 0) {
      phase = Phase::sync1;
      deadline = Clock::now() + options.sync_timeout;
      return write(make_sync(1));
    }
    if (p.id == 1) {
      phase = Phase::sync2;
      deadline = Clock::now() + options.sync_timeout;
      return write(make_sync(2));
    }
    const auto id = decode_identity(p);
    if (!id) return restart_sync(std::chrono::milliseconds(0), "an unreadable SYNC2 answer");
    auto found = find_robot_params(id->subclass);
    if (!found)
      return fail(fmt::format("the robot announces subclass `{}`, which this link has no unit table for", id->subclass));
    interpreter.emplace(*found, options.max_jump_mm);
    {
      std::lock_guard lock(mutex);
      identity = *id;
      params = *found;
    }
    log.always(fmt::format("synced with {} ({} {})", id->name, id->robot_class, id->subclass));
    const auto* serial = std::get_if<SerialEndpoint>(&*endpoint);
    if (serial && serial->baud != 9600) {
      write(make_command(Command::hostbaud, hostbaud_code(serial->baud)));
      phase = Phase::baud_wait;
      deadline = Clock::now() + std::chrono::milliseconds(100);  // HOSTBAUD's 9 bytes take 10 ms at 9600
      return;
    }
    open_robot();
  }

  void open_robot() {
    write(make_command(Command::open));
    // ARIA's order; CONFIG and BATTERYINFO answers are welcome but not needed.
    write(make_command(Command::config));
    write(make_command(Command::batteryinfo));
    write(make_command(Command::setv, static_cast<int>(interpreter->params().max_vel_mm_s)));
    write(make_command(Command::setrv, static_cast<int>(interpreter->params().max_rot_vel_deg_s)));
    write(make_command(Command::enable, 1));
    write(make_command(Command::sonar, options.sonar ? 1 : 0));
    phase = Phase::opened;
    opened_at = last_sip = last_motion_sent = Clock::now();
  }

  // --- running ---------------------------------------------------------------

  void handle(const Packet& p) {
    switch (phase) {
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
    if (p.id == kConfigReply) {
      std::lock_guard lock(mutex);
      counters.config_received = true;
      return;
    }
    if (p.id == kControllerReset) return declare_lost("the robot's controller was reset (packet 0xFF)");
    std::lock_guard lock(mutex);
    ++counters.framing.unknown_id;
    log.log("unknown id", fmt::format("ignoring packet id 0x{:02X} ({} bytes)", p.id, p.payload.size()));
  }

  void handle_sip(const Packet& p) {
    auto decoded = decode_sip(p);
    std::string why;
    if (!decoded.sip) why = decoded.error;
    std::unique_lock lock(mutex);
    if (decoded.sip && interpreter->apply(*decoded.sip, state, why)) {
      ++counters.sips;
      last_sip = Clock::now();
      const RobotState snapshot = sip_callback ? state : RobotState{};
      auto callback = sip_callback;
      lock.unlock();
      if (phase == Phase::opened) {
        phase = Phase::running;
        log.always("connected: receiving SIPs");
        set_status(LinkStatus::connected);
        send_motion();
      }
      if (callback) callback(snapshot);
      return;
    }
    ++counters.refused_sips;
    ++counters.framing.malformed;
    lock.unlock();
    log.log("sip", fmt::format("SIP refused: {}", why));
  }

  void declare_lost(std::string why) {
    if (phase == Phase::lost && lost_reported) return;
    phase = Phase::lost;
    lost_reported = true;
    // Whatever happens next, the last thing the robot heard from us is a stop.
    motion = {};
    motion.mode = Motion::Mode::stopped;
    write(make_command(Command::stop));
    log.always(fmt::format("link lost: {}", why));
    set_status(LinkStatus::lost, why);
    std::function<void(std::string_view)> callback;
    {
      std::lock_guard lock(mutex);
      callback = lost_callback;
    }
    if (callback) callback(why);
  }

  void send_motion() {
    if (phase != Phase::running && phase != Phase::lost) return;
    last_motion_sent = Clock::now();
    switch (motion.mode) {
      case Motion::Mode::none: return write(make_command(Command::pulse));
      case Motion::Mode::stopped: return write(make_command(Command::stop));
      case Motion::Mode::wheels: {
        const int div = interpreter->params().vel2_divisor;
        return write(make_vel2(static_cast<int>(std::lround(motion.left / div)), static_cast<int>(std::lround(motion.right / div))));
      }
      case Motion::Mode::drive:
        if (motion.vel) write(make_command(Command::vel, static_cast<int>(std::lround(*motion.vel))));
        if (motion.heading) write(make_command(Command::head, wire_degrees(*motion.heading)));
        else if (motion.rot_vel) write(make_command(Command::rvel, wire_degrees(*motion.rot_vel)));
        if (!motion.vel && !motion.heading && !motion.rot_vel) write(make_command(Command::pulse));
        return;
    }
  }

  void on_tick() {
    const auto now = Clock::now();
    switch (phase) {
      case Phase::opening:
        if (connecting_socket && now > deadline) fail(fmt::format("cannot connect to {}: timed out", options.uri));
        return;
      case Phase::sync0:
      case Phase::sync1:
      case Phase::sync2:
        if (now > deadline) {
          restart_sync(std::chrono::milliseconds(0), "no answer");
          if (phase == Phase::sync_wait) send_sync0();
        }
        return;
      case Phase::sync_wait:
        if (now >= deadline) send_sync0();
        return;
      case Phase::baud_wait:
        if (now >= deadline) {
          stream->set_baud_rate(std::get<SerialEndpoint>(*endpoint).baud);
          open_robot();
        }
        return;
      case Phase::opened:
        if (now - opened_at > options.connect_timeout) fail("the robot sent no SIP after OPEN");
        return;
      case Phase::running:
        if (now - last_sip > options.lost_timeout)
          return declare_lost(fmt::format("no SIP for {} ms", options.lost_timeout.count()));
        if (now - opened_at > options.config_timeout && !config_noted_) {
          config_noted_ = true;
          std::lock_guard lock(mutex);
          if (!counters.config_received) log.log("config", "no CONFIG reply (tolerated)");
        }
        [[fallthrough]];
      case Phase::lost:
        if (stream && now - last_motion_sent >= options.keepalive) send_motion();
        return;
      default: return;
    }
  }
  bool config_noted_ = false;

  // Gives the goodbye packets until `until` to leave, then lets go.
  void finish_close(std::promise<void>* done, Clock::time_point until) {
    if (!writer || writer->idle() || Clock::now() > until) {
      drop_transport();
      tick_timer.cancel();
      boost::system::error_code ignored;
      signals.cancel(ignored);
      close_timer.cancel();
      phase = Phase::closed;
      done->set_value();
      return;
    }
    close_timer.expires_after(std::chrono::milliseconds(5));
    close_timer.async_wait([this, done, until](const boost::system::error_code&) { finish_close(done, until); });
  }

  void say_goodbye() {
    if (writer && (phase == Phase::running || phase == Phase::lost || phase == Phase::opened)) {
      write(make_command(Command::stop));
      write(make_command(Command::enable, 0));
      write(make_command(Command::close));
    }
    phase = Phase::closing;
  }
};

}  // namespace tino::pioneer
