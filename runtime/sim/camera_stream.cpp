#include "sim/camera_stream.hpp"

#include <deque>
#include <list>
#include <thread>

#include <boost/asio.hpp>
#include <fmt/format.h>

#include "sim/tcp_listener.hpp"
#include "stereo/frame_stream.hpp"

namespace tino::sim {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;

using Message = std::shared_ptr<const std::vector<std::uint8_t>>;

struct CameraStream::Impl {
  Impl(StereoHeadGeometry head, CameraStreamOptions opts, CameraStream& owner)
      : camera(std::move(head)),
        options(std::move(opts)),
        log(options.log ? options.log : pioneer::stderr_log_sink("tino-sim camera"), std::chrono::milliseconds(2000)),
        owner(owner) {}

  struct Client {
    tcp::socket socket;
    std::string name;
    std::deque<Message> queue;
    bool writing = false;
  };

  StereoCamera camera;  // used on the simulation's thread only
  CameraStreamOptions options;
  pioneer::RateLimitedLog log;
  CameraStream& owner;
  asio::io_context io;
  std::optional<tcp::acceptor> acceptor;
  std::list<Client> clients;  // stable addresses for the handlers
  std::thread thread;
  std::uint32_t sequence = 0;

  void accept() {
    acceptor->async_accept([this](const boost::system::error_code& ec, tcp::socket socket) {
      if (ec) {
        if (ec != asio::error::operation_aborted) log.always(fmt::format("camera accept failed: {}", ec.message()));
        return;
      }
      boost::system::error_code ignored;
      socket.set_option(tcp::no_delay(true), ignored);
      const auto peer = socket.remote_endpoint(ignored);
      clients.push_back({std::move(socket), fmt::format("tcp {}:{}", peer.address().to_string(), peer.port()), {}, false});
      owner.clients_ = clients.size();
      log.always(fmt::format("camera client connected: {}", clients.back().name));
      watch_for_close(std::prev(clients.end()));
      accept();
    });
  }

  // A client never sends; a read completes only when it leaves.
  void watch_for_close(std::list<Client>::iterator it) {
    auto byte = std::make_shared<std::uint8_t>();
    it->socket.async_read_some(asio::buffer(byte.get(), 1), [this, it, byte](const boost::system::error_code& ec, std::size_t) {
      if (ec == asio::error::operation_aborted) return;
      if (!ec) return watch_for_close(it);  // ignored input
      drop(it, "left");
    });
  }

  void drop(std::list<Client>::iterator it, const std::string& why) {
    if (!it->socket.is_open()) return;  // dropped already
    log.always(fmt::format("camera client {} {}", it->name, why));
    boost::system::error_code ignored;
    it->socket.close(ignored);
    // Handlers still queued on this client see operation_aborted and return;
    // erase once none can run: post the erase behind them.
    asio::post(io, [this, it] {
      clients.erase(it);
      owner.clients_ = clients.size();
    });
  }

  void send(const Message& message) {
    for (auto it = clients.begin(); it != clients.end(); ++it) {
      if (!it->socket.is_open()) continue;
      if (it->queue.size() >= options.max_queued_frames) {
        ++owner.dropped_;
        log.log("slow", fmt::format("camera client {} reads too slowly: frames dropped", it->name));
        continue;
      }
      it->queue.push_back(message);
      if (!it->writing) write(it);
    }
  }

  void write(std::list<Client>::iterator it) {
    it->writing = true;
    const Message message = it->queue.front();
    asio::async_write(it->socket, asio::buffer(*message), [this, it, message](const boost::system::error_code& ec, std::size_t) {
      if (ec == asio::error::operation_aborted) return;
      if (ec) return drop(it, fmt::format("lost: {}", ec.message()));
      it->queue.pop_front();
      it->writing = false;
      if (!it->queue.empty()) write(it);
    });
  }
};

CameraStream::CameraStream(StereoHeadGeometry head, CameraStreamOptions options)
    : impl_(std::make_unique<Impl>(std::move(head), std::move(options), *this)) {}

CameraStream::~CameraStream() { stop(); }

void CameraStream::start() {
  auto& i = *impl_;
  i.acceptor.emplace(listen_tcp(i.io, i.options.host, i.options.port, "camera: "));
  port_ = i.acceptor->local_endpoint().port();
  i.accept();
  i.thread = std::thread([&i] {
    auto work = asio::make_work_guard(i.io);
    i.io.run();
  });
}

void CameraStream::stop() {
  auto& i = *impl_;
  if (!i.thread.joinable()) return;
  asio::post(i.io, [&i] {
    boost::system::error_code ignored;
    if (i.acceptor) i.acceptor->close(ignored);
    for (auto& c : i.clients) c.socket.close(ignored);
    i.io.stop();
  });
  i.thread.join();
}

void CameraStream::on_cycle(const Simulation& simulation) {
  auto& i = *impl_;
  if (clients_ == 0 || paused_ || !i.thread.joinable()) return;
  const stereo::StereoFrame frame = i.camera.render(simulation.world(), simulation.truth().pose, simulation.time_s());
  ++rendered_;
  auto message = std::make_shared<const std::vector<std::uint8_t>>(stereo::encode_frame(frame, i.sequence++));
  asio::post(i.io, [&i, message] { i.send(message); });
}

}  // namespace tino::sim
