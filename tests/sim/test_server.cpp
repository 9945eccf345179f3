// The server side's phases and its pictures, without sockets.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "map/map.hpp"
#include "pioneer/command.hpp"
#include "framed_bytes.hpp"
#include "sim/protocol_session.hpp"
#include "sim/recorder.hpp"

using namespace tino;
using namespace tino::sim;

namespace {
using tino::test::bytes_of;
SimulationOptions named(std::string name) {
  SimulationOptions o;
  o.robot_name = std::move(name);
  return o;
}
SimulationOptions tracing_to(std::string path) {
  SimulationOptions o;
  o.trace_path = std::move(path);
  return o;
}
World office() { return World(map::load_map(TINO_SOURCE_DIR "/kb/office.map")); }
}  // namespace

TEST_CASE("server phases: sync echoes, identity, OPEN, CLOSE, and IDs 0-2 change meaning once connected") {
  Simulation s(office(), *pioneer::find_robot_params("p3dx-sh"), {}, named("robbie"));
  pioneer::RateLimitedLog log({}, std::chrono::milliseconds(1000));
  ServerProtocol server(s, log);
  // An OPEN before syncing is ignored.
  CHECK(server.receive(bytes_of({pioneer::make_command(pioneer::Command::open)})).empty());
  CHECK(server.phase() == ServerPhase::sync0);
  auto replies = server.receive(bytes_of({pioneer::make_sync(0)}));
  REQUIRE(replies.size() == 1);
  CHECK(pioneer::frame(replies[0]) == std::vector<std::uint8_t>{0xFA, 0xFB, 0x03, 0x00, 0x00, 0x00});
  // A wrong ID in the middle starts over.
  CHECK(server.receive(bytes_of({pioneer::make_sync(2)})).empty());
  CHECK(server.phase() == ServerPhase::sync0);
  replies = server.receive(bytes_of({pioneer::make_sync(0), pioneer::make_sync(1), pioneer::make_sync(2)}));
  REQUIRE(replies.size() == 3);
  CHECK(replies[1].id == 1);
  const auto id = pioneer::decode_identity(replies[2]);
  REQUIRE(id);
  CHECK(id->name == "robbie");
  CHECK(id->robot_class == "Pioneer");
  CHECK(id->subclass == "p3dx-sh");
  CHECK(server.phase() == ServerPhase::ready);
  CHECK_FALSE(server.open());
  // ARIA's OPEN with an argument opens too.
  CHECK(server.receive(bytes_of({pioneer::make_command(pioneer::Command::open, 1)})).empty());
  CHECK(server.open());
  server.receive(bytes_of({pioneer::make_command(pioneer::Command::pulse), pioneer::make_command(pioneer::Command::vel, 100)}));
  CHECK(server.open());
  server.receive(bytes_of({pioneer::Packet{222, {}}, pioneer::Packet{11, {0x3B}}}));
  CHECK(server.counters().unknown_ids == 1);
  CHECK(server.counters().malformed == 1);
  server.receive(bytes_of({pioneer::make_command(pioneer::Command::close)}));
  CHECK(server.phase() == ServerPhase::sync0);
}

TEST_CASE("a run leaves an SVG picture and a pose trace") {
  const auto dir = std::filesystem::temp_directory_path() / ("tino-sim-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto trace = (dir / "run.trace").string();
  Scenario scenario;
  scenario.doors = {{"Door8", false}};
  scenario.door_changes = {{1.0, {"Door2", false}}};
  scenario.obstacles = {{{13000, 7600}, {13300, 7900}}};
  {
    Simulation s(office(), *pioneer::find_robot_params("pion1m"), scenario, tracing_to(trace));
    s.command({static_cast<std::uint8_t>(pioneer::Command::vel), 200, {}});
    for (int i = 0; i < 30; ++i) s.advance_cycle();
    const auto svg = render_svg(s.world(), s.recorder(), s.params().radius_mm);
    CHECK(svg.starts_with("<svg"));
    CHECK(svg.find("Door8 (closed)") != std::string::npos);
    CHECK(svg.find("Door2 (closed)") != std::string::npos);
    CHECK(svg.find("Door4 (open)") != std::string::npos);
    CHECK(svg.find("Room12") != std::string::npos);
    CHECK(svg.find("<polyline") != std::string::npos);
    CHECK(svg.find("fill=\"#888\"") != std::string::npos);  // the obstacle
    CHECK(svg.find("Door2 closed at 1.0 s") != std::string::npos);
  }
  std::ifstream in(trace);
  std::string line;
  int lines = 0;
  double last_x = 0;
  while (std::getline(in, line)) {
    if (line.starts_with("#")) continue;
    ++lines;
    std::istringstream fields(line);
    double t, x;
    fields >> t >> x;
    last_x = x;
  }
  CHECK(lines == 31);
  CHECK(last_x < 15000 - 100);  // driving west from RobotHome (15000, 8000, 180 deg)
  std::filesystem::remove_all(dir);
}
