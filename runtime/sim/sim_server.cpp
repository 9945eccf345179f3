#include "sim/sim_server.hpp"

#include <fcntl.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <deque>
#include <filesystem>
#include <future>
#include <stdexcept>

#include <fmt/format.h>

#include "geometry/geometry.hpp"
#include "sim/protocol_session.hpp"
#include "sim/tcp_listener.hpp"

namespace tino::sim {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;

struct SimServer::Impl {
  Impl(Simulation sim, ServerOptions opts)
      : simulation(std::move(sim)),
        options(std::move(opts)),
        log(options.log ? options.log : pioneer::stderr_log_sink("tino-sim"), std::chrono::milliseconds(2000)),
        timer(io) {}

  Simulation simulation;
  ServerOptions options;
  pioneer::RateLimitedLog log;
  asio::io_context io;
  std::optional<tcp::acceptor> acceptor;
  asio::steady_timer timer;
  std::chrono::steady_clock::time_point next_cycle;
  std::shared_ptr<ProtocolSession> tcp_session, pty_session;
  int pty_slave_fd = -1;
  std::thread thread;
  std::atomic<bool>* muted = nullptr;
  std::atomic<bool>* exit_requested = nullptr;

  mutable std::mutex mutex;  // guards what other threads read
  SimSnapshot snapshot;
  std::vector<std::uint8_t> commands;
  std::uint64_t faults_of_closed_sessions = 0;

  std::chrono::nanoseconds period() const {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(geometry::kCycle) / options.speed);
  }

  void observe(const std::shared_ptr<ProtocolSession>& session) {
    session->protocol().on_command = [this](const pioneer::DecodedCommand& cmd) {
      if (cmd.id == static_cast<std::uint8_t>(pioneer::Command::sim_exit)) *exit_requested = true;
      std::lock_guard lock(mutex);
      commands.push_back(cmd.id);
      if (commands.size() > 10000) commands.erase(commands.begin(), commands.begin() + 5000);
    };
  }

  static std::uint64_t faults(const std::shared_ptr<ProtocolSession>& s) {
    if (!s) return 0;
    const auto& f = s->protocol().framing();
    const auto& c = s->protocol().counters();
    return f.bad_checksum + f.truncated + f.bad_length + f.garbage_bytes + c.malformed + c.unknown_ids;
  }

  void accept() {
    acceptor->async_accept([this](const boost::system::error_code& ec, tcp::socket socket) {
      if (ec) {
        if (ec != asio::error::operation_aborted) log.always(fmt::format("accept failed: {}", ec.message()));
        return;
      }
      boost::system::error_code ignored;
      socket.set_option(tcp::no_delay(true), ignored);
      const auto peer = socket.remote_endpoint(ignored);
      const std::string name = fmt::format("tcp {}:{}", peer.address().to_string(), peer.port());
      if (!tcp_session) {
        serve(std::move(socket), name);
      } else if (waiting.size() < kMaxWaiting) {
        // One client drives a robot, as on a real one; the next waits its turn.
        log.always(fmt::format("{} waits: the robot is busy with {}", name, tcp_session->peer()));
        waiting.push_back({std::move(socket), name});
      } else {
        log.always(fmt::format("{} refused: the robot is busy with {} and {} more wait", name, tcp_session->peer(),
                               waiting.size()));
        socket.close(ignored);
      }
      accept();
    });
  }

  void serve(tcp::socket socket, std::string name) {
    tcp_session = std::make_shared<ProtocolSession>(
        std::make_shared<pioneer::AsioByteStream<tcp::socket>>(std::move(socket)), simulation, log, std::move(name));
    observe(tcp_session);
    tcp_session->start();
    log.always(fmt::format("client connected: {}", tcp_session->peer()));
  }

  // The driving client left: the next waiting one gets the robot.
  void retire_tcp_session() {
    {
      std::lock_guard lock(mutex);
      faults_of_closed_sessions += faults(tcp_session);
    }
    tcp_session.reset();
    if (waiting.empty()) return;
    auto next = std::move(waiting.front());
    waiting.pop_front();
    serve(std::move(next.socket), std::move(next.name));
  }

  struct Waiting {
    tcp::socket socket;
    std::string name;
  };
  static constexpr std::size_t kMaxWaiting = 4;
  std::deque<Waiting> waiting;

  void open_pty() {
    const int master = posix_openpt(O_RDWR | O_NOCTTY);
    if (master < 0 || grantpt(master) != 0 || unlockpt(master) != 0)
      throw std::runtime_error(fmt::format("cannot create a pseudo-terminal: {}", std::strerror(errno)));
    const char* name = ptsname(master);
    if (!name) throw std::runtime_error("cannot name the pseudo-terminal");
    const std::string slave = name;
    // Holding the slave open ourselves keeps the master readable while no
    // client has it open (otherwise reads fail with EIO), and lets us put
    // the line in raw mode before the first client arrives.
    pty_slave_fd = ::open(slave.c_str(), O_RDWR | O_NOCTTY);
    if (pty_slave_fd < 0) throw std::runtime_error(fmt::format("cannot open {}: {}", slave, std::strerror(errno)));
    termios tio{};
    tcgetattr(pty_slave_fd, &tio);
    cfmakeraw(&tio);
    tcsetattr(pty_slave_fd, TCSANOW, &tio);
    asio::posix::stream_descriptor descriptor(io, master);
    pty_session = std::make_shared<ProtocolSession>(
        std::make_shared<pioneer::AsioByteStream<asio::posix::stream_descriptor>>(std::move(descriptor)), simulation,
        log, "pty " + slave);
    observe(pty_session);
    pty_session->start();
    if (!options.pty_link.empty()) {
      std::error_code ec;
      std::filesystem::remove(options.pty_link, ec);
      std::filesystem::create_symlink(slave, options.pty_link, ec);
      if (ec) throw std::runtime_error(fmt::format("cannot link {} to {}: {}", options.pty_link, slave, ec.message()));
    }
    pty_path_ = slave;
  }
  std::string pty_path_;

  void schedule() {
    next_cycle += period();
    const auto now = std::chrono::steady_clock::now();
    // Behind by more than a few cycles (a loaded machine): skip ahead rather
    // than burst, so SIPs stay evenly spaced.
    if (now - next_cycle > 5 * period()) next_cycle = now;
    timer.expires_at(next_cycle);
    timer.async_wait([this](const boost::system::error_code& ec) {
      if (ec) return;
      cycle();
      schedule();
    });
  }

  void cycle() {
    simulation.advance_cycle();
    if (options.on_cycle) options.on_cycle(simulation);
    const bool any_open = (tcp_session && tcp_session->open()) || (pty_session && pty_session->open());
    std::optional<std::vector<std::uint8_t>> sip;
    if (any_open) sip = pioneer::frame(pioneer::encode_sip(simulation.sip()));
    for (auto* s : {&tcp_session, &pty_session})
      if (*s) (*s)->cycle(sip ? &*sip : nullptr, *muted, options.watchdog);
    if (tcp_session && tcp_session->closed()) retire_tcp_session();
    std::lock_guard lock(mutex);
    snapshot.time_s = simulation.time_s();
    ++snapshot.cycles;
    snapshot.truth = simulation.truth();
    snapshot.odometry = simulation.odometry();
    snapshot.sonar_mm = simulation.last_sonar();
    snapshot.client_open = any_open;
    snapshot.clients_waiting = waiting.size();
    snapshot.lights.clear();
    for (const auto& [room, on] : simulation.world().lights()) snapshot.lights[room] = on;
    snapshot.packages.clear();
    for (const auto& [name, where] : simulation.world().packages())
      snapshot.packages[name] = simulation.world().package_place(name);
  }
};

SimServer::SimServer(Simulation simulation, ServerOptions options)
    : impl_(std::make_unique<Impl>(std::move(simulation), std::move(options))) {
  impl_->muted = &muted_;
  impl_->exit_requested = &exit_requested_;
  if (impl_->options.speed <= 0) throw std::invalid_argument("the speed factor must be positive");
}

SimServer::~SimServer() { stop(); }

void SimServer::start() {
  auto& i = *impl_;
  if (i.options.port >= 0) {
    i.acceptor.emplace(listen_tcp(i.io, i.options.host, i.options.port));
    port_ = i.acceptor->local_endpoint().port();
    i.accept();
  }
  if (i.options.pty) {
    i.open_pty();
    pty_path_ = i.pty_path_;
  }
  i.next_cycle = std::chrono::steady_clock::now();
  i.schedule();
  i.thread = std::thread([&i] { i.io.run(); });
}

void SimServer::stop() {
  auto& i = *impl_;
  if (!i.thread.joinable()) return;
  asio::post(i.io, [&i] {
    i.timer.cancel();
    if (i.acceptor) i.acceptor->close();
    if (i.tcp_session) i.tcp_session->close();
    if (i.pty_session) i.pty_session->close();
    i.waiting.clear();
    i.io.stop();
  });
  i.thread.join();
  if (i.pty_slave_fd >= 0) ::close(i.pty_slave_fd);
  i.pty_slave_fd = -1;
  if (!i.options.pty_link.empty()) {
    std::error_code ec;
    std::filesystem::remove(i.options.pty_link, ec);
  }
}

SimSnapshot SimServer::snapshot() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->snapshot;
}

std::vector<std::uint8_t> SimServer::commands_received() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->commands;
}

std::uint64_t SimServer::malformed_packets() const {
  std::promise<std::uint64_t> result;
  auto& i = *impl_;
  if (!i.thread.joinable()) return i.faults_of_closed_sessions;
  asio::post(i.io, [&] {
    std::lock_guard lock(i.mutex);
    result.set_value(i.faults_of_closed_sessions + Impl::faults(i.tcp_session) + Impl::faults(i.pty_session));
  });
  return result.get_future().get();
}

void SimServer::with_simulation(const std::function<void(Simulation&)>& fn) {
  auto& i = *impl_;
  if (!i.thread.joinable()) {
    fn(i.simulation);
    return;
  }
  std::promise<void> done;
  asio::post(i.io, [&] {
    fn(i.simulation);
    done.set_value();
  });
  done.get_future().get();
}

}  // namespace tino::sim
