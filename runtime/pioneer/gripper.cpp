#include "pioneer/gripper.hpp"

namespace tino::pioneer {

std::uint8_t encode_gripper_switches(const GripperSwitches& s) {
  // The limit and paddle switches are active low, the beams and motion bits active high.
  return static_cast<std::uint8_t>((s.paddles_open ? 0 : 1u << 0) | (s.lift_at_limit ? 0 : 1u << 1) |
                                   (s.outer_beam ? 1u << 2 : 0) | (s.inner_beam ? 1u << 3 : 0) |
                                   (s.left_paddle ? 0 : 1u << 4) | (s.right_paddle ? 0 : 1u << 5) |
                                   (s.lift_moving ? 1u << 6 : 0) | (s.paddles_moving ? 1u << 7 : 0));
}

GripperSwitches decode_gripper_switches(std::uint8_t bits) {
  GripperSwitches s;
  s.paddles_open = !(bits & 1u << 0);
  s.lift_at_limit = !(bits & 1u << 1);
  s.outer_beam = bits & 1u << 2;
  s.inner_beam = bits & 1u << 3;
  s.left_paddle = !(bits & 1u << 4);
  s.right_paddle = !(bits & 1u << 5);
  s.lift_moving = bits & 1u << 6;
  s.paddles_moving = bits & 1u << 7;
  return s;
}

Packet encode_gripper_packet(std::uint8_t type, std::uint8_t switches, std::uint8_t grasp_time) {
  PayloadWriter w;
  w.u8(type);
  w.u8(switches);
  w.u8(grasp_time);
  return Packet{kGripperPacket, w.take()};
}

}  // namespace tino::pioneer
