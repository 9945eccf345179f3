#include "pioneer/sip.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace tino::pioneer {

Packet encode_sip(const RawSip& s) {
  if (s.sonars.size() > kMaxSonarPerSip)
    throw std::length_error(fmt::format("{} sonar readings in one SIP, at most {}", s.sonars.size(), kMaxSonarPerSip));
  PayloadWriter w;
  w.u16(s.x);
  w.u16(s.y);
  w.s16(s.theta);
  w.s16(s.left_vel);
  w.s16(s.right_vel);
  w.u8(s.battery_dv);
  w.u16(s.stall_bumpers);
  w.u16(s.control);
  w.u16(s.flags);
  w.u8(s.compass);
  w.u8(static_cast<std::uint8_t>(s.sonars.size()));
  for (const auto& r : s.sonars) {
    w.u8(r.index);
    w.u16(r.range);
  }
  // Optional fields: stop at the first absent one, so the receiver's
  // remaining-length check stays meaningful.
  const auto& t = s.tail;
  bool go = true;
  const auto put8 = [&](const auto& f) { if (go && f) w.u8(static_cast<std::uint8_t>(*f)); else go = false; };
  const auto put16 = [&](const auto& f) { if (go && f) w.u16(static_cast<std::uint16_t>(*f)); else go = false; };
  put8(t.grip); put8(t.analog_port); put8(t.analog); put8(t.digin); put8(t.digout);
  put16(t.battery_x10); put8(t.charge_state); put16(t.rot_vel_x10); put16(t.fault_flags);
  put16(t.lat_vel); put8(t.temperature); put8(t.state_of_charge);
  return Packet{s.id, w.take()};
}

SipDecodeResult decode_sip(const Packet& packet) {
  if (!is_standard_sip(packet.id)) return {std::nullopt, fmt::format("packet id 0x{:02X} is not a SIP", packet.id)};
  RawSip s;
  s.id = packet.id;
  PayloadReader r(packet.payload);
  std::uint8_t count = 0;
  const bool ok = r.u16(s.x) && r.u16(s.y) && r.s16(s.theta) && r.s16(s.left_vel) && r.s16(s.right_vel) &&
                  r.u8(s.battery_dv) && r.u16(s.stall_bumpers) && r.u16(s.control) && r.u16(s.flags) &&
                  r.u8(s.compass) && r.u8(count);
  if (!ok) return {std::nullopt, fmt::format("SIP of {} payload bytes is shorter than its fixed part", packet.payload.size())};
  if (count > kMaxSonarPerSip || r.remaining() < 3u * count)
    return {std::nullopt, fmt::format("SIP claims {} sonar readings but has room for {}", count, r.remaining() / 3)};
  s.sonars.resize(count);
  for (auto& reading : s.sonars) {
    r.u8(reading.index);
    r.u16(reading.range);
  }
  auto& t = s.tail;
  const auto get8 = [&](auto& f) {
    using T = typename std::remove_reference_t<decltype(f)>::value_type;
    std::uint8_t v;
    if (r.u8(v)) f = static_cast<T>(v);
  };
  const auto get16 = [&](auto& f) {
    using T = typename std::remove_reference_t<decltype(f)>::value_type;
    std::uint16_t v;
    if (r.remaining() >= 2 && r.u16(v)) f = static_cast<T>(v);
    else r = PayloadReader({});  // a half field ends the tail
  };
  get8(t.grip); get8(t.analog_port); get8(t.analog); get8(t.digin); get8(t.digout);
  get16(t.battery_x10); get8(t.charge_state); get16(t.rot_vel_x10); get16(t.fault_flags);
  get16(t.lat_vel); get8(t.temperature); get8(t.state_of_charge);
  return {std::move(s), {}};
}

Packet encode_identity(const RobotIdentity& id) {
  PayloadWriter w;
  w.cstring(id.name);
  w.cstring(id.robot_class);
  w.cstring(id.subclass);
  return Packet{2, w.take()};
}

std::optional<RobotIdentity> decode_identity(const Packet& packet) {
  if (packet.id != 2) return std::nullopt;
  PayloadReader r(packet.payload);
  RobotIdentity id;
  if (!r.cstring(id.name) || !r.cstring(id.robot_class) || !r.cstring(id.subclass)) return std::nullopt;
  return id;
}

}  // namespace tino::pioneer
