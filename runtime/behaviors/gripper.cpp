#include "behaviors/gripper.hpp"

#include <fmt/format.h>

#include "geometry/geometry.hpp"

namespace tino::behaviors {

using executor::Progress;
using executor::Tick;

namespace {

bool deployed(const GripperSwitches& s) { return s.lift_at_limit && !s.lift_moving && s.paddles_open && !s.paddles_moving; }
bool paddles_shut(const GripperSwitches& s) { return s.paddles_closed() && !s.paddles_moving; }
bool paddles_opened(const GripperSwitches& s) { return s.paddles_open && !s.paddles_moving; }
bool lift_settled(const GripperSwitches& s) { return s.lift_at_limit && !s.lift_moving; }

}  // namespace

GripperSequence::GripperSequence(const Lps& lps, GripperChannel& gripper, std::string name, GripperTuning tuning)
    : lps_(lps), gripper_(gripper), name_(std::move(name)), tuning_(tuning) {}

void GripperSequence::stop() noexcept {
  try {
    gripper_.send(GripperCommand::halt);
  } catch (...) {
    // Out of memory for one command: the robot's gripper just keeps going.
  }
}

std::optional<Tick> GripperSequence::trouble() {
  ++steps_;
  if (!lps_.gripper()) return fail("the robot reports no gripper");
  if (steps_ > tuning_.max_cycles) return fail(fmt::format("not done after {:.0f} s", geometry::cycles_to_seconds(tuning_.max_cycles)));
  return std::nullopt;
}

bool GripperSequence::command_until(GripperCommand command, bool (*done)(const GripperSwitches&)) {
  if (sent_at_ < 0) {
    gripper_.send(command);
    sent_at_ = steps_;
    return false;
  }
  if (steps_ - sent_at_ < tuning_.settle_cycles || !done(switches())) return false;
  sent_at_ = -1;
  return true;
}

Tick GripperSequence::fail(const std::string& why) { return {Progress::failed, false, fmt::format("{}: {}", name_, why)}; }

PickUp::PickUp(const Lps& lps, GripperChannel& gripper, GripperTuning tuning)
    : GripperSequence(lps, gripper, "PickUp()", tuning) {}

Tick PickUp::step() {
  if (auto t = trouble()) return *t;
  switch (phase_) {
    case 0:
      if (!command_until(GripperCommand::deploy, deployed)) return {};
      if (!switches().inner_beam) {
        gripper_.send(GripperCommand::store);
        return fail("no package within reach of the gripper");
      }
      ++phase_;
      return {};
    case 1:
      if (!command_until(GripperCommand::close, paddles_shut)) return {};
      if (!switches().inner_beam) return fail("the paddles closed on nothing");
      ++phase_;
      return {};
    default:
      if (!command_until(GripperCommand::lift_up, lift_settled)) return {};
      if (!switches().inner_beam) return fail("the package slipped out while lifting");
      return {Progress::succeeded, false, {}};
  }
}

PutDown::PutDown(const Lps& lps, GripperChannel& gripper, GripperTuning tuning)
    : GripperSequence(lps, gripper, "PutDown()", tuning) {}

Tick PutDown::step() {
  if (auto t = trouble()) return *t;
  switch (phase_) {
    case 0:
      if (!switches().inner_beam) return fail("the gripper holds nothing");
      ++phase_;
      [[fallthrough]];
    case 1:
      if (!command_until(GripperCommand::lift_down, lift_settled)) return {};
      ++phase_;
      return {};
    case 2:
      if (!command_until(GripperCommand::open, paddles_opened)) return {};
      ++phase_;
      return {};
    default:
      if (!command_until(GripperCommand::lift_up, lift_settled)) return {};
      if (switches().inner_beam) return fail("the package is still between the paddles");
      return {Progress::succeeded, false, {}};
  }
}

}  // namespace tino::behaviors
