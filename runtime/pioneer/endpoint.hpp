#pragma once
// Where the robot is: `serial:/dev/ttyS0[@baud]` or `tcp:host:port`.

#include <optional>
#include <string>
#include <string_view>
#include <variant>

namespace tino::pioneer {

struct SerialEndpoint {
  std::string device;
  unsigned baud = 9600;  // a Pioneer 1 starts at 9600 8N1
};
struct TcpEndpoint {
  std::string host;
  unsigned short port = 8101;  // MobileSim's
};
using Endpoint = std::variant<SerialEndpoint, TcpEndpoint>;

// Returns nullopt and fills `error` on a malformed URI.
std::optional<Endpoint> parse_endpoint(std::string_view uri, std::string& error);
std::string to_string(const Endpoint& endpoint);
// HOSTBAUD's argument for a rate (0 = 9600 ... 4 = 115200), or -1.
int hostbaud_code(unsigned baud);

}  // namespace tino::pioneer
