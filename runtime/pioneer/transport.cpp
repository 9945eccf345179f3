#include "pioneer/transport.hpp"

#include <termios.h>

#include <fmt/format.h>

namespace tino::pioneer {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;

Transport::Transport(asio::io_context& io, RateLimitedLog& log, Handlers handlers)
    : io_(io), handlers_(std::move(handlers)) {
  decoder_.set_fault_sink([&log](FaultKind kind, std::string_view detail) {
    log.log(to_string(kind), fmt::format("{}: {}", to_string(kind), detail));
  });
}

void Transport::open(const Endpoint& endpoint, std::chrono::milliseconds connect_timeout) {
  close();
  uri_ = to_string(endpoint);
  if (const auto* serial = std::get_if<SerialEndpoint>(&endpoint)) return open_serial(*serial);
  open_tcp(std::get<TcpEndpoint>(endpoint), connect_timeout);
}

void Transport::close() {
  ++generation_;
  if (connecting_socket_) {
    boost::system::error_code ignored;
    connecting_socket_->close(ignored);
    connecting_socket_.reset();
  }
  if (stream_) stream_->close();
  stream_.reset();
  writer_.reset();
  decoder_.reset();
}

void Transport::open_serial(const SerialEndpoint& serial) {
  asio::serial_port port(io_);
  boost::system::error_code ec;
  port.open(serial.device, ec);
  if (ec) return fail(fmt::format("cannot open {}: {}", serial.device, ec.message()));
  // A Pioneer always starts at 9600 8N1; HOSTBAUD switches up later.
  port.set_option(asio::serial_port_base::baud_rate(9600), ec);
  if (!ec) port.set_option(asio::serial_port_base::character_size(8), ec);
  if (!ec) port.set_option(asio::serial_port_base::parity(asio::serial_port_base::parity::none), ec);
  if (!ec) port.set_option(asio::serial_port_base::stop_bits(asio::serial_port_base::stop_bits::one), ec);
  if (!ec) port.set_option(asio::serial_port_base::flow_control(asio::serial_port_base::flow_control::none), ec);
  if (ec) return fail(fmt::format("cannot configure {}: {}", serial.device, ec.message()));
  // Whatever waits in the line's buffers belongs to an earlier client (a
  // sync answer it never read would pass for ours).
  ::tcflush(port.native_handle(), TCIOFLUSH);
  attach(std::make_shared<AsioByteStream<asio::serial_port>>(std::move(port)));
}

void Transport::open_tcp(const TcpEndpoint& endpoint, std::chrono::milliseconds connect_timeout) {
  tcp::resolver resolver(io_);
  boost::system::error_code ec;
  const auto results = resolver.resolve(endpoint.host, std::to_string(endpoint.port), ec);
  if (ec) return fail(fmt::format("cannot resolve {}: {}", endpoint.host, ec.message()));
  connecting_socket_ = std::make_shared<tcp::socket>(io_);
  connect_deadline_ = Clock::now() + connect_timeout;
  const unsigned generation = generation_;
  asio::async_connect(*connecting_socket_, results,
                      [this, generation, socket = connecting_socket_](const boost::system::error_code& ec,
                                                                       const tcp::endpoint&) {
                        if (generation != generation_) return;
                        connecting_socket_.reset();
                        if (ec) return fail(fmt::format("cannot connect to {}: {}", uri_, ec.message()));
                        boost::system::error_code ignored;
                        socket->set_option(tcp::no_delay(true), ignored);
                        attach(std::make_shared<AsioByteStream<tcp::socket>>(std::move(*socket)));
                      });
}

void Transport::check_deadline(Clock::time_point now) {
  if (connecting_socket_ && now > connect_deadline_) fail(fmt::format("cannot connect to {}: timed out", uri_));
}

void Transport::attach(std::shared_ptr<ByteStream> stream) {
  stream_ = std::move(stream);
  const unsigned generation = generation_;
  writer_ = std::make_shared<WriteQueue>(stream_, [this, generation](const boost::system::error_code& ec) {
    if (generation == generation_) fail(fmt::format("write failed: {}", ec.message()));
  });
  read(generation);
  if (handlers_.opened) handlers_.opened();
}

void Transport::read(unsigned generation) {
  stream_->async_read_some(asio::buffer(buffer_), [this, generation](const boost::system::error_code& ec, std::size_t n) {
    if (generation != generation_) return;
    if (ec)
      return fail(ec == asio::error::eof ? std::string("the robot closed the connection")
                                         : fmt::format("read failed: {}", ec.message()));
    for (const auto& packet : decoder_.feed(std::span(buffer_.data(), n))) {
      handlers_.packet(packet);
      if (generation != generation_) return;  // the packet made the session drop this connection
    }
    if (handlers_.framing) handlers_.framing(decoder_.counters());
    read(generation);
  });
}

void Transport::write(const Packet& packet) {
  if (writer_) writer_->send(frame(packet));
}

void Transport::set_baud_rate(unsigned baud) {
  if (stream_) stream_->set_baud_rate(baud);
}

void Transport::fail(std::string why) {
  close();
  handlers_.failed(std::move(why));
}

}  // namespace tino::pioneer
