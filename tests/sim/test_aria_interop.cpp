// What ARIA's clients ask of a simulator beyond driving it, answered in the
// layouts ARIA reads (pioneer/simulator_packets.hpp): CONFIG with serial
// "SIM", SIMSTAT once and before every SIP, SIM_SET_POSE as ArSimUtil sends
// it, the gripper packet, and the commands ARIA's demo sends that a Pioneer
// accepts quietly. Without sockets: the ServerProtocol driven directly.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "framed_bytes.hpp"
#include "geometry/geometry.hpp"
#include "map/map.hpp"
#include "pioneer/command.hpp"
#include "pioneer/gripper.hpp"
#include "pioneer/simulator_packets.hpp"
#include "sim/protocol_session.hpp"

using namespace tino;
using namespace tino::sim;
using pioneer::Command;

namespace {

using tino::test::bytes_of;

struct OpenServer {
  explicit OpenServer(std::string subclass = "pion1m")
      : simulation(World(map::load_map(TINO_SOURCE_DIR "/kb/office.map")), *pioneer::find_robot_params(subclass), {},
                   starting_at({12500, 4500, 0})),
        log([this](std::string_view line) { lines.emplace_back(line); }, std::chrono::milliseconds(0)),
        server(simulation, log) {
    server.receive(bytes_of({pioneer::make_sync(0), pioneer::make_sync(1), pioneer::make_sync(2),
                             pioneer::make_command(Command::open, 1)}));
  }
  static SimulationOptions starting_at(geometry::Pose pose) {
    SimulationOptions o;
    o.start = pose;
    o.robot_name = "robbie";
    return o;
  }
  std::vector<pioneer::Packet> send(std::initializer_list<pioneer::Packet> packets) { return server.receive(bytes_of(packets)); }

  std::vector<std::string> lines;
  Simulation simulation;
  pioneer::RateLimitedLog log;
  ServerProtocol server;
};

}  // namespace

TEST_CASE("CONFIG is answered in ArRobotConfigPacketReader's layout with serial SIM") {
  OpenServer s("p3dx-sh");
  REQUIRE(s.server.open());
  const auto replies = s.send({pioneer::make_command(Command::config)});
  REQUIRE(replies.size() == 1);
  CHECK(replies[0].id == 0x20);
  CHECK(pioneer::frame(replies[0]).size() <= pioneer::kMaxPacketSize);
  // The first fields by hand, as ARIA's reader takes them: three strings, a
  // byte, then RotVelTop and TransVelTop as 16-bit little-endian numbers.
  const auto& p = replies[0].payload;
  const std::string head(p.begin(), p.begin() + 20);
  CHECK(head == std::string("Pioneer\0p3dx-sh\0SIM\0", 20));
  CHECK((p[21] | p[22] << 8) == 500);   // RotVelTop: ARIA's MaxRVelocity for p3dx-sh
  CHECK((p[23] | p[24] << 8) == 2200);  // TransVelTop
  const auto config = pioneer::decode_config(replies[0]);
  REQUIRE(config);
  CHECK(config->serial == "SIM");
  CHECK(config->subclass == "p3dx-sh");
  CHECK(config->name == "robbie");
  CHECK(config->has_gripper);
  CHECK(config->rear_sonar);
  CHECK(config->trans_accel == 300);
  CHECK(config->rot_accel == 100);
  CHECK(config->firmware_version == "tino-sim");
  // SETV changes the current maximum the next CONFIG reports.
  s.send({pioneer::make_command(Command::setv, 350)});
  CHECK(pioneer::decode_config(s.send({pioneer::make_command(Command::config)})[0])->trans_vel_max == 350);
}

TEST_CASE("SIM_STAT: one SIMSTAT packet on 1, one before every SIP on 2, none after 0") {
  OpenServer s;
  auto replies = s.send({pioneer::make_command(Command::sim_stat)});
  REQUIRE(replies.size() == 1);
  auto stat = pioneer::decode_sim_stat(replies[0]);
  REQUIRE(stat);
  CHECK(stat->true_x_mm == 12500);
  CHECK(stat->true_y_mm == 4500);
  CHECK(stat->have_map);
  CHECK_FALSE(s.server.sim_stat_each_cycle());
  replies = s.send({pioneer::make_command(Command::sim_stat, 2)});
  CHECK(replies.size() == 1);
  CHECK(s.server.sim_stat_each_cycle());
  s.send({pioneer::make_command(Command::sim_stat, 0)});
  CHECK_FALSE(s.server.sim_stat_each_cycle());
}

TEST_CASE("SIM_SET_POSE as ArSimUtil sends it moves the robot, not its odometry, and a malformed one is counted") {
  OpenServer s;
  const auto odometry_before = s.simulation.odometry();
  // ArSimUtil::setSimTruePose: uByteToBuf(0), then byte4ToBuf x, y, th.
  const std::vector<std::uint8_t> aria_bytes{0x00, 0xE8, 0x03, 0x00, 0x00, 0xD0, 0x07, 0x00, 0x00, 0xA6, 0xFF, 0xFF, 0xFF};
  s.send({pioneer::Packet{224, aria_bytes}});
  CHECK(s.server.counters().malformed == 0);
  const auto& truth = s.simulation.truth().pose;
  CHECK(truth.x_mm == 1000);
  CHECK(truth.y_mm == 2000);
  CHECK(geometry::rad_to_deg(truth.th_rad) == doctest::Approx(-90));
  CHECK(s.simulation.odometry().x_mm == odometry_before.x_mm);
  CHECK(pioneer::make_sim_set_pose({1000, 2000, -90}).payload == aria_bytes);
  s.send({pioneer::make_command(Command::sim_set_pose, 5), pioneer::Packet{224, {0x00, 1, 2}}});
  CHECK(s.server.counters().malformed == 2);
  CHECK(s.simulation.truth().pose.x_mm == 1000);
}

TEST_CASE("JOYINFO, SOUNDTOG, SAFETY_STATE_INFO and the gripper requests are accepted without 'unknown' noise") {
  OpenServer s;
  const auto commands_before = s.server.counters().commands;
  s.send({pioneer::make_command(Command::joyinfo, 0), pioneer::make_command(Command::soundtog, 0),
          pioneer::make_command(Command::safety_state_info, 0), pioneer::make_command(Command::batteryinfo, 0),
          pioneer::make_command(Command::gripperval, 10)});
  CHECK(s.server.counters().unknown_ids == 0);
  CHECK(s.server.counters().malformed == 0);
  CHECK(s.server.counters().commands == commands_before + 5);
  for (const auto& line : s.lines) CHECK(line.find("unknown") == std::string::npos);
  // ArGripper asks the type: a General-IO gripper, switches as in the SIP.
  const auto replies = s.send({pioneer::make_command(Command::gripper_request, 2)});
  REQUIRE(replies.size() == 1);
  CHECK(replies[0].id == pioneer::kGripperPacket);
  REQUIRE(replies[0].payload.size() == 3);
  CHECK(replies[0].payload[0] == pioneer::kGripperTypeGeneralIo);
  s.simulation.advance_cycle();
  CHECK(replies[0].payload[1] == *s.simulation.sip().tail.analog_port);
  CHECK(s.send({pioneer::make_command(Command::gripper_request, 0)}).empty());
}

TEST_CASE("SIM_EXIT asks the simulator to end, as MobileSim does, and nothing else does") {
  OpenServer s;
  s.send({pioneer::make_command(Command::pulse), pioneer::make_command(Command::sim_stat)});
  CHECK_FALSE(s.server.exit_requested());
  s.send({pioneer::make_command(Command::sim_exit)});
  CHECK(s.server.exit_requested());
  CHECK(std::ranges::any_of(s.lines, [](const std::string& l) { return l.find("SIM_EXIT") != std::string::npos; }));
}
