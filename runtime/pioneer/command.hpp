#pragma once
// Client commands: numbers, argument encoding (0x3B positive, 0x1B negative
// magnitude, 0x2B string) and the server-side decoding of the same.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "pioneer/packet.hpp"

namespace tino::pioneer {

enum class Command : std::uint8_t {
  pulse = 0, open = 1, close = 2, polling = 3, enable = 4, seta = 5, setv = 6, seto = 7,
  move = 8, rotate = 9, setrv = 10, vel = 11, head = 12, dhead = 13, say = 15, joyinfo = 17,
  config = 18, encoder = 19, rvel = 21, setra = 23, sonar = 28, stop = 29, digout = 30, vel2 = 32,
  gripper = 33, adsel = 35, gripperval = 36, gripper_request = 37, iorequest = 40, bumpstall = 44,
  hostbaud = 50, estop = 55, batteryinfo = 62, soundtog = 92, safety_state_info = 214,
  sim_set_pose = 224, sim_reset = 225, sim_stat = 237, sim_exit = 239,
};
// The sync phase uses the same numbers as PULSE, OPEN and CLOSE.
inline constexpr std::uint8_t kSync0 = 0, kSync1 = 1, kSync2 = 2;

inline constexpr std::uint8_t kArgPositive = 0x3B;
inline constexpr std::uint8_t kArgNegative = 0x1B;
inline constexpr std::uint8_t kArgString = 0x2B;

std::string_view command_name(std::uint8_t id);  // "VEL", or "" for an unknown number
bool is_known_command(std::uint8_t id);

Packet make_command(Command c);
// The magnitude must fit in 16 bits; larger values are clamped (a client
// never means to wrap a velocity around).
Packet make_command(Command c, int argument);
Packet make_command(Command c, std::string_view argument);
Packet make_sync(std::uint8_t n);  // SYNC0..2: bare packets, IDs 0..2
// VEL2: high byte left, low byte right, each signed and already divided by
// the subclass's Vel2Divisor.
Packet make_vel2(int left_units, int right_units);

struct DecodedCommand {
  std::uint8_t id = 0;
  std::optional<int> integer;        // 0x3B/0x1B argument
  std::optional<std::string> text;   // 0x2B argument
};

struct CommandDecodeResult {
  std::optional<DecodedCommand> command;
  std::string error;  // set when command is empty
};

// Accepts a command with no argument, an integer or a string argument;
// anything else (an unknown argument type, a short integer, a string longer
// than its packet) is reported, never trusted.
CommandDecodeResult decode_command(const Packet& packet);

// VEL2's integer argument split back into the two signed wheel bytes.
inline std::pair<int, int> split_vel2(int argument) {
  const auto u = static_cast<std::uint16_t>(argument);
  return {static_cast<std::int8_t>(u >> 8), static_cast<std::int8_t>(u & 0xFF)};
}

}  // namespace tino::pioneer
