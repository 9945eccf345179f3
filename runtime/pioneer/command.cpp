#include "pioneer/command.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>

#include <fmt/format.h>

namespace tino::pioneer {
namespace {

struct Named { std::uint8_t id; std::string_view name; };
constexpr std::array kNames{
    Named{0, "PULSE"}, Named{1, "OPEN"}, Named{2, "CLOSE"}, Named{3, "POLLING"},
    Named{4, "ENABLE"}, Named{5, "SETA"}, Named{6, "SETV"}, Named{7, "SETO"},
    Named{8, "MOVE"}, Named{9, "ROTATE"}, Named{10, "SETRV"}, Named{11, "VEL"},
    Named{12, "HEAD"}, Named{13, "DHEAD"}, Named{15, "SAY"}, Named{17, "JOYINFO"}, Named{18, "CONFIG"},
    Named{19, "ENCODER"}, Named{21, "RVEL"}, Named{23, "SETRA"}, Named{28, "SONAR"},
    Named{29, "STOP"}, Named{30, "DIGOUT"}, Named{32, "VEL2"}, Named{33, "GRIPPER"},
    Named{35, "ADSEL"}, Named{36, "GRIPPERVAL"}, Named{37, "GRIPPERPACREQUEST"}, Named{40, "IOREQUEST"},
    Named{44, "BUMPSTALL"}, Named{50, "HOSTBAUD"}, Named{55, "ESTOP"},
    Named{62, "BATTERYINFO"}, Named{92, "SOUNDTOG"}, Named{214, "SAFETY_STATE_INFO"},
    Named{224, "SIM_SET_POSE"}, Named{225, "SIM_RESET"},
    Named{237, "SIM_STAT"}, Named{239, "SIM_EXIT"},
};

}  // namespace

std::string_view command_name(std::uint8_t id) {
  for (const auto& n : kNames)
    if (n.id == id) return n.name;
  return "";
}

bool is_known_command(std::uint8_t id) { return !command_name(id).empty(); }

Packet make_command(Command c) { return Packet{static_cast<std::uint8_t>(c), {}}; }

Packet make_command(Command c, int argument) {
  // In 64 bits: the magnitude of INT_MIN does not fit an int.
  const long long magnitude = std::min<long long>(std::llabs(static_cast<long long>(argument)), 0xFFFF);
  PayloadWriter w;
  w.u8(argument < 0 ? kArgNegative : kArgPositive);
  w.u16(static_cast<std::uint16_t>(magnitude));
  return Packet{static_cast<std::uint8_t>(c), w.take()};
}

Packet make_command(Command c, std::string_view argument) {
  const auto text = argument.substr(0, std::min<std::size_t>(argument.size(), kMaxPayloadSize - 2));
  PayloadWriter w;
  w.u8(kArgString);
  w.u8(static_cast<std::uint8_t>(text.size()));
  for (char ch : text) w.u8(static_cast<std::uint8_t>(ch));
  return Packet{static_cast<std::uint8_t>(c), w.take()};
}

Packet make_sync(std::uint8_t n) { return Packet{n, {}}; }

Packet make_vel2(int left_units, int right_units) {
  const auto clamp8 = [](int v) { return static_cast<std::uint8_t>(static_cast<std::int8_t>(std::clamp(v, -128, 127))); };
  // The argument is the raw 16-bit pattern (left << 8 | right), sent as a
  // positive integer: this is how ARIA encodes it.
  const int raw = (clamp8(left_units) << 8) | clamp8(right_units);
  PayloadWriter w;
  w.u8(kArgPositive);
  w.u16(static_cast<std::uint16_t>(raw));
  return Packet{static_cast<std::uint8_t>(Command::vel2), w.take()};
}

CommandDecodeResult decode_command(const Packet& packet) {
  DecodedCommand cmd;
  cmd.id = packet.id;
  const auto& p = packet.payload;
  if (p.empty()) return {cmd, {}};
  PayloadReader r(p);
  std::uint8_t type = 0;
  r.u8(type);
  if (type == kArgPositive || type == kArgNegative) {
    std::uint16_t magnitude = 0;
    if (!r.u16(magnitude))
      return {std::nullopt, fmt::format("command {} has a short integer argument", packet.id)};
    cmd.integer = type == kArgNegative ? -static_cast<int>(magnitude) : static_cast<int>(magnitude);
    return {cmd, {}};
  }
  if (type == kArgString) {
    std::uint8_t length = 0;
    if (!r.u8(length) || r.remaining() < length)
      return {std::nullopt, fmt::format("command {} has a string argument longer than its packet", packet.id)};
    cmd.text = std::string(p.begin() + 2, p.begin() + 2 + length);
    return {cmd, {}};
  }
  return {std::nullopt, fmt::format("command {} has an unknown argument type 0x{:02X}", packet.id, type)};
}

}  // namespace tino::pioneer
