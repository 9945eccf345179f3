#pragma once
// The byte pipe to the robot: opens a serial port (9600 8N1, stale input
// flushed) or a TCP connection (with a deadline), frames packets out and
// decodes packets in. It knows nothing of the protocol's phases: the session
// (session.hpp) drives it. Every call and every handler runs on the
// io_context's thread; a handler of a transport that was closed or reopened
// meanwhile is never called.

#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "pioneer/byte_stream.hpp"
#include "pioneer/endpoint.hpp"
#include "pioneer/packet.hpp"
#include "pioneer/rate_limited_log.hpp"

namespace tino::pioneer {

class Transport {
 public:
  using Clock = std::chrono::steady_clock;
  struct Handlers {
    std::function<void()> opened;                          // the bytes can flow
    std::function<void(const Packet&)> packet;             // may close or reopen the transport
    std::function<void(const FaultCounters&)> framing;     // after each read: the decoder's counts
    std::function<void(std::string why)> failed;           // opening, reading or writing failed; now closed
  };

  Transport(boost::asio::io_context& io, RateLimitedLog& log, Handlers handlers);
  Transport(const Transport&) = delete;
  Transport& operator=(const Transport&) = delete;

  // Closes any earlier connection first. Failures come through `failed`,
  // possibly before open returns.
  void open(const Endpoint& endpoint, std::chrono::milliseconds connect_timeout);
  void close();
  // A TCP connection not made by its deadline fails (called on every tick).
  void check_deadline(Clock::time_point now);

  bool is_open() const { return writer_ != nullptr; }
  bool connecting() const { return connecting_socket_ != nullptr; }
  void write(const Packet& packet);  // ignored while closed
  bool idle() const { return !writer_ || writer_->idle(); }  // nothing waits to be written
  void set_baud_rate(unsigned baud);

 private:
  void open_serial(const SerialEndpoint& serial);
  void open_tcp(const TcpEndpoint& tcp, std::chrono::milliseconds connect_timeout);
  void attach(std::shared_ptr<ByteStream> stream);
  void read(unsigned generation);
  void fail(std::string why);

  boost::asio::io_context& io_;
  Handlers handlers_;
  std::string uri_;
  std::shared_ptr<ByteStream> stream_;
  std::shared_ptr<WriteQueue> writer_;
  std::shared_ptr<boost::asio::ip::tcp::socket> connecting_socket_;
  Clock::time_point connect_deadline_{};
  unsigned generation_ = 0;  // handlers of an older connection are ignored
  PacketDecoder decoder_;
  std::array<std::uint8_t, 512> buffer_{};
};

}  // namespace tino::pioneer
