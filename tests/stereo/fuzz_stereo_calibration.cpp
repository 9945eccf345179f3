// libFuzzer target: the calibration file parser must turn any input into a
// calibration or a std::runtime_error, never a crash.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "stereo/calibration_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto c = tino::stereo::calibration_from_json(std::string(reinterpret_cast<const char*>(data), size));
    (void)tino::stereo::to_json(c);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
