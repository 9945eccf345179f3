// tino-sim and tino-drive as a user runs them: exit codes, diagnostics, and
// one end-to-end run that leaves a trace and a picture.
#include <doctest/doctest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <boost/asio.hpp>

#include "pioneer/command.hpp"
#include "pioneer/packet.hpp"
#include "program/exit_code.hpp"
#include "support/run_command.hpp"

namespace {

const std::string kSim = TINO_BINARY_DIR "/runtime/sim/tino-sim";
const std::string kDrive = TINO_BINARY_DIR "/runtime/drive/tino-drive";

using tino::test::run_command;

}  // namespace

TEST_CASE("tino-sim and tino-drive reject bad input with a diagnostic and a non-zero exit") {
  auto r = run_command(kSim + " --door Door99=closed --port 0 --duration 1");
  CHECK(r.code == 2);
  CHECK(r.output.find("the map has no door `Door99`") != std::string::npos);
  r = run_command(kSim + " --map /nonexistent/office.map");
  CHECK(r.code == 2);
  CHECK(r.output.find("/nonexistent/office.map: cannot open the map file") != std::string::npos);
  r = run_command(kSim + " --subclass p3at-sh");
  CHECK(r.code == 2);
  CHECK(r.output.find("unknown subclass `p3at-sh`") != std::string::npos);
  r = run_command(kSim + " --door-change Door2=closed");
  CHECK(r.code == 2);
  for (const auto& [args, says] : std::vector<std::pair<std::string, std::string>>{
           {"-r p3at-sh", "-r `p3at-sh`: unknown subclass `p3at-sh`"},
           {"-r pion1m:a -r pion1m:a", "two robots named `a`"},
           {"--light Room10=dim", "a light is `on` or `off`, not `dim`"},
           {"--light Room99=on", "the map has no room `Room99` to light"},
           {"--light-change Room10=on", "expected <seconds>:<room>=on|off"},
           {"--package Package1=Corridor1", "the map has no room `Corridor1` for package `Package1`"},
           {"--package Package1", "expected <package>=<room>"}}) {
    CAPTURE(args);
    r = run_command(kSim + " --port 0 --duration 1 " + args);
    CHECK(r.code == 2);
    CHECK(r.output.find(says) != std::string::npos);
  }
  r = run_command(kDrive + " -s 'vel 100; jump 3'");
  CHECK(r.code == 2);
  CHECK(r.output.find("script statement 2: unknown command `jump`") != std::string::npos);
  r = run_command(kDrive + " -r tcp:127.0.0.1:1 --timeout 1");
  CHECK(r.code == tino::program::code(tino::program::ExitCode::no_connection));
  CHECK(r.output.find("no connection to tcp:127.0.0.1:1") != std::string::npos);
  r = run_command(kDrive + " -r bluetooth:robot");
  CHECK(r.code == tino::program::code(tino::program::ExitCode::usage));
  CHECK(r.output.find("`bluetooth:robot`: expected serial:<device>[@baud] or tcp:<host>:<port>") != std::string::npos);
  r = run_command(kDrive + " --no-such-option");
  CHECK(r.code == tino::program::code(tino::program::ExitCode::usage));
  r = run_command(kSim + " --no-such-option");
  CHECK(r.code == tino::program::code(tino::program::ExitCode::usage));
}

TEST_CASE("end to end: tino-drive runs a script on tino-sim, which leaves a trace and an SVG") {
  const auto dir = std::filesystem::temp_directory_path() / ("tino-tools-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto svg = (dir / "run.svg").string(), trace = (dir / "run.trace").string();
  FILE* sim = ::popen((kSim + " --port 0 --speed 20 --duration 60 --door Door4=closed --svg " + svg + " --trace " + trace).c_str(), "r");
  REQUIRE(sim);
  char line[256];
  REQUIRE(std::fgets(line, sizeof line, sim));
  const std::string first = line;
  const auto at = first.find("tcp:127.0.0.1:");
  REQUIRE(at != std::string::npos);
  const int port = std::stoi(first.substr(at + 14));
  const auto drive = run_command(kDrive + " -q -r tcp:127.0.0.1:" + std::to_string(port) + " -s 'vel 300; wait 3; rvel 45; wait 2; rvel 0; stop'");
  CHECK(drive.code == 0);
  CHECK(drive.output.find("robot: tino-sim (Pioneer pion1m), 7 sonars") != std::string::npos);
  CHECK(drive.output.find("0 refused") != std::string::npos);
  std::string rest;
  while (std::fgets(line, sizeof line, sim)) rest += line;
  CHECK(WEXITSTATUS(::pclose(sim)) == 0);
  CHECK(rest.find("wrote " + svg) != std::string::npos);

  std::ifstream in(trace);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::istringstream lines(text);
  std::string l, last;
  int samples = 0;
  while (std::getline(lines, l))
    if (!l.starts_with("#")) { ++samples; last = l; }
  CHECK(samples >= 600);
  std::istringstream fields(last);
  double t, x, y, th;
  fields >> t >> x >> y >> th;
  CHECK(t >= 60);
  CHECK(x < 15000 - 700);  // drove west along Corridor1 from RobotHome
  CHECK(th > -120);        // and turned left by about 90 degrees, toward the south
  CHECK(th < -60);
  std::ifstream picture(svg);
  std::string svg_text((std::istreambuf_iterator<char>(picture)), std::istreambuf_iterator<char>());
  CHECK(svg_text.find("Door4 (closed)") != std::string::npos);
  CHECK(svg_text.find("<polyline") != std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("tino-sim serves several robots, one port each, as MobileSim does with -r repeated") {
  FILE* sim = ::popen((kSim + " --port 0 --speed 20 --duration 100 -r pion1m -r p3dx-sh:second --light Room12=on").c_str(), "r");
  REQUIRE(sim);
  char line[256];
  std::vector<int> ports;
  std::vector<std::string> names;
  while (ports.size() < 2 && std::fgets(line, sizeof line, sim)) {
    const std::string l = line;
    const auto at = l.find("listening on tcp:127.0.0.1:");
    if (at == std::string::npos) continue;
    names.push_back(l.substr(10, l.find(' ', 10) - 10));
    ports.push_back(std::stoi(l.substr(at + 27)));
  }
  REQUIRE(ports.size() == 2);
  CHECK(ports[0] != ports[1]);
  CHECK(names == std::vector<std::string>{"tino-sim-1", "second"});
  const auto first = run_command(kDrive + " -q -r tcp:127.0.0.1:" + std::to_string(ports[0]) + " -s 'vel 200; wait 1; stop'");
  const auto second = run_command(kDrive + " -q -r tcp:127.0.0.1:" + std::to_string(ports[1]) + " -s 'rvel 30; wait 1; stop'");
  CHECK(first.code == 0);
  CHECK(first.output.find("robot: tino-sim-1 (Pioneer pion1m), 7 sonars") != std::string::npos);
  CHECK(second.code == 0);
  CHECK(second.output.find("robot: second (Pioneer p3dx-sh), 16 sonars") != std::string::npos);
  std::string rest;
  while (std::fgets(line, sizeof line, sim)) rest += line;
  CHECK(WEXITSTATUS(::pclose(sim)) == 0);
  CHECK(rest.find("tino-sim-1 package Package1 in Room10") != std::string::npos);
  CHECK(rest.find("second stopped after") != std::string::npos);
}

TEST_CASE("a client's SIM_EXIT ends tino-sim with success, pictures and last lines written, as MobileSim ends") {
  // --duration bounds the run if SIM_EXIT were ignored: 60 simulated s at x20.
  FILE* sim = ::popen((kSim + " --port 0 --speed 20 --duration 60 2>&1").c_str(), "r");
  REQUIRE(sim);
  char line[256];
  int port = 0;
  while (port == 0 && std::fgets(line, sizeof line, sim)) {
    const std::string l = line;
    if (const auto at = l.find("listening on tcp:127.0.0.1:"); at != std::string::npos) port = std::stoi(l.substr(at + 27));
  }
  REQUIRE(port > 0);
  {
    namespace asio = boost::asio;
    asio::io_context io;
    asio::ip::tcp::socket socket(io);
    socket.connect({asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)});
    std::vector<std::uint8_t> bytes;
    for (const auto& packet : {tino::pioneer::make_sync(0), tino::pioneer::make_sync(1), tino::pioneer::make_sync(2),
                               tino::pioneer::make_command(tino::pioneer::Command::open),
                               tino::pioneer::make_command(tino::pioneer::Command::sim_exit)}) {
      const auto framed = tino::pioneer::frame(packet);
      bytes.insert(bytes.end(), framed.begin(), framed.end());
    }
    asio::write(socket, asio::buffer(bytes));
    std::string rest;
    while (std::fgets(line, sizeof line, sim)) rest += line;
    CHECK(WEXITSTATUS(::pclose(sim)) == 0);
    CHECK(rest.find("SIM_EXIT") != std::string::npos);
    const auto at = rest.find("stopped after ");
    REQUIRE(at != std::string::npos);
    CHECK(std::stod(rest.substr(at + 14)) < 30);  // well before --duration ended it
  }
}
