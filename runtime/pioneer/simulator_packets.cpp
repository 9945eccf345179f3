#include "pioneer/simulator_packets.hpp"

#include <string_view>

namespace tino::pioneer {
namespace {

// Keeps a client-supplied name from pushing the packet past its size limit.
std::string_view bounded(std::string_view s) { return s.substr(0, std::min<std::size_t>(s.size(), 32)); }

}  // namespace

Packet encode_config(const RobotConfig& c) {
  // Field by field in the order ArRobotConfigPacketReader::packetHandler
  // reads them; fields a simulator has no value for are 0.
  PayloadWriter w;
  const auto u16 = [&](int v) { w.u16(static_cast<std::uint16_t>(v)); };
  w.cstring(bounded(c.robot_class));
  w.cstring(bounded(c.subclass));
  w.cstring(bounded(c.serial));
  w.u8(0);  // 4MOTS, unused
  u16(c.rot_vel_top);
  u16(c.trans_vel_top);
  u16(c.rot_accel_top);
  u16(c.trans_accel_top);
  u16(0);  // PWM maximum
  w.cstring(bounded(c.name));
  w.u8(static_cast<std::uint8_t>(c.sip_cycle_ms));
  w.u8(0);  // host baud: 9600
  w.u8(0);  // aux1 baud
  u16(c.has_gripper ? 1 : 0);
  u16(c.front_sonar ? 1 : 0);
  w.u8(c.rear_sonar ? 1 : 0);
  u16(c.low_battery_dv);
  u16(0);  // revcount
  u16(c.watchdog_ms);
  w.u8(0);  // normal motor packets
  u16(0);   // stall value
  u16(0);   // stall count
  u16(0);   // joystick velocity
  u16(0);   // joystick rotational velocity
  u16(c.rot_vel_max);
  u16(c.trans_vel_max);
  u16(c.rot_accel);
  u16(c.rot_decel);
  u16(0); u16(0); u16(0);  // rotation KP, KV, KI
  u16(c.trans_accel);
  u16(c.trans_decel);
  u16(0); u16(0); u16(0);  // translation KP, KV, KI
  w.u8(static_cast<std::uint8_t>(c.front_bumps));
  w.u8(static_cast<std::uint8_t>(c.rear_bumps));
  w.u8(0);  // charger
  w.u8(0);  // sonar cycle
  w.u8(0);  // reset baud
  w.u8(0);  // gyro type: none
  w.s16(0); // drift factor
  w.u8(0); w.u8(0);  // aux2, aux3 baud
  u16(0);   // ticks per mm
  u16(0);   // shutdown voltage
  w.cstring(bounded(c.firmware_version));
  u16(0); u16(0);  // gyro CW, CCW
  w.u8(0);  // kinematics delay
  u16(0); u16(0); u16(0); u16(0); u16(0);  // lateral: vel top, accel top, vel max, accel, decel
  u16(0);   // charge threshold
  w.u8(0);  // PDB port
  u16(0);   // gyro rate limit
  w.s8(0);  // high temperature shutdown
  u16(0);   // power bits
  w.u8(0);  // battery type
  u16(0); u16(0);  // state of charge low, shutdown
  w.cstring("");   // bootloader version
  w.u32(0);        // config flags
  w.s16(0);        // gyro firmware version
  return Packet{kConfigReply, w.take()};
}

std::optional<RobotConfig> decode_config(const Packet& packet) {
  if (packet.id != kConfigReply) return std::nullopt;
  PayloadReader r(packet.payload);
  RobotConfig c;
  std::uint8_t b = 0;
  std::uint16_t v = 0;
  std::int16_t s = 0;
  const auto u16 = [&](int& out) {
    if (!r.u16(v)) return false;
    out = v;
    return true;
  };
  const auto skip16 = [&](int n) {
    for (int i = 0; i < n; ++i)
      if (!r.u16(v)) return false;
    return true;
  };
  const auto flag16 = [&](bool& out) {
    if (!r.u16(v)) return false;
    out = v != 0;
    return true;
  };
  int sip_cycle = 0, front = 0, rear = 0;
  bool rear_sonar = false;
  const bool ok =
      r.cstring(c.robot_class) && r.cstring(c.subclass) && r.cstring(c.serial) && r.u8(b) && u16(c.rot_vel_top) &&
      u16(c.trans_vel_top) && u16(c.rot_accel_top) && u16(c.trans_accel_top) && skip16(1) && r.cstring(c.name) &&
      r.u8(b) && (sip_cycle = b, true) && r.u8(b) && r.u8(b) && flag16(c.has_gripper) && flag16(c.front_sonar) &&
      r.u8(b) && (rear_sonar = b != 0, true) && u16(c.low_battery_dv) && skip16(1) && u16(c.watchdog_ms) &&
      r.u8(b) && skip16(4) && u16(c.rot_vel_max) && u16(c.trans_vel_max) && u16(c.rot_accel) && u16(c.rot_decel) &&
      skip16(3) && u16(c.trans_accel) && u16(c.trans_decel) && skip16(3) && r.u8(b) && (front = b, true) &&
      r.u8(b) && (rear = b, true) && r.u8(b) && r.u8(b) && r.u8(b) && r.u8(b) && r.s16(s) && r.u8(b) && r.u8(b) &&
      skip16(2) && r.cstring(c.firmware_version);
  if (!ok) return std::nullopt;
  c.sip_cycle_ms = sip_cycle;
  c.rear_sonar = rear_sonar;
  c.front_bumps = front;
  c.rear_bumps = rear;
  return c;
}

Packet encode_sim_stat(const SimStat& s) {
  PayloadWriter w;
  w.u8(0);  // two reserved bytes
  w.u8(0);
  w.u32(s.have_map ? 1u : 0u);  // flags: bit 0 map; no georeference, no odometry error data
  w.u16(static_cast<std::uint16_t>(s.sim_interval_ms));
  w.u16(static_cast<std::uint16_t>(s.real_interval_ms));
  w.u16(static_cast<std::uint16_t>(s.last_interval_ms));
  w.s32(s.true_x_mm);
  w.s32(s.true_y_mm);
  w.s32(s.true_z_mm);
  w.s32(s.true_th_deg);
  // AMRISim goes on with latitude, longitude, altitude (meaningless without
  // a georeference: ArSimUtil reads them only when flag bit 1 is set) and a
  // GPS quality, -1 for "no simulated GPS".
  w.s32(0);
  w.s32(0);
  w.s32(0);
  w.s8(-1);
  return Packet{kSimStatPacket, w.take()};
}

std::optional<SimStat> decode_sim_stat(const Packet& packet) {
  if (packet.id != kSimStatPacket) return std::nullopt;
  PayloadReader r(packet.payload);
  SimStat s;
  std::uint8_t reserved = 0;
  std::uint32_t flags = 0;
  std::uint16_t sim = 0, real = 0, last = 0;
  if (!(r.u8(reserved) && r.u8(reserved) && r.u32(flags) && r.u16(sim) && r.u16(real) && r.u16(last) &&
        r.s32(s.true_x_mm) && r.s32(s.true_y_mm) && r.s32(s.true_z_mm) && r.s32(s.true_th_deg)))
    return std::nullopt;
  s.have_map = flags & 1u;
  s.sim_interval_ms = sim;
  s.real_interval_ms = real;
  s.last_interval_ms = last;
  return s;
}

Packet make_sim_set_pose(const TruePose& pose) {
  PayloadWriter w;
  w.u8(0);
  w.s32(pose.x_mm);
  w.s32(pose.y_mm);
  w.s32(pose.th_deg);
  return Packet{static_cast<std::uint8_t>(Command::sim_set_pose), w.take()};
}

std::optional<TruePose> decode_sim_set_pose(const Packet& packet) {
  if (packet.id != static_cast<std::uint8_t>(Command::sim_set_pose) || packet.payload.size() != 13) return std::nullopt;
  PayloadReader r(packet.payload);
  std::uint8_t type = 1;
  TruePose pose;
  if (!(r.u8(type) && type == 0 && r.s32(pose.x_mm) && r.s32(pose.y_mm) && r.s32(pose.th_deg))) return std::nullopt;
  return pose;
}

}  // namespace tino::pioneer
