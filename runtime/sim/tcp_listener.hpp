#pragma once
// A TCP listening socket on host:port for the simulator's servers (the robot
// protocol and the camera stream), with address reuse so that a test or a
// restarted tino-sim can bind the port again at once.
#include <string>
#include <string_view>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>

namespace tino::sim {

// Listening on host:port (port 0: any free port; ask the acceptor which).
// Throws std::runtime_error naming `what` (e.g. "camera: ") when the host is
// not an IP address or the port cannot be bound.
boost::asio::ip::tcp::acceptor listen_tcp(boost::asio::io_context& io, const std::string& host, int port,
                                          std::string_view what = "");

}  // namespace tino::sim
