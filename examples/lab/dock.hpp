#pragma once
// The lab's own behavior, Dock(room): drive to the bench at the room's centre
// and turn to face east, where the bench's instruments are. It is made of
// Tino's fuzzy behaviors (goal seeking, avoidance, facing) and registered in
// dock.cpp; nothing of Tino is edited to add it.

#include <cstdint>

#include "behaviors/vocabulary.hpp"

namespace lab {

class Dock final : public tino::behaviors::MotionBehavior {
 public:
  Dock(const tino::behaviors::BehaviorContext& context, tino::map::Point bench, std::string room);
  tino::executor::Tick step() override;

 private:
  tino::map::Point bench_;
  std::string room_;
  bool at_bench_ = false;
  std::uint64_t facing_cycles_ = 0;
};

}  // namespace lab
