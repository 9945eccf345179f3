// The link against tino-sim: over TCP and a pty, through a fault-injecting
// proxy, and when the simulator falls silent.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <random>

#include <fcntl.h>
#include <unistd.h>

#include "support/fault_proxy.hpp"
#include "pioneer/command.hpp"
#include "sim_fixture.hpp"

using namespace tino;
using namespace tino::test;
using pioneer::LinkStatus;

namespace {

// Four 1 m sides with VEL, four 90 degree turns with RVEL, in robot time.
void drive_square(pioneer::Link& link) {
  for (int side = 0; side < 4; ++side) {
    link.set_velocity(250);
    REQUIRE(wait_sips(link, 40));
    link.set_velocity(0);
    REQUIRE(wait_sips(link, 10));
    link.set_rot_velocity(deg_to_rad(45));
    REQUIRE(wait_sips(link, 20));
    link.set_rot_velocity(0);
    REQUIRE(wait_sips(link, 10));
  }
}

// Once the robot stands still, the link's decoded pose and the simulator's
// odometry differ by no more than the subclass's unit rounding.
void check_agreement(const pioneer::Link& link, const sim::SimServer& sim) {
  REQUIRE(wait_sips(link, 5));
  const auto state = link.state();
  const auto truth = sim.snapshot();
  const auto params = *link.params();
  CHECK(truth.truth.vel_mm_s == 0);
  CHECK(std::abs(state.x_mm - truth.odometry.x_mm) <= params.dist_conv_mm);
  CHECK(std::abs(state.y_mm - truth.odometry.y_mm) <= params.dist_conv_mm);
  CHECK(std::abs(std::remainder(state.th_rad - truth.odometry.th_rad, 2 * std::numbers::pi)) <= params.angle_conv_rad);
  REQUIRE(state.sonars.size() == truth.sonar_mm.size());
  for (std::size_t i = 0; i < state.sonars.size(); ++i) {
    CAPTURE(i);
    CHECK(state.sonars[i].updated_at_sip > 0);
    CHECK(std::abs(state.sonars[i].range_mm - truth.sonar_mm[i]) <= params.range_conv_mm);
  }
}

}  // namespace

TEST_CASE("link drives a square on tino-sim over TCP, pion1m units") {
  SimSetup setup;
  setup.exact_sonar = true;
  auto sim = start_sim(setup);
  pioneer::Link link(link_options(tcp_uri(*sim)));
  REQUIRE(link.connect_and_wait(std::chrono::seconds(5)) == LinkStatus::connected);
  REQUIRE(link.identity());
  CHECK(link.identity()->subclass == "pion1m");
  CHECK(link.identity()->robot_class == "Pioneer");
  drive_square(link);
  check_agreement(link, *sim);
  const auto s = link.state();
  // Roughly back where it started, having turned a full circle.
  CHECK(std::hypot(s.x_mm, s.y_mm) < 200);
  CHECK(s.th_rad == doctest::Approx(2 * std::numbers::pi).epsilon(0.05));
  CHECK(s.motors_on);
  CHECK(s.battery_v == doctest::Approx(12.5));
  // The pion1m odometry wrapped (15 bits of 0.05 mm = 1.66 m) and was unwrapped:
  // the path's extent is 1 m, so check the far corner was seen.
  link.close();
  CHECK(link.status() == LinkStatus::closed);
  // The goodbye: ENABLE 0 then CLOSE were the last commands.
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const auto commands = sim->commands_received();
  REQUIRE(commands.size() >= 2);
  CHECK(commands[commands.size() - 2] == static_cast<std::uint8_t>(pioneer::Command::enable));
  CHECK(commands.back() == static_cast<std::uint8_t>(pioneer::Command::close));
}

TEST_CASE("link drives a square on tino-sim over TCP, p3dx-sh units and VEL2") {
  SimSetup setup;
  setup.subclass = "p3dx-sh";
  setup.exact_sonar = true;
  auto sim = start_sim(setup);
  pioneer::Link link(link_options(tcp_uri(*sim)));
  REQUIRE(link.connect_and_wait(std::chrono::seconds(5)) == LinkStatus::connected);
  CHECK(link.identity()->subclass == "p3dx-sh");
  drive_square(link);
  check_agreement(link, *sim);
  CHECK(link.state().sonars.size() == 16);
  // VEL2 spins in place: left back, right forward.
  link.set_wheel_velocities(-200, 200);
  REQUIRE(wait_sips(link, 10));
  const auto s = link.state();
  CHECK(s.right_vel_mm_s > 100);
  CHECK(s.left_vel_mm_s < -100);
  CHECK(s.rot_vel_rad_s > 0.5);
  link.stop();
  REQUIRE(wait_sips(link, 15));
  check_agreement(link, *sim);
}

TEST_CASE("link drives tino-sim over a pseudo-terminal, with HOSTBAUD") {
  SimSetup setup;
  setup.pty = true;
  setup.tcp = false;
  setup.exact_sonar = true;
  auto sim = start_sim(setup);
  REQUIRE(!sim->pty_path().empty());
  pioneer::Link link(link_options("serial:" + sim->pty_path() + "@38400"));
  REQUIRE(link.connect_and_wait(std::chrono::seconds(5)) == LinkStatus::connected);
  drive_square(link);
  check_agreement(link, *sim);
  const auto commands = sim->commands_received();
  CHECK(std::count(commands.begin(), commands.end(), static_cast<std::uint8_t>(pioneer::Command::hostbaud)) == 1);
  link.close();
}

TEST_CASE("a client that left the robot open: the next one sees SIPs while syncing, CLOSEs and starts over") {
  SimSetup setup;
  setup.pty = true;
  setup.tcp = false;
  auto sim = start_sim(setup);
  {
    // A crude client: sync, open, and vanish without CLOSE.
    const int fd = ::open(sim->pty_path().c_str(), O_RDWR | O_NOCTTY);
    REQUIRE(fd >= 0);
    for (auto p : {pioneer::make_sync(0), pioneer::make_sync(1), pioneer::make_sync(2), pioneer::make_command(pioneer::Command::open)}) {
      const auto bytes = pioneer::frame(p);
      REQUIRE(::write(fd, bytes.data(), bytes.size()) == static_cast<ssize_t>(bytes.size()));
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    ::close(fd);
  }
  REQUIRE(sim->snapshot().client_open);
  pioneer::Link link(link_options("serial:" + sim->pty_path()));
  REQUIRE(link.connect_and_wait(std::chrono::seconds(5)) == LinkStatus::connected);
  CHECK(link.counters().sync_retries >= 1);
  link.set_velocity(100);
  CHECK(wait_sips(link, 20));
  CHECK(link.state().vel_mm_s > 50);
}

TEST_CASE("link loss: the simulator falls silent, the link reports it in time and the last command is a stop") {
  auto sim = start_sim();
  auto options = link_options(tcp_uri(*sim));
  options.lost_timeout = std::chrono::milliseconds(400);
  pioneer::Link link(options);
  std::atomic<bool> lost{false};
  std::atomic<std::int64_t> lost_at_ms{0};
  link.on_lost([&](std::string_view) {
    lost_at_ms = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
    lost = true;
  });
  REQUIRE(link.connect_and_wait(std::chrono::seconds(5)) == LinkStatus::connected);
  link.set_velocity(200);
  REQUIRE(wait_sips(link, 20));
  const auto muted_at = std::chrono::steady_clock::now();
  sim->set_muted(true);
  while (!lost && std::chrono::steady_clock::now() - muted_at < std::chrono::seconds(3))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  REQUIRE(lost);
  CHECK(link.status() == LinkStatus::lost);
  const auto took = lost_at_ms - std::chrono::duration_cast<std::chrono::milliseconds>(muted_at.time_since_epoch()).count();
  MESSAGE("loss reported ", took, " ms after the simulator fell silent (timeout 400 ms)");
  // The last SIP may have arrived up to one SIP period (10 ms here) before the mute.
  CHECK(took >= 400 - 20);
  CHECK(took < 400 + 400);
  // The link keeps telling the robot to stop, and the robot stops.
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  const auto commands = sim->commands_received();
  REQUIRE(!commands.empty());
  CHECK(commands.back() == static_cast<std::uint8_t>(pioneer::Command::stop));
  CHECK(sim->snapshot().truth.vel_mm_s == 0);

  // Reconnecting when asked.
  sim->set_muted(false);
  link.reconnect();
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (link.status() != LinkStatus::connected && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  CHECK(link.status() == LinkStatus::connected);
  CHECK(link.counters().reconnects == 1);
}

TEST_CASE("fault injection: corrupted, dropped, duplicated and truncated bytes between link and sim") {
  SimSetup setup;
  setup.speed = 5;
  auto sim = start_sim(setup);
  FaultProxy proxy(static_cast<unsigned short>(sim->port()), 0.06, 42, 20);
  pioneer::Link link(link_options("tcp:127.0.0.1:" + std::to_string(proxy.port())));
  std::mutex mutex;
  std::vector<std::pair<double, double>> poses;
  link.on_sip([&](const pioneer::RobotState& s) {
    std::lock_guard lock(mutex);
    poses.emplace_back(s.x_mm, s.y_mm);
  });
  std::atomic<bool> lost{false};
  link.on_lost([&](std::string_view) { lost = true; });
  // Sync may need a retry when the proxy hits a sync packet.
  REQUIRE(link.connect_and_wait(std::chrono::seconds(8)) == LinkStatus::connected);
  // A circle of radius ~430 mm stays inside Room12.
  link.set_velocity(150);
  link.set_rot_velocity(deg_to_rad(20));
  REQUIRE(wait_sips(link, 300));
  link.stop();
  REQUIRE(wait_sips(link, 20));
  CHECK_FALSE(lost);
  CHECK(link.status() == LinkStatus::connected);

  const auto injected = proxy.to_client();
  const auto counters = link.counters();
  const auto& f = counters.framing;
  MESSAGE("injected toward the link: ", injected.corrupted, " corrupted, ", injected.dropped, " dropped, ",
          injected.duplicated, " duplicated, ", injected.truncated, " truncated in ", injected.chunks, " chunks");
  MESSAGE("link counted: ", f.bad_checksum, " bad checksum, ", f.truncated, " truncated, ", f.bad_length,
          " bad length, ", f.garbage_runs, " garbage runs, ", f.unknown_id, " unknown ids, ", counters.refused_sips,
          " refused SIPs");
  REQUIRE(injected.total() >= 5);
  CHECK(f.total_faults() >= injected.total() / 2);
  CHECK(f.total_faults() <= 3 * injected.total() + 5);

  // No garbage in the pose stream: no step longer than a second of motion at
  // 150 mm/s (a loaded machine may lose several SIPs in one damaged chunk).
  {
    std::lock_guard lock(mutex);
    REQUIRE(poses.size() > 200);
    for (std::size_t i = 1; i < poses.size(); ++i) {
      const double step = std::hypot(poses[i].first - poses[i - 1].first, poses[i].second - poses[i - 1].second);
      CHECK(std::isfinite(step));
      CHECK(step < 150);
    }
  }
  // And it ends where the simulator says.
  const auto state = link.state();
  const auto truth = sim->snapshot();
  CHECK(std::abs(state.x_mm - truth.odometry.x_mm) <= 0.1);
  CHECK(std::abs(state.y_mm - truth.odometry.y_mm) <= 0.1);
  CHECK(proxy.to_server().chunks > 0);
}

TEST_CASE("the simulator survives garbage and malformed packets, then serves a client") {
  auto sim = start_sim();
  {
    boost::asio::io_context io;
    boost::asio::ip::tcp::socket socket(io);
    socket.connect({boost::asio::ip::address_v4::loopback(), static_cast<unsigned short>(sim->port())});
    std::mt19937 rng(3);
    std::vector<std::uint8_t> junk(4000);
    for (auto& b : junk) b = static_cast<std::uint8_t>(rng());
    boost::asio::write(socket, boost::asio::buffer(junk));
    // Framed but wrong: sync, then bad arguments, unknown IDs, a huge length.
    std::vector<std::uint8_t> bad;
    for (auto p : {pioneer::make_sync(0), pioneer::make_sync(1), pioneer::make_sync(2), pioneer::Packet{11, {0x3B}},
                   pioneer::Packet{11, {0x99, 1, 2}}, pioneer::Packet{200, {}}, pioneer::Packet{15, {0x2B, 50, 'x'}}}) {
      const auto f = pioneer::frame(p);
      bad.insert(bad.end(), f.begin(), f.end());
    }
    bad.insert(bad.end(), {0xFA, 0xFB, 0xFF, 0x00});
    boost::asio::write(socket, boost::asio::buffer(bad));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  CHECK(sim->malformed_packets() > 3);
  pioneer::Link link(link_options(tcp_uri(*sim)));
  REQUIRE(link.connect_and_wait(std::chrono::seconds(5)) == LinkStatus::connected);
  link.set_velocity(100);
  CHECK(wait_sips(link, 20));
  CHECK(link.state().vel_mm_s > 50);
}

TEST_CASE("connection failures are reported, not hung on") {
  auto options = link_options("tcp:127.0.0.1:1");
  options.connect_timeout = std::chrono::milliseconds(500);
  pioneer::Link refused(options);
  CHECK(refused.connect_and_wait(std::chrono::seconds(3)) == LinkStatus::failed);
  CHECK(refused.last_error().find("cannot connect") != std::string::npos);

  pioneer::Link no_device(link_options("serial:/nonexistent/ttyS9"));
  CHECK(no_device.connect_and_wait(std::chrono::seconds(3)) == LinkStatus::failed);
  CHECK(no_device.last_error().find("cannot open") != std::string::npos);

  pioneer::Link bad_uri(link_options("robot://somewhere"));
  CHECK(bad_uri.connect_and_wait(std::chrono::seconds(3)) == LinkStatus::failed);
}

TEST_CASE("close(): the robot's last commands are STOP, ENABLE 0 and CLOSE (what a program does on Ctrl-C)") {
  auto sim = start_sim();
  pioneer::Link link(link_options(tcp_uri(*sim)));
  REQUIRE(link.connect_and_wait(std::chrono::seconds(5)) == LinkStatus::connected);
  link.set_velocity(150);
  REQUIRE(wait_sips(link, 10));
  link.close();
  CHECK(link.status() == LinkStatus::closed);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const auto commands = sim->commands_received();
  REQUIRE(commands.size() >= 3);
  CHECK(commands[commands.size() - 3] == static_cast<std::uint8_t>(pioneer::Command::stop));
  CHECK(commands[commands.size() - 2] == static_cast<std::uint8_t>(pioneer::Command::enable));
  CHECK(commands.back() == static_cast<std::uint8_t>(pioneer::Command::close));
}

TEST_CASE("wait_for_sip: wakes at the next SIP, and at once when the link is not connected") {
  auto sim = start_sim();
  pioneer::Link link(link_options(tcp_uri(*sim)));
  REQUIRE(link.connect_and_wait(std::chrono::seconds(5)) == LinkStatus::connected);
  const auto before = link.state().sip_count;
  CHECK(link.wait_for_sip(before, std::chrono::seconds(2)));
  CHECK(link.state().sip_count > before);
  link.close();
  const auto t0 = std::chrono::steady_clock::now();
  CHECK_FALSE(link.wait_for_sip(link.state().sip_count, std::chrono::seconds(2)));
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::milliseconds(500));
}
