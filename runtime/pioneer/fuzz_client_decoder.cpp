// libFuzzer: the client side's decoding of whatever a robot line delivers:
// framing and resync, SIPs, identity strings, unit conversion and unwrapping.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "pioneer/packet.hpp"
#include "pioneer/robot_params.hpp"
#include "pioneer/robot_state.hpp"
#include "pioneer/sip.hpp"

using namespace tino::pioneer;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const RobotParams pion1 = *find_robot_params("pion1m");
  static const RobotParams p3dx = *find_robot_params("p3dx-sh");
  PacketDecoder decoder;
  SipInterpreter a(pion1), b(p3dx);
  RobotState sa, sb;
  std::string why;
  // Split the input into uneven chunks, as reads from a socket arrive.
  std::size_t pos = 0, chunk = 1;
  while (pos < size) {
    const std::size_t n = std::min(chunk, size - pos);
    for (const auto& packet : decoder.feed(std::span(data + pos, n))) {
      if (packet.payload.size() > kMaxPayloadSize) std::abort();
      if (is_standard_sip(packet.id)) {
        const auto sip = decode_sip(packet);
        if (!sip.sip) continue;
        // Whatever we accept re-encodes to a packet that decodes the same.
        const auto again = decode_sip(encode_sip(*sip.sip));
        if (!again.sip || !(*again.sip == *sip.sip)) std::abort();
        if (a.apply(*sip.sip, sa, why) && !std::isfinite(sa.x_mm + sa.y_mm + sa.th_rad)) std::abort();
        if (b.apply(*sip.sip, sb, why) && !std::isfinite(sb.x_mm + sb.y_mm + sb.th_rad)) std::abort();
      } else if (packet.id == 2) {
        (void)decode_identity(packet);
      }
    }
    pos += n;
    chunk = chunk * 3 % 61 + 1;
  }
  return 0;
}
