// libFuzzer: the frame-stream decoder (stereo/frame_stream.hpp) on arbitrary
// bytes, fed in pieces whose sizes come from the input itself.
#include <cstddef>
#include <cstdint>

#include "stereo/frame_stream.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tino::stereo::FrameStreamDecoder decoder;
  std::size_t at = 0;
  while (at < size) {
    const std::size_t piece = 1 + data[at] % 64;
    const std::size_t n = piece < size - at ? piece : size - at;
    decoder.feed({data + at, n});
    at += n;
    while (auto frame = decoder.pop()) {
      if (frame->frame.left.size() != frame->frame.right.size()) __builtin_trap();
    }
  }
  return 0;
}
