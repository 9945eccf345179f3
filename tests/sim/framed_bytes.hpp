#pragma once
// What a client writes to the simulator: packets framed back to back.

#include <cstdint>
#include <initializer_list>
#include <vector>

#include "pioneer/packet.hpp"

namespace tino::test {

inline std::vector<std::uint8_t> bytes_of(std::initializer_list<pioneer::Packet> packets) {
  std::vector<std::uint8_t> out;
  for (const auto& p : packets) {
    const auto f = pioneer::frame(p);
    out.insert(out.end(), f.begin(), f.end());
  }
  return out;
}

}  // namespace tino::test
