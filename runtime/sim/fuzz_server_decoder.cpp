// libFuzzer: the simulator's side of the line: command decoding, the sync
// and open phases, and the robot's reaction to any command a client sends.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "map/map.hpp"
#include "pioneer/rate_limited_log.hpp"
#include "sim/protocol_session.hpp"
#include "sim/simulation.hpp"

using namespace tino;

namespace {
const char* kMap =
    "2D-Map\n"
    "Cairn: RobotHome 1000 1000 0 \"\" ICON \"Home\"\n"
    "Cairn: TinoRoom 1000 1000 0 \"\" ICON \"Box\" 0 0 3000 2000\n"
    "Cairn: TinoDoor 3000 1000 0 \"joins=Box,Box\" ICON \"Gate\" 3000 800 3000 1200\n"
    "LINES\n0 0 3000 0\n3000 0 3000 800\n3000 1200 3000 2000\n3000 2000 0 2000\n0 2000 0 0\nDATA\n";
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const map::Map world_map = map::parse_map(kMap);
  sim::Simulation simulation(sim::World(world_map), *pioneer::find_robot_params(size % 2 ? "pion1m" : "p3dx-sh"), {},
                             {});
  pioneer::RateLimitedLog log({}, std::chrono::milliseconds(1000));
  sim::ServerProtocol protocol(simulation, log);
  std::size_t pos = 0, chunk = 1;
  while (pos < size) {
    const std::size_t n = std::min(chunk, size - pos);
    for (const auto& reply : protocol.receive(std::span(data + pos, n)))
      if (pioneer::frame(reply).size() > pioneer::kMaxPacketSize) std::abort();
    // Let the robot act on what it was told, and report it.
    simulation.advance_cycle();
    const auto sip = simulation.sip();
    (void)pioneer::frame(pioneer::encode_sip(sip));
    const auto& t = simulation.truth();
    if (!std::isfinite(t.pose.x_mm + t.pose.y_mm + t.pose.th_rad)) std::abort();
    pos += n;
    chunk = chunk * 5 % 37 + 1;
  }
  return 0;
}
