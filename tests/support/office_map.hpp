#pragma once
// The thesis's office building (kb/office.map), loaded once per test program:
// the mission, lock-step and knowledge tests all drive the robot through it.
#include "map/map.hpp"

namespace tino::test {

inline const map::Map& office_map() {
  static const map::Map map = map::load_map(TINO_SOURCE_DIR "/kb/office.map");
  return map;
}

}  // namespace tino::test
