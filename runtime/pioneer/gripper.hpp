#pragma once
// The Pioneer gripper on the wire, as ARIA's ArGripper speaks it: the
// GRIPPER command's values (ArGripperCommands), the gripper packet (0xE0)
// that answers GRIPPERPACREQUEST, and the switch byte of the SIP. ARIA reads
// the SIP's first two tail bytes as one 16-bit "analog port selected" and a
// General-IO gripper's switches from its high byte (the second tail byte);
// its SIP log calls the first byte "gripstate". A server sends the switches in
// both, so that any client finds them; see docs/pioneer.md.

#include <cstdint>
#include <optional>

#include "pioneer/packet.hpp"

namespace tino::pioneer {

enum class GripperCommand : std::uint8_t {
  grip_open = 1, grip_close = 2, grip_stop = 3,
  lift_up = 4, lift_down = 5, lift_stop = 6,
  store = 7,    // close the paddles and raise the lift
  deploy = 8,   // open the paddles and lower the lift
  halt = 15,    // stop paddles and lift
  grip_pressure = 16, lift_carry = 17,  // followed by GRIPPERVAL: timings
};

inline constexpr std::uint8_t kGripperPacket = 0xE0;
inline constexpr std::uint8_t kGripperTypeGeneralIo = 2;  // switches in the SIP (ArGripper::GENIO)

// The switches, as ArGripper interprets their bits.
struct GripperSwitches {
  bool paddles_open = false;     // bit 0 clear: the paddles at their open limit
  bool lift_at_limit = false;    // bit 1 clear: the lift at its top or bottom
  bool outer_beam = false;       // bit 2 set: the outer break beam is broken
  bool inner_beam = false;       // bit 3 set: something between the paddles
  bool left_paddle = false;      // bit 4 clear: the left paddle touches something
  bool right_paddle = false;     // bit 5 clear
  bool lift_moving = false;      // bit 6
  bool paddles_moving = false;   // bit 7
  bool paddles_closed() const { return left_paddle && right_paddle; }  // ArGripper's "closed"
  friend bool operator==(const GripperSwitches&, const GripperSwitches&) = default;
};

std::uint8_t encode_gripper_switches(const GripperSwitches& s);
GripperSwitches decode_gripper_switches(std::uint8_t bits);

// 0xE0: gripper type, switches, grasp time (20 ms units).
Packet encode_gripper_packet(std::uint8_t type, std::uint8_t switches, std::uint8_t grasp_time);

}  // namespace tino::pioneer
