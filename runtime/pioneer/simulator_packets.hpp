#pragma once
// The packets a simulator answers with beyond the SIP, in the layouts ARIA
// reads them: CONFIG (0x20, ArRobotConfigPacketReader's order; a serial
// number "SIM" tells ARIA it talks to a simulator) and SIMSTAT (0x62,
// ArSimUtil and AMRISim's documentation), and SIM_SET_POSE's argument as
// ArSimUtil::setSimTruePose sends it (a type byte 0, then x, y, th as
// 4-byte little-endian ints). Both sides use these: the server encodes, the
// link and the tests decode.

#include <cstdint>
#include <optional>
#include <string>

#include "pioneer/command.hpp"
#include "pioneer/sip.hpp"
#include "pioneer/packet.hpp"

namespace tino::pioneer {

inline constexpr std::uint8_t kSimStatPacket = 0x62;

// The CONFIG fields a client uses; every other field of ARIA's layout is sent as 0.
struct RobotConfig {
  std::string robot_class = "Pioneer", subclass, serial = "SIM", name;
  int rot_vel_top = 0, trans_vel_top = 0, rot_accel_top = 0, trans_accel_top = 0;  // deg/s, mm/s, deg/s2, mm/s2
  int sip_cycle_ms = 100;
  bool has_gripper = false, front_sonar = true, rear_sonar = false;
  int low_battery_dv = 110;
  int watchdog_ms = 2000;
  int rot_vel_max = 0, trans_vel_max = 0;   // the current maxima (SETRV, SETV)
  int rot_accel = 0, rot_decel = 0, trans_accel = 0, trans_decel = 0;
  int front_bumps = 0, rear_bumps = 0;
  std::string firmware_version = "tino-sim";
};

Packet encode_config(const RobotConfig& config);
// Reads the fields above back (for the link and the tests); nullopt if the
// packet is shorter than the fields up to the firmware version.
std::optional<RobotConfig> decode_config(const Packet& packet);

struct SimStat {
  int sim_interval_ms = 100, real_interval_ms = 100, last_interval_ms = 100;
  std::int32_t true_x_mm = 0, true_y_mm = 0, true_z_mm = 0, true_th_deg = 0;
  bool have_map = true;
};
Packet encode_sim_stat(const SimStat& stat);
std::optional<SimStat> decode_sim_stat(const Packet& packet);

struct TruePose {
  std::int32_t x_mm = 0, y_mm = 0, th_deg = 0;
};
Packet make_sim_set_pose(const TruePose& pose);
// nullopt unless the packet is SIM_SET_POSE with a type byte 0 and three 4-byte ints.
std::optional<TruePose> decode_sim_set_pose(const Packet& packet);

}  // namespace tino::pioneer
