#pragma once
// The standard server information packet (SIP), in raw wire counts. Unit
// conversion and unwrapping belong to the consumer (the link's RobotState);
// the simulator fills a RawSip from its ground truth.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pioneer/packet.hpp"

namespace tino::pioneer {

inline constexpr std::uint8_t kSipStopped = 0x32;
inline constexpr std::uint8_t kSipMoving = 0x33;
inline constexpr std::uint8_t kConfigReply = 0x20;
inline constexpr std::uint8_t kControllerReset = 0xFF;
inline constexpr std::size_t kMaxSonarPerSip = 32;

inline bool is_standard_sip(std::uint8_t id) { return id >= 0x32 && id <= 0x3F; }

struct SonarReading {
  std::uint8_t index = 0;
  std::uint16_t range = 0;  // range units
  friend bool operator==(const SonarReading&, const SonarReading&) = default;
};

// Every field after the sonar readings is optional on the wire: a field is
// present only if all fields before it are. ARIA reads grip and analog_port
// as one 16-bit word and a General-IO gripper's switches from its high byte,
// analog_port (pioneer/gripper.hpp); analog is the user analog input.
struct SipTail {
  std::optional<std::uint8_t> grip, analog_port, analog, digin, digout;
  std::optional<std::uint16_t> battery_x10;
  std::optional<std::uint8_t> charge_state;
  std::optional<std::int16_t> rot_vel_x10;
  std::optional<std::uint16_t> fault_flags;
  std::optional<std::int16_t> lat_vel;
  std::optional<std::int8_t> temperature;
  std::optional<std::int8_t> state_of_charge;
  friend bool operator==(const SipTail&, const SipTail&) = default;
};

struct RawSip {
  std::uint8_t id = kSipStopped;
  std::uint16_t x = 0, y = 0;       // distance units; 15 significant bits
  std::int16_t theta = 0;           // angle units
  std::int16_t left_vel = 0, right_vel = 0;  // velocity units
  std::uint8_t battery_dv = 0;      // decivolts
  std::uint16_t stall_bumpers = 0;
  std::uint16_t control = 0;
  std::uint16_t flags = 0;
  std::uint8_t compass = 0;         // degrees / 2
  std::vector<SonarReading> sonars;
  SipTail tail;
  friend bool operator==(const RawSip&, const RawSip&) = default;
};

// Flag and stall bits.
inline constexpr std::uint16_t kFlagMotorsOn = 1u << 0;
inline constexpr std::uint16_t kFlagSonarArrays = 0x1Eu;  // bits 1-4
inline constexpr std::uint16_t kFlagEstop = 1u << 5;
inline constexpr std::uint16_t kFlagChargerGood = 1u << 10;
inline bool left_stall(std::uint16_t sb) { return sb & 0x0001; }
inline bool right_stall(std::uint16_t sb) { return sb & 0x0100; }
inline std::uint8_t rear_bumpers(std::uint16_t sb) { return static_cast<std::uint8_t>((sb >> 1) & 0x7F); }
inline std::uint8_t front_bumpers(std::uint16_t sb) { return static_cast<std::uint8_t>((sb >> 9) & 0x7F); }

// Throws std::length_error if more than kMaxSonarPerSip readings are given.
Packet encode_sip(const RawSip& sip);

struct SipDecodeResult {
  std::optional<RawSip> sip;
  std::string error;
};
SipDecodeResult decode_sip(const Packet& packet);

// The SYNC2 reply: robot name, class, subclass.
struct RobotIdentity {
  std::string name, robot_class, subclass;
};
Packet encode_identity(const RobotIdentity& id);
std::optional<RobotIdentity> decode_identity(const Packet& packet);

}  // namespace tino::pioneer
