#include "sim/tcp_listener.hpp"

#include <stdexcept>

#include <boost/asio/socket_base.hpp>
#include <fmt/format.h>

namespace tino::sim {

namespace asio = boost::asio;
using asio::ip::tcp;

tcp::acceptor listen_tcp(asio::io_context& io, const std::string& host, int port, std::string_view what) {
  boost::system::error_code ec;
  const auto address = asio::ip::make_address(host, ec);
  if (ec) throw std::runtime_error(fmt::format("{}`{}` is not an IP address", what, host));
  const tcp::endpoint endpoint(address, static_cast<unsigned short>(port));
  tcp::acceptor acceptor(io);
  acceptor.open(endpoint.protocol(), ec);
  if (!ec) acceptor.set_option(tcp::acceptor::reuse_address(true), ec);
  if (!ec) acceptor.bind(endpoint, ec);
  if (!ec) acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) throw std::runtime_error(fmt::format("{}cannot listen on {}:{}: {}", what, host, port, ec.message()));
  return acceptor;
}

}  // namespace tino::sim
