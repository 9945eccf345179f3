#include "stereo/stream_frame_source.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>

#include <fmt/format.h>

namespace tino::stereo {

StreamFrameSource::StreamFrameSource(StreamSourceOptions options) : options_(std::move(options)) {
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(options_.port));
  if (options_.port <= 0 || options_.port > 65535 || inet_pton(AF_INET, options_.host.c_str(), &address.sin_addr) != 1) {
    fail(fmt::format("camera stream {}: not an IPv4 address and port", describe()));
    return;
  }
  socket_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (socket_ < 0) {
    fail(fmt::format("camera stream {}: no socket: {}", describe(), std::strerror(errno)));
    return;
  }
  if (::connect(socket_, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0)
    fail(fmt::format("camera stream {}: cannot connect: {} (is tino-sim running with --camera-port {}?)", describe(),
                     std::strerror(errno), options_.port));
}

StreamFrameSource::~StreamFrameSource() {
  if (socket_ >= 0) ::close(socket_);
}

std::string StreamFrameSource::describe() const { return fmt::format("tcp:{}:{}", options_.host, options_.port); }

void StreamFrameSource::fail(std::string why) {
  error_ = std::move(why);
  if (socket_ >= 0) ::close(socket_);
  socket_ = -1;
}

void StreamFrameSource::drain_received() {
  std::uint8_t chunk[65536];
  while (socket_ >= 0) {
    const ssize_t n = ::recv(socket_, chunk, sizeof chunk, MSG_DONTWAIT);
    if (n > 0) {
      decoder_.feed({chunk, static_cast<std::size_t>(n)});
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    return;  // nothing more for now; a close or an error is next()'s to report
  }
}

std::optional<StereoFrame> StreamFrameSource::next() {
  using clock = std::chrono::steady_clock;
  const auto deadline = clock::now() + options_.timeout;
  std::uint8_t chunk[65536];
  if (options_.newest_only) drain_received();
  while (socket_ >= 0) {
    auto streamed = decoder_.pop();
    if (options_.newest_only)
      while (auto newer = streamed ? decoder_.pop() : std::nullopt) streamed = std::move(newer);
    if (streamed) {
      const cv::Size size = streamed->frame.left.size();
      if (options_.expected_width > 0 && (size.width != options_.expected_width || size.height != options_.expected_height)) {
        fail(fmt::format("camera stream {}: frame {} is {}x{}, the calibration expects {}x{}", describe(),
                         streamed->sequence, size.width, size.height, options_.expected_width, options_.expected_height));
        return std::nullopt;
      }
      if (previous_ && streamed->sequence != *previous_ + 1) missed_ += streamed->sequence - *previous_ - 1;
      previous_ = last_sequence_ = streamed->sequence;
      return std::move(streamed->frame);
    }
    if (decoder_.failed()) {
      fail(fmt::format("camera stream {}: {}", describe(), decoder_.error()));
      return std::nullopt;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - clock::now()).count();
    if (left <= 0) {
      fail(fmt::format("camera stream {}: no frame for {} ms: the camera stopped", describe(), options_.timeout.count()));
      return std::nullopt;
    }
    pollfd p{socket_, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(left));
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) {
      fail(fmt::format("camera stream {}: {}", describe(), std::strerror(errno)));
      return std::nullopt;
    }
    if (ready == 0) continue;  // the deadline check above reports it
    const ssize_t n = ::recv(socket_, chunk, sizeof chunk, 0);
    if (n == 0) {
      fail(fmt::format("camera stream {}: the simulator closed the stream{}", describe(),
                       decoder_.pending() ? fmt::format(" inside a frame ({} bytes of it)", decoder_.pending()) : ""));
      return std::nullopt;
    }
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      fail(fmt::format("camera stream {}: {}", describe(), std::strerror(errno)));
      return std::nullopt;
    }
    decoder_.feed({chunk, static_cast<std::size_t>(n)});
  }
  if (error_.empty()) error_ = fmt::format("camera stream {}: closed", describe());
  return std::nullopt;
}

std::optional<StreamSourceOptions> parse_stream_spec(const std::string& spec) {
  if (spec.rfind("tcp:", 0) != 0) return std::nullopt;
  const std::string rest = spec.substr(4);
  const auto colon = rest.rfind(':');
  if (colon == std::string::npos || colon == 0) return std::nullopt;
  StreamSourceOptions options;
  options.host = rest.substr(0, colon);
  const std::string port = rest.substr(colon + 1);
  const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), options.port);
  if (ec != std::errc{} || end != port.data() + port.size() || options.port <= 0 || options.port > 65535)
    return std::nullopt;
  return options;
}

}  // namespace tino::stereo
