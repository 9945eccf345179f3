#include "pioneer/keepalive.hpp"

#include <cmath>
#include <numbers>

#include "pioneer/command.hpp"

namespace tino::pioneer {

namespace {

// Radians to the whole degrees the wire carries.
int wire_degrees(double rad) { return static_cast<int>(std::lround(rad * 180 / std::numbers::pi)); }

int wire_mm_s(double mm_s) { return static_cast<int>(std::lround(mm_s)); }

}  // namespace

void Keepalive::drive() {
  if (motion_.mode != Motion::Mode::drive) motion_ = {Motion::Mode::drive, {}, {}, {}, 0, 0};
}

Packet Keepalive::velocity(double mm_s) {
  drive();
  motion_.vel = mm_s;
  return make_command(Command::vel, wire_mm_s(mm_s));
}

Packet Keepalive::rot_velocity(double rad_s) {
  drive();
  motion_.rot_vel = rad_s;
  motion_.heading.reset();
  return make_command(Command::rvel, wire_degrees(rad_s));
}

Packet Keepalive::heading(double rad) {
  drive();
  motion_.heading = rad;
  motion_.rot_vel.reset();
  return make_command(Command::head, wire_degrees(rad));
}

void Keepalive::wheels(double left_mm_s, double right_mm_s) {
  motion_ = {Motion::Mode::wheels, {}, {}, {}, left_mm_s, right_mm_s};
}

Packet Keepalive::stop() {
  motion_ = {};
  motion_.mode = Motion::Mode::stopped;
  return make_command(Command::stop);
}

std::vector<Packet> Keepalive::intent(int vel2_divisor) const {
  switch (motion_.mode) {
    case Motion::Mode::none: return {make_command(Command::pulse)};
    case Motion::Mode::stopped: return {make_command(Command::stop)};
    case Motion::Mode::wheels:
      return {make_vel2(static_cast<int>(std::lround(motion_.left / vel2_divisor)),
                        static_cast<int>(std::lround(motion_.right / vel2_divisor)))};
    case Motion::Mode::drive: {
      std::vector<Packet> packets;
      if (motion_.vel) packets.push_back(make_command(Command::vel, wire_mm_s(*motion_.vel)));
      if (motion_.heading) packets.push_back(make_command(Command::head, wire_degrees(*motion_.heading)));
      else if (motion_.rot_vel) packets.push_back(make_command(Command::rvel, wire_degrees(*motion_.rot_vel)));
      if (packets.empty()) packets.push_back(make_command(Command::pulse));
      return packets;
    }
  }
  return {};
}

}  // namespace tino::pioneer
