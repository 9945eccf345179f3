// Byte-exact framing, commands and SIPs against docs/pioneer-protocol.md,
// the decoder's resynchronisation, and the link's unit conversion.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "pioneer/command.hpp"
#include "pioneer/endpoint.hpp"
#include "pioneer/packet.hpp"
#include "pioneer/robot_params.hpp"
#include "pioneer/robot_state.hpp"
#include "pioneer/sip.hpp"

using namespace tino::pioneer;

namespace {
std::vector<std::uint8_t> bytes(std::string_view hex_text) {
  std::vector<std::uint8_t> out;
  std::istringstream in{std::string(hex_text)};
  std::string word;
  while (in >> word) out.push_back(static_cast<std::uint8_t>(std::stoul(word, nullptr, 16)));
  return out;
}

const char* kCapturedSip =
    "FA FB 56 32 66 01 00 00 00 00 FA 00 FA 00 82 00 00 00 00 1F 00 00 10 00 ED 05 01 D8 0B 02 "
    "86 09 03 31 06 04 88 13 05 5B 11 06 DD 10 07 D8 04 08 56 04 09 41 04 0A 6C 04 0B DF 03 0C "
    "D1 03 0D 18 04 0E C0 04 0F BF 06 00 00 00 FF FF 82 00 00 00 00 00 00 00 00 81 00 87 0F";
}  // namespace

TEST_CASE("the doc's example packets are framed byte for byte") {
  CHECK(frame(make_sync(0)) == bytes("FA FB 03 00 00 00"));
  CHECK(frame(make_sync(1)) == bytes("FA FB 03 01 00 01"));
  CHECK(frame(make_sync(2)) == bytes("FA FB 03 02 00 02"));
  CHECK(frame(make_command(Command::enable, 1)) == bytes("FA FB 06 04 3B 01 00 05 3B"));
  CHECK(frame(make_command(Command::vel, -200)) == bytes("FA FB 06 0B 1B C8 00 D3 1B"));
  CHECK(frame(make_command(Command::open, 1)) == bytes("FA FB 06 01 3B 01 00 02 3B"));
}

TEST_CASE("checksum: big-endian pairs, the odd byte XORed, 16 bits kept") {
  const auto sip = bytes(kCapturedSip);
  const auto body = std::span(sip).subspan(3, sip.size() - 5);
  CHECK(checksum(body) == 0x870F);
  // The widely copied precedence bug would accept a wrong sum: make sure a
  // single flipped bit anywhere is caught.
  for (std::size_t i = 0; i < body.size(); ++i) {
    auto damaged = std::vector<std::uint8_t>(body.begin(), body.end());
    damaged[i] ^= 0x10;
    CHECK(checksum(damaged) != 0x870F);
  }
  const std::uint8_t odd[] = {0x12, 0x34, 0x56};
  CHECK(checksum(odd) == (0x1234 ^ 0x56));
  const std::uint8_t overflow[] = {0xFF, 0xFF, 0x00, 0x02};
  CHECK(checksum(overflow) == 0x0001);
}

TEST_CASE("the SIP captured from MobileSim's successor decodes") {
  PacketDecoder decoder;
  const auto packets = decoder.feed(bytes(kCapturedSip));
  REQUIRE(packets.size() == 1);
  const auto result = decode_sip(packets[0]);
  REQUIRE(result.sip);
  const auto& s = *result.sip;
  CHECK(s.id == 0x32);
  CHECK(s.x == 358);
  CHECK(s.y == 0);
  CHECK(s.theta == 0);
  CHECK(s.left_vel == 250);
  CHECK(s.right_vel == 250);
  CHECK(s.battery_dv == 130);
  CHECK(s.stall_bumpers == 0);
  CHECK(s.flags == 0x1F);
  REQUIRE(s.sonars.size() == 16);
  CHECK(s.sonars[0] == SonarReading{0, 1517});
  CHECK(s.sonars[1] == SonarReading{1, 3032});
  CHECK(s.sonars[4] == SonarReading{4, 5000});
  CHECK(s.sonars[15] == SonarReading{15, 1727});
  CHECK(s.tail.digin == 0xFF);
  CHECK(s.tail.battery_x10 == 130);
  CHECK(s.tail.rot_vel_x10 == 0);
  CHECK(s.tail.temperature == -127);
  CHECK(s.tail.state_of_charge == 0);
  // And back: our encoder produces the very same bytes.
  CHECK(frame(encode_sip(s)) == bytes(kCapturedSip));

  // Through the link's interpreter, with p3dx-sh units.
  SipInterpreter interpreter(*find_robot_params("p3dx-sh"));
  RobotState state;
  std::string why;
  REQUIRE(interpreter.apply(s, state, why));
  CHECK(state.x_mm == doctest::Approx(358));
  CHECK(state.vel_mm_s == doctest::Approx(250));
  CHECK(state.battery_v == doctest::Approx(13.0));
  CHECK(state.motors_on);
  CHECK(state.sonar_on);
  REQUIRE(state.sonars.size() == 16);
  CHECK(state.sonars[4].range_mm == doctest::Approx(5000));
  CHECK(state.sonars[4].pose.heading_deg == doctest::Approx(-10));
}

TEST_CASE("the decoder resynchronises on FA FB after garbage, bad checksums and truncation") {
  const auto good = frame(make_command(Command::vel, -200));
  std::vector<std::uint8_t> stream = {0x00, 0x13, 0xFA, 0x42};  // garbage, with a lone FA
  stream.insert(stream.end(), good.begin(), good.end());
  auto bad = good;
  bad[5] ^= 0x01;  // bad checksum
  stream.insert(stream.end(), bad.begin(), bad.end());
  stream.insert(stream.end(), good.begin(), good.begin() + 5);  // truncated...
  stream.insert(stream.end(), good.begin(), good.end());        // ...followed by a good one
  stream.insert(stream.end(), {0xFA, 0xFB, 0x01});               // impossible length
  stream.insert(stream.end(), good.begin(), good.end());

  PacketDecoder decoder;
  std::vector<Packet> packets;
  // Byte by byte, as a slow serial line delivers it.
  for (auto b : stream) {
    auto some = decoder.feed(std::span(&b, 1));
    packets.insert(packets.end(), some.begin(), some.end());
  }
  REQUIRE(packets.size() == 3);
  for (const auto& p : packets) CHECK(frame(p) == good);
  const auto& c = decoder.counters();
  CHECK(c.bad_checksum == 1);
  CHECK(c.truncated == 1);
  CHECK(c.bad_length == 1);
  CHECK(c.garbage_bytes >= 4);

  // Same stream in one chunk: same result.
  PacketDecoder whole;
  CHECK(whole.feed(stream).size() == 3);
}

TEST_CASE("server-side command decoding") {
  auto r = decode_command(make_command(Command::vel, -200));
  REQUIRE(r.command);
  CHECK(r.command->integer == -200);
  r = decode_command(make_command(Command::say, std::string_view("hello")));
  REQUIRE(r.command);
  CHECK(r.command->text == "hello");
  r = decode_command(make_command(Command::pulse));
  REQUIRE(r.command);
  CHECK(!r.command->integer);
  CHECK(!decode_command(Packet{11, {0x3B, 0x01}}).command);        // short integer
  CHECK(!decode_command(Packet{15, {0x2B, 0x09, 'a'}}).command);   // string past the end
  CHECK(!decode_command(Packet{11, {0x77, 0x01, 0x00}}).command);  // unknown type

  // Out-of-range arguments are clamped to the 16-bit magnitude, never wrapped.
  CHECK(decode_command(make_command(Command::vel, 100000)).command->integer == 65535);
  CHECK(decode_command(make_command(Command::vel, std::numeric_limits<int>::min())).command->integer == -65535);

  // VEL2: left in the high byte, right in the low byte, both signed.
  const auto vel2 = decode_command(make_vel2(-10, 25));
  REQUIRE(vel2.command);
  CHECK(split_vel2(*vel2.command->integer) == std::pair{-10, 25});
  CHECK(frame(make_vel2(1, 2)) == frame(Packet{32, {0x3B, 0x02, 0x01}}));
}

TEST_CASE("identity strings and SIP round trips for both subclasses") {
  const RobotIdentity id{"tino", "Pioneer", "pion1m"};
  const auto decoded = decode_identity(encode_identity(id));
  REQUIRE(decoded);
  CHECK(decoded->subclass == "pion1m");
  CHECK(frame(encode_identity(id))[3] == 2);

  RawSip s;
  s.x = 0x7FF0;
  s.theta = -300;
  s.sonars = {{0, 100}, {6, 28835}};
  s.tail.grip = 1;  // a partial tail: only the grip byte
  const auto back = decode_sip(encode_sip(s));
  REQUIRE(back.sip);
  CHECK(*back.sip == s);
  CHECK(!decode_sip(Packet{0x32, {1, 2, 3}}).sip);
  CHECK(!decode_sip(Packet{0x20, {}}).sip);
}

TEST_CASE("pion1m positions unwrap across the 15-bit counter") {
  const auto p = *find_robot_params("pion1m");
  SipInterpreter interpreter(p);
  RobotState state;
  std::string why;
  // Drive +x in 40 mm steps for 5 m: the counter wraps every 1660 mm.
  double x_mm = 0;
  for (int i = 0; i <= 125; ++i, x_mm += 40) {
    RawSip s;
    s.x = static_cast<std::uint16_t>(std::lround(x_mm / p.dist_conv_mm) & 0xFFFF);
    s.y = static_cast<std::uint16_t>(std::lround(-x_mm / 2 / p.dist_conv_mm) & 0xFFFF);
    s.theta = static_cast<std::int16_t>((i * 20) % 1024 >= 512 ? (i * 20) % 1024 - 1024 : (i * 20) % 1024);
    REQUIRE(interpreter.apply(s, state, why));
    CHECK(state.x_mm == doctest::Approx(x_mm).epsilon(1e-3));
    CHECK(state.y_mm == doctest::Approx(-x_mm / 2).epsilon(1e-3));
  }
  // Heading unwrapped: 125 * 20 units of 2pi/1024.
  CHECK(state.th_rad == doctest::Approx(125 * 20 * p.angle_conv_rad));
  CHECK(std::abs(state.heading_rad) <= std::numbers::pi);

  // A corrupted SIP that teleports the robot is refused, the next good one accepted.
  RawSip jump;
  jump.x = static_cast<std::uint16_t>((std::lround(x_mm / p.dist_conv_mm) + 16000) & 0xFFFF);
  CHECK_FALSE(interpreter.apply(jump, state, why));
  CHECK(why.find("jumped") != std::string::npos);
}

TEST_CASE("robot endpoints") {
  std::string error;
  auto e = parse_endpoint("tcp:127.0.0.1:8101", error);
  REQUIRE(e);
  CHECK(std::get<TcpEndpoint>(*e).port == 8101);
  e = parse_endpoint("serial:/dev/ttyS0", error);
  REQUIRE(e);
  CHECK(std::get<SerialEndpoint>(*e).baud == 9600);
  e = parse_endpoint("serial:/dev/ttyUSB0@115200", error);
  REQUIRE(e);
  CHECK(std::get<SerialEndpoint>(*e).baud == 115200);
  CHECK(hostbaud_code(115200) == 4);
  CHECK_FALSE(parse_endpoint("serial:/dev/ttyS0@1234", error));
  CHECK_FALSE(parse_endpoint("tcp:host:notaport", error));
  CHECK_FALSE(parse_endpoint("udp:1.2.3.4:1", error));
  CHECK(error.find("expected") != std::string::npos);
}

TEST_CASE("unit tables of the supported subclasses") {
  const auto p1 = find_robot_params("pion1m");
  REQUIRE(p1);
  CHECK(p1->sonars.size() == 7);
  CHECK(p1->angle_units_per_rev() == doctest::Approx(1024));
  CHECK(p1->vel2_divisor == 4);
  const auto p3 = find_robot_params("p3dx-sh");
  REQUIRE(p3);
  CHECK(p3->sonars.size() == 16);
  CHECK(p3->sonars[11].heading_deg == -170);
  CHECK(p3->vel2_divisor == 20);
  CHECK_FALSE(find_robot_params("p3at-sh"));
}
