// The motion intent the link re-sends at every keepalive: each change's own
// packet, the whole intent after a mix of changes, and the period.
#include <doctest/doctest.h>

#include "pioneer/command.hpp"
#include "pioneer/keepalive.hpp"

using namespace tino::pioneer;

namespace {

std::vector<std::uint8_t> ids(const std::vector<Packet>& packets) {
  std::vector<std::uint8_t> out;
  for (const auto& p : packets) out.push_back(p.id);
  return out;
}

std::uint8_t id(Command c) { return static_cast<std::uint8_t>(c); }

int argument(const Packet& p) { return *decode_command(p).command->integer; }

}  // namespace

TEST_CASE("keepalive: no intent is a PULSE, VEL and RVEL are kept together, HEAD replaces RVEL") {
  Keepalive k(std::chrono::milliseconds(250));
  CHECK(ids(k.intent(4)) == std::vector{id(Command::pulse)});
  CHECK(argument(k.velocity(200.4)) == 200);
  const Packet rvel = k.rot_velocity(-0.5235987756);  // -30 degrees
  CHECK(rvel.id == id(Command::rvel));
  CHECK(argument(rvel) == -30);
  CHECK(ids(k.intent(4)) == std::vector{id(Command::vel), id(Command::rvel)});
  CHECK(argument(k.heading(1.5707963268)) == 90);
  CHECK(ids(k.intent(4)) == std::vector{id(Command::vel), id(Command::head)});
}

TEST_CASE("keepalive: VEL2 in the subclass's units replaces the drive, STOP replaces everything, forget clears it") {
  Keepalive k(std::chrono::milliseconds(250));
  k.velocity(100);
  k.wheels(-200, 400);
  const auto wheels = k.intent(20);
  REQUIRE(ids(wheels) == std::vector{id(Command::vel2)});
  CHECK(split_vel2(argument(wheels[0])) == std::pair{-10, 20});
  CHECK(k.stop().id == id(Command::stop));
  CHECK(ids(k.intent(20)) == std::vector{id(Command::stop)});
  k.velocity(50);  // a new drive after a stop starts from nothing else
  CHECK(ids(k.intent(20)) == std::vector{id(Command::vel)});
  k.forget();
  CHECK(ids(k.intent(20)) == std::vector{id(Command::pulse)});
}

TEST_CASE("keepalive: due once a period has passed since the intent was last sent") {
  Keepalive k(std::chrono::milliseconds(250));
  const auto t0 = Keepalive::Clock::now();
  k.sent(t0);
  CHECK_FALSE(k.due(t0 + std::chrono::milliseconds(249)));
  CHECK(k.due(t0 + std::chrono::milliseconds(250)));
}
