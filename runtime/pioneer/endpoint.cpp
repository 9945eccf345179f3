#include "pioneer/endpoint.hpp"

#include <charconv>

#include <fmt/format.h>

namespace tino::pioneer {
namespace {
template <class T>
std::optional<T> number(std::string_view s) {
  T v{};
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || p != s.data() + s.size()) return std::nullopt;
  return v;
}
}  // namespace

std::optional<Endpoint> parse_endpoint(std::string_view uri, std::string& error) {
  if (uri.starts_with("serial:")) {
    auto rest = uri.substr(7);
    SerialEndpoint e;
    if (const auto at = rest.rfind('@'); at != std::string_view::npos) {
      const auto baud = number<unsigned>(rest.substr(at + 1));
      if (!baud || hostbaud_code(*baud) < 0) {
        error = fmt::format("`{}`: the baud rate must be 9600, 19200, 38400, 57600 or 115200", uri);
        return std::nullopt;
      }
      e.baud = *baud;
      rest = rest.substr(0, at);
    }
    if (rest.empty()) {
      error = fmt::format("`{}`: no device after `serial:`", uri);
      return std::nullopt;
    }
    e.device = std::string(rest);
    return e;
  }
  if (uri.starts_with("tcp:")) {
    const auto rest = uri.substr(4);
    const auto colon = rest.rfind(':');
    TcpEndpoint e;
    if (colon == std::string_view::npos) {
      e.host = std::string(rest);
    } else {
      const auto port = number<unsigned short>(rest.substr(colon + 1));
      if (!port || *port == 0) {
        error = fmt::format("`{}`: `{}` is not a port number", uri, rest.substr(colon + 1));
        return std::nullopt;
      }
      e.host = std::string(rest.substr(0, colon));
      e.port = *port;
    }
    if (e.host.empty()) {
      error = fmt::format("`{}`: no host after `tcp:`", uri);
      return std::nullopt;
    }
    return e;
  }
  error = fmt::format("`{}`: expected serial:<device>[@baud] or tcp:<host>:<port>", uri);
  return std::nullopt;
}

std::string to_string(const Endpoint& endpoint) {
  if (const auto* s = std::get_if<SerialEndpoint>(&endpoint)) return fmt::format("serial:{}@{}", s->device, s->baud);
  const auto& t = std::get<TcpEndpoint>(endpoint);
  return fmt::format("tcp:{}:{}", t.host, t.port);
}

int hostbaud_code(unsigned baud) {
  switch (baud) {
    case 9600: return 0;
    case 19200: return 1;
    case 38400: return 2;
    case 57600: return 3;
    case 115200: return 4;
    default: return -1;
  }
}

}  // namespace tino::pioneer
